// Instantiation of the GLSL library templates: HF_SUFFIX and HF_LEN_<k> replaced
// (glsl/library/README.md).

#include "hf2glsl/glsl_library.hpp"

#include <cctype>
#include <stdexcept>
#include <vector>

#include "hf2glsl/glsl_sources.hpp"

namespace hf {
namespace {

constexpr std::string_view k_suffix_marker = "HF_SUFFIX";
constexpr std::string_view k_length_marker = "HF_LEN_";

/// Length of the array passed as parameter `k`, indexed by parameter (-1 for Real parameters).
/// Throws std::invalid_argument when `array_lengths` does not have one entry per Array parameter.
std::vector<int> lengths_by_parameter(const Builtin& builtin, std::span<const int> array_lengths) {
    std::vector<int> by_parameter;
    std::size_t next = 0;
    for (const ParamSpec& param : builtin.params) {
        if (param.kind == ArgKind::Array) {
            if (next == array_lengths.size()) {
                throw std::invalid_argument("too few array lengths for " +
                                            std::string(builtin.display_name));
            }
            by_parameter.push_back(array_lengths[next++]);
        } else {
            by_parameter.push_back(-1);
        }
    }
    if (next != array_lengths.size()) {
        throw std::invalid_argument("too many array lengths for " +
                                    std::string(builtin.display_name));
    }
    return by_parameter;
}

std::string suffix(std::span<const int> array_lengths) {
    std::string text;
    for (const int length : array_lengths) {
        text += '_' + std::to_string(length);
    }
    return text;
}

} // namespace

std::string glsl_instance_name(const Builtin& builtin, std::span<const int> array_lengths) {
    lengths_by_parameter(builtin, array_lengths);
    return std::string(builtin.glsl_name) + suffix(array_lengths);
}

namespace {

/// `file` (a template of `builtin`) with HF_SUFFIX and HF_LEN_<k> replaced.
std::string instantiate(const Builtin& builtin, std::string_view file,
                        std::span<const int> array_lengths) {
    const std::vector<int> lengths = lengths_by_parameter(builtin, array_lengths);
    const std::string text = glsl_library_file(file);
    const std::string name_suffix = suffix(array_lengths);
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const std::string_view rest = std::string_view(text).substr(i);
        if (rest.starts_with(k_suffix_marker)) {
            out += name_suffix;
            i += k_suffix_marker.size();
        } else if (rest.starts_with(k_length_marker)) {
            std::size_t end = k_length_marker.size();
            while (end < rest.size() && std::isdigit(static_cast<unsigned char>(rest[end]))) {
                ++end;
            }
            const std::string digits(
                rest.substr(k_length_marker.size(), end - k_length_marker.size()));
            const std::size_t k = digits.empty() ? lengths.size() : std::stoul(digits);
            if (k >= lengths.size() || lengths[k] < 0) {
                throw std::logic_error(
                    std::string(file) + " uses " + std::string(rest.substr(0, end)) +
                    ", which is not an array parameter of " + std::string(builtin.display_name));
            }
            out += std::to_string(lengths[k]);
            i += end;
        } else {
            out += text[i];
            ++i;
        }
    }
    return out;
}

} // namespace

std::string glsl_instance_text(const Builtin& builtin, std::span<const int> array_lengths) {
    return instantiate(builtin, builtin.glsl_file, array_lengths);
}

std::string glsl_interval_instance_name(const Builtin& builtin,
                                        std::span<const int> array_lengths) {
    lengths_by_parameter(builtin, array_lengths);
    return std::string(builtin.glsl_name) + "_iv" + suffix(array_lengths);
}

std::string glsl_interval_instance_text(const Builtin& builtin,
                                        std::span<const int> array_lengths) {
    return instantiate(builtin, builtin.glsl_interval_file, array_lengths);
}

std::string glsl_library_file(std::string_view file) {
    return glsl_source("library/" + std::string(file));
}

} // namespace hf
