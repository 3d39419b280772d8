#include "tests/frontend/golden_glsl.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "tests/data_files.hpp"

namespace hf::test {

namespace {

constexpr std::string_view k_marker = "// golden: glsl/library/";
constexpr std::string_view k_suffix = "HF_SUFFIX";
constexpr std::string_view k_length = "HF_LEN_";

/// What a template's placeholders stand for in one instance, in order of first use
/// ("HF_SUFFIX" -> "_3_3", "HF_LEN_0" -> "3").
using Bindings = std::vector<std::pair<std::string, std::string>>;

/// The line of `text` that starts at `begin`, its newline included.
std::string_view line_at(std::string_view text, std::size_t begin) {
    const std::size_t end = text.find('\n', begin);
    return text.substr(begin,
                       end == std::string_view::npos ? std::string_view::npos : end + 1 - begin);
}

std::size_t digits_at(std::string_view text, std::size_t at) {
    std::size_t end = at;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) {
        ++end;
    }
    return end - at;
}

/// The placeholder of glsl/library/README.md that starts `text` ("HF_SUFFIX", "HF_LEN_2"), or
/// nothing.
std::string_view placeholder_at(std::string_view text) {
    if (text.starts_with(k_suffix)) {
        return text.substr(0, k_suffix.size());
    }
    if (text.starts_with(k_length)) {
        const std::size_t digits = digits_at(text, k_length.size());
        if (digits > 0) {
            return text.substr(0, k_length.size() + digits);
        }
    }
    return {};
}

/// How many characters of `text` from `at` are the library file `file` with its placeholders
/// filled (a suffix: "_<digits>" any number of times; a length: digits), the same value for the
/// same placeholder each time; 0 when they are not.
std::size_t match(std::string_view file, std::string_view text, std::size_t at,
                  Bindings& bindings) {
    bindings.clear();
    std::size_t j = at;
    for (std::size_t i = 0; i < file.size();) {
        const std::string_view name = placeholder_at(file.substr(i));
        if (name.empty()) {
            if (j >= text.size() || text[j] != file[i]) {
                return 0;
            }
            ++i;
            ++j;
            continue;
        }
        std::size_t end = j;
        if (name == k_suffix) {
            while (end < text.size() && text[end] == '_' && digits_at(text, end + 1) > 0) {
                end += 1 + digits_at(text, end + 1);
            }
        } else {
            end += digits_at(text, end);
            if (end == j) {
                return 0;
            }
        }
        const std::string value(text.substr(j, end - j));
        bool known = false;
        for (const auto& [key, bound] : bindings) {
            if (key == name) {
                if (bound != value) {
                    return 0;
                }
                known = true;
            }
        }
        if (!known) {
            bindings.emplace_back(name, value);
        }
        i += name.size();
        j = end;
    }
    return j - at;
}

/// `file` with its placeholders replaced by `bindings`; nothing when one is not bound.
std::optional<std::string> instantiate(std::string_view file, const Bindings& bindings) {
    std::string out;
    for (std::size_t i = 0; i < file.size();) {
        const std::string_view name = placeholder_at(file.substr(i));
        if (name.empty()) {
            out += file[i++];
            continue;
        }
        bool bound = false;
        for (const auto& [key, value] : bindings) {
            if (key == name) {
                out += value;
                bound = true;
            }
        }
        if (!bound) {
            return std::nullopt;
        }
        i += name.size();
    }
    return out;
}

} // namespace

LibraryFiles read_library_files(const std::filesystem::path& folder) {
    LibraryFiles files;
    for (const std::filesystem::path& path : data_files(folder, ".glsl")) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        if (!text.str().empty()) {
            files.emplace(path.filename().string(), text.str());
        }
    }
    return files;
}

std::string golden_from_glsl(const std::string& glsl, const LibraryFiles& library) {
    const std::string_view text = glsl;
    std::string golden;
    std::size_t at = 0;
    while (at < text.size()) {
        std::string longest;
        std::size_t longest_size = 0;
        Bindings longest_bindings;
        Bindings bindings;
        for (const auto& [name, file] : library) {
            // Whole lines only: a file that does not end in a newline stays in the golden.
            const std::size_t size = file.back() == '\n' ? match(file, text, at, bindings) : 0;
            if (size > longest_size) {
                longest = name;
                longest_size = size;
                longest_bindings = bindings;
            }
        }
        if (longest_size > 0) {
            golden += std::string(k_marker) + longest;
            for (const auto& [key, value] : longest_bindings) {
                golden += " " + key + "=" + value;
            }
            golden += "\n";
            at += longest_size;
        } else {
            const std::string_view line = line_at(text, at);
            golden += line;
            at += line.size();
        }
    }
    return golden;
}

std::optional<std::string> glsl_from_golden(const std::string& golden, const LibraryFiles& library,
                                            std::string& error) {
    const std::string_view text = golden;
    std::string glsl;
    for (std::size_t at = 0; at < text.size();) {
        const std::string_view line = line_at(text, at);
        at += line.size();
        if (!line.starts_with(k_marker)) {
            glsl += line;
            continue;
        }
        std::istringstream words(std::string(line.substr(k_marker.size())));
        std::string name;
        words >> name;
        Bindings bindings;
        for (std::string word; words >> word;) {
            const std::size_t equals = word.find('=');
            bindings.emplace_back(word.substr(0, equals),
                                  equals == std::string::npos ? "" : word.substr(equals + 1));
        }
        const auto file = library.find(name);
        if (file == library.end()) {
            error = "the golden names glsl/library/" + name + ", which is not there";
            return std::nullopt;
        }
        const std::optional<std::string> instance = instantiate(file->second, bindings);
        if (!instance) {
            error = "the golden does not give every placeholder of glsl/library/" + name;
            return std::nullopt;
        }
        glsl += *instance;
    }
    return glsl;
}

} // namespace hf::test
