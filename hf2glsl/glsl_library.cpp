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

std::string suffix(std::span<const int> array_lengths, SharedArrays shared) {
    std::string text;
    for (const int length : array_lengths) {
        text += '_' + std::to_string(length);
    }
    for (std::size_t k = 0; k < shared.size(); ++k) {
        if (shared[k] != static_cast<int>(k)) {
            text += '_' + std::to_string(k) + "is" + std::to_string(shared[k]);
        }
    }
    return text;
}

/// The name a parameter declaration gives ("angle" of "inout float angle[3]").
std::string parameter_name(std::string_view declaration) {
    std::size_t end = declaration.find('[');
    if (end == std::string_view::npos) {
        end = declaration.size();
    }
    while (end > 0 && std::isspace(static_cast<unsigned char>(declaration[end - 1]))) {
        --end;
    }
    std::size_t begin = end;
    while (begin > 0 && (std::isalnum(static_cast<unsigned char>(declaration[begin - 1])) ||
                         declaration[begin - 1] == '_')) {
        --begin;
    }
    return std::string(declaration.substr(begin, end - begin));
}

/// `text` (the instance of function `name`) with each shared parameter merged into the one it
/// is (SharedArrays): left out of the signature and #defined as that one's name.
std::string merge_shared(const std::string& text, const std::string& name, SharedArrays shared) {
    const std::size_t open = text.find(name + "(");
    const std::size_t close = open == std::string::npos ? open : text.find(')', open);
    if (close == std::string::npos) {
        throw std::logic_error("no signature of " + name + " in its file");
    }
    const std::size_t first = open + name.size() + 1;
    std::vector<std::string> declarations;
    for (std::size_t begin = first; begin <= close;) {
        std::size_t end = text.find(',', begin);
        end = end == std::string::npos || end > close ? close : end;
        declarations.push_back(text.substr(begin, end - begin));
        begin = end + 1;
    }
    if (declarations.size() != shared.size()) {
        throw std::logic_error(name + " does not declare one parameter per argument");
    }
    std::string defines;
    std::string undefines;
    for (std::size_t k = 0; k < shared.size(); ++k) {
        const auto into = static_cast<std::size_t>(shared[k]);
        if (into == k) {
            continue;
        }
        const std::string alias = parameter_name(declarations[k]);
        defines += "#define " + alias + " " + parameter_name(declarations[into]) + "\n";
        undefines += "#undef " + alias + "\n";
        if (declarations[k].find("inout ") != std::string::npos &&
            declarations[into].find("inout ") == std::string::npos) {
            const std::size_t at = declarations[into].find_first_not_of(" \n");
            declarations[into].insert(at, "inout ");
        }
    }
    std::string parameters;
    for (std::size_t k = 0; k < shared.size(); ++k) {
        if (shared[k] == static_cast<int>(k)) {
            parameters += (parameters.empty() ? "" : ",") + declarations[k];
        }
    }
    const std::size_t start =
        text.rfind('\n', open) == std::string::npos ? 0 : text.rfind('\n', open) + 1;
    return text.substr(0, start) + defines + text.substr(start, first - start) + parameters +
           text.substr(close) + "\n" + undefines;
}

} // namespace

std::string glsl_instance_name(const Builtin& builtin, std::span<const int> array_lengths,
                               SharedArrays shared) {
    lengths_by_parameter(builtin, array_lengths);
    return std::string(builtin.glsl_name) + suffix(array_lengths, shared);
}

namespace {

/// `file` (a template of `builtin`) with HF_SUFFIX and HF_LEN_<k> replaced.
std::string instantiate(const Builtin& builtin, std::string_view file,
                        std::span<const int> array_lengths, SharedArrays shared,
                        const std::string& name) {
    const std::vector<int> lengths = lengths_by_parameter(builtin, array_lengths);
    const std::string text = glsl_library_file(file);
    const std::string name_suffix = suffix(array_lengths, shared);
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
    return shared.empty() ? out : merge_shared(out, name, shared);
}

} // namespace

std::string glsl_instance_text(const Builtin& builtin, std::span<const int> array_lengths,
                               SharedArrays shared) {
    return instantiate(builtin, builtin.glsl_file, array_lengths, shared,
                       glsl_instance_name(builtin, array_lengths, shared));
}

std::string glsl_interval_instance_name(const Builtin& builtin, std::span<const int> array_lengths,
                                        SharedArrays shared) {
    lengths_by_parameter(builtin, array_lengths);
    return std::string(builtin.glsl_name) + "_iv" + suffix(array_lengths, shared);
}

std::string glsl_interval_instance_text(const Builtin& builtin, std::span<const int> array_lengths,
                                        SharedArrays shared) {
    return instantiate(builtin, builtin.glsl_interval_file, array_lengths, shared,
                       glsl_interval_instance_name(builtin, array_lengths, shared));
}

std::string glsl_library_file(std::string_view file) {
    return glsl_source("library/" + std::string(file));
}

} // namespace hf
