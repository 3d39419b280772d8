// Shader files: the copies embedded at build time, or the files of $HFSKETCH_GLSL_DIR.

#include "hf2glsl/glsl_sources.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hf2glsl/glsl_embedded.hpp"

namespace hf {
namespace {

std::string read_from_disk(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::runtime_error("cannot read shader file " + path.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

std::string glsl_source(std::string_view name) {
    const char* dir = std::getenv("HFSKETCH_GLSL_DIR");
    if (dir != nullptr && *dir != '\0') {
        return read_from_disk(std::filesystem::path(dir) / name);
    }
    for (const embedded::GlslFile& file : embedded::k_glsl_files) {
        if (file.name == name) {
            return std::string(file.text);
        }
    }
    throw std::runtime_error("no shader file named " + std::string(name) + " is built in");
}

} // namespace hf
