// Every row of the built-in table has GLSL that glslang accepts: instantiated with plausible
// array lengths (N = 2), wrapped in a fragment shader after core.glsl and the row's helpers.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/glsl_library.hpp"
#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/glsl_validate.hpp"

namespace hf {
namespace {

constexpr int k_n = 2;
constexpr int k_any_length = 8;

/// A length each Array parameter of `builtin` accepts when N = k_n.
std::vector<int> plausible_lengths(const Builtin& builtin) {
    std::vector<int> lengths;
    for (const ParamSpec& param : builtin.params) {
        if (param.kind != ArgKind::Array) {
            continue;
        }
        const ArrayLength& rule = param.length;
        if (rule.any) {
            lengths.push_back(k_any_length);
        } else {
            lengths.push_back(rule.per_n * k_n + rule.extra);
        }
    }
    return lengths;
}

/// The file names of a comma-separated list ("a.glsl, b.glsl"), in order.
std::vector<std::string> split_list(std::string_view list) {
    std::vector<std::string> files;
    while (!list.empty()) {
        const std::size_t comma = list.find(',');
        std::string_view item = list.substr(0, comma);
        const std::size_t begin = item.find_first_not_of(' ');
        if (begin != std::string_view::npos) {
            item = item.substr(begin, item.find_last_not_of(' ') - begin + 1);
            files.emplace_back(item);
        }
        list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
    }
    return files;
}

void add_helper(const std::string& file, std::set<std::string>& added, std::string& shader);

/// Appends the helpers named by the "// requires: a.glsl, b.glsl" lines of `text` (the
/// emitter's convention besides the rows' glsl_requires).
void add_declared_requirements(const std::string& text, std::set<std::string>& added,
                               std::string& shader) {
    constexpr std::string_view k_marker = "// requires:";
    std::size_t at = text.find(k_marker);
    while (at != std::string::npos) {
        const std::size_t begin = at + k_marker.size();
        const std::size_t end = text.find('\n', begin);
        const std::string_view list = std::string_view(text).substr(begin, end - begin);
        for (const std::string& file : split_list(list)) {
            add_helper(file, added, shader);
        }
        at = end == std::string::npos ? end : text.find(k_marker, end);
    }
}

/// Appends helper `file` to `shader` after the helpers it requires, each file once.
void add_helper(const std::string& file, std::set<std::string>& added, std::string& shader) {
    if (!added.insert(file).second) {
        return;
    }
    const std::string text = glsl_library_file(file);
    add_declared_requirements(text, added, shader);
    shader += text;
}

/// A fragment shader that calls the instance of `builtin` with zero-filled arrays; with
/// `interval`, its interval form (docs/interval.md) with vec2 arguments, after the point form
/// (an interval form may call it).
std::string test_shader(const Builtin& builtin, bool interval = false,
                        const std::vector<int>& shared = {}) {
    const std::vector<int> lengths = plausible_lengths(builtin);
    std::string shader = "#version 450\n";
    std::set<std::string> added;
    add_helper("core.glsl", added, shader);
    if (interval) {
        add_helper("interval_core.glsl", added, shader);
    }
    for (const std::string& helper : split_list(builtin.glsl_requires)) {
        add_helper(helper, added, shader);
    }
    // A file without placeholders (math.glsl) is a helper: included once.
    auto add_instance = [&](std::string_view file, const std::string& text) {
        if (text.find("HF_SUFFIX") == std::string::npos &&
            glsl_library_file(file).find("HF_SUFFIX") == std::string::npos) {
            add_helper(std::string(file), added, shader);
            return;
        }
        add_declared_requirements(text, added, shader);
        shader += text;
    };
    add_instance(builtin.glsl_file, glsl_instance_text(builtin, lengths, shared));
    if (interval) {
        for (const std::string& helper : split_list(builtin.glsl_interval_requires)) {
            add_helper(helper, added, shader);
        }
        add_instance(builtin.glsl_interval_file,
                     glsl_interval_instance_text(builtin, lengths, shared));
    }
    const std::string type = interval ? "vec2" : "float";
    shader += "\nlayout(location = 0) out vec4 o_color;\nvoid main() {\n";
    std::string call = (interval ? glsl_interval_instance_name(builtin, lengths, shared)
                                 : glsl_instance_name(builtin, lengths, shared)) +
                       "(";
    std::size_t next_array = 0;
    bool first = true;
    for (std::size_t k = 0; k < builtin.params.size(); ++k) {
        if (!shared.empty() && shared[k] != static_cast<int>(k)) {
            next_array += builtin.params[k].kind == ArgKind::Array ? 1 : 0;
            continue;
        }
        call += first ? "" : ", ";
        first = false;
        if (builtin.params[k].kind == ArgKind::Array) {
            const std::string name = "a" + std::to_string(k);
            const std::string length = std::to_string(lengths[next_array++]);
            shader += "    " + type + " " + name + "[" + length + "];\n";
            shader += "    for (int i = 0; i < " + length + "; ++i) {\n        " + name + "[i] = " +
                      type + "(0.0);\n    }\n";
            call += name;
        } else {
            call += type + "(0.5)";
        }
    }
    shader += "    o_color = vec4(" + call + ")" + (interval ? ", 0.0, 0.0" : "") + ");\n}\n";
    return shader;
}

TEST(GlslLibrary, EveryBuiltinCompiles) {
    ASSERT_FALSE(builtins().empty());
    for (const Builtin& builtin : builtins()) {
        SCOPED_TRACE(std::string(builtin.display_name));
        std::string shader;
        ASSERT_NO_THROW(shader = test_shader(builtin));
        const GlslCheck check = validate_glsl_fragment(shader);
        EXPECT_TRUE(check.ok) << check.log << "\n--- shader ---\n" << shader;
    }
}

// Every interval form (docs/interval.md) compiles, and a row has a GLSL interval form exactly when
// it has a CPU one.
TEST(GlslLibrary, EveryIntervalFormCompiles) {
    for (const Builtin& builtin : builtins()) {
        SCOPED_TRACE(std::string(builtin.display_name));
        EXPECT_EQ(builtin.interval != nullptr, !builtin.glsl_interval_file.empty());
        if (builtin.glsl_interval_file.empty()) {
            continue;
        }
        std::string shader;
        ASSERT_NO_THROW(shader = test_shader(builtin, true));
        const GlslCheck check = validate_glsl_fragment(shader);
        EXPECT_TRUE(check.ok) << check.log << "\n--- shader ---\n" << shader;
    }
}

// An array passed as several arguments of a function that writes into one of them is one
// parameter of the instance (glsl_library.hpp, SharedArrays): GLSL copies `inout` arrays, and
// hfConvArc(x, c, r, t, k, t, S, T) must see its writes to angle in theta, as the reference.
TEST(GlslLibrary, SharedArraysAreOneParameter) {
    const Builtin* arc = find_builtin("hfconvarc");
    ASSERT_NE(arc, nullptr);
    const std::vector<int> lengths = {3, 6, 2, 2, 6, 2, 2};
    const std::vector<int> shared = {0, 1, 2, 3, 4, 3, 6, 7};
    EXPECT_EQ(glsl_instance_name(*arc, lengths, shared), "hf_convarc_3_6_2_2_6_2_2_5is3");
    const std::string text = glsl_instance_text(*arc, lengths, shared);
    EXPECT_NE(text.find("#define angle theta\nfloat hf_convarc_3_6_2_2_6_2_2_5is3(float x[3], "),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("float angle["), std::string::npos) << text;
    EXPECT_NE(text.find("#undef angle\n"), std::string::npos) << text;
    for (const bool interval : {false, true}) {
        const std::string shader = test_shader(*arc, interval, shared);
        const GlslCheck check = validate_glsl_fragment(shader);
        EXPECT_TRUE(check.ok) << check.log << "\n--- shader ---\n" << shader;
    }
}

TEST(GlslLibrary, IntervalNameHasTheSameSuffix) {
    const Builtin* sphere = find_builtin("hfsphere");
    ASSERT_NE(sphere, nullptr);
    const std::vector<int> lengths = {3, 3};
    EXPECT_EQ(glsl_interval_instance_name(*sphere, lengths), "hf_sphere_iv_3_3");
    const std::string text = glsl_interval_instance_text(*sphere, lengths);
    EXPECT_NE(text.find("vec2 hf_sphere_iv_3_3(vec2 x[3], vec2 center[3], vec2 r)"),
              std::string::npos)
        << text;
}

TEST(GlslLibrary, InstanceNameHasOneSuffixPerArray) {
    const Builtin* blobby = find_builtin("hfblobby");
    ASSERT_NE(blobby, nullptr);
    const std::vector<int> lengths = {3, 2, 2, 2, 2, 2};
    EXPECT_EQ(glsl_instance_name(*blobby, lengths), "hf_blobby_3_2_2_2_2_2");
    const Builtin* sqrt_row = find_builtin("sqrt");
    ASSERT_NE(sqrt_row, nullptr);
    EXPECT_EQ(glsl_instance_name(*sqrt_row, {}), "hf_sqrt");
}

TEST(GlslLibrary, InstanceTextReplacesPlaceholders) {
    const Builtin* sphere = find_builtin("hfsphere");
    ASSERT_NE(sphere, nullptr);
    const std::vector<int> lengths = {3, 3};
    const std::string text = glsl_instance_text(*sphere, lengths);
    EXPECT_NE(text.find("float hf_sphere_3_3(float x[3], float center[3], float r)"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("HF_SUFFIX"), std::string::npos) << text;
    EXPECT_EQ(text.find("HF_LEN_"), std::string::npos) << text;
}

TEST(GlslLibrary, WrongNumberOfLengthsThrows) {
    const Builtin* sphere = find_builtin("hfsphere");
    ASSERT_NE(sphere, nullptr);
    const std::vector<int> too_few = {3};
    EXPECT_THROW(glsl_instance_text(*sphere, too_few), std::invalid_argument);
    EXPECT_THROW(glsl_instance_name(*sphere, too_few), std::invalid_argument);
}

TEST(GlslLibrary, UnknownFileThrows) {
    EXPECT_THROW(glsl_source("library/no_such_file.glsl"), std::runtime_error);
}

TEST(GlslLibrary, ReadsFromDirectoryInEnvironment) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "hfsketch_glsl_source_test";
    std::filesystem::create_directories(dir / "library");
    std::ofstream(dir / "library" / "core.glsl") << "// edited on disk\n";
    ASSERT_EQ(setenv("HFSKETCH_GLSL_DIR", dir.c_str(), 1), 0);
    const std::string text = glsl_source("library/core.glsl");
    unsetenv("HFSKETCH_GLSL_DIR");
    std::filesystem::remove_all(dir);
    EXPECT_EQ(text, "// edited on disk\n");
}

TEST(GlslValidate, ReportsErrors) {
    const GlslCheck check =
        validate_glsl_fragment("#version 450\nlayout(location = 0) out vec4 o_color;\n"
                               "void main() { o_color = vec4(undefined_name); }\n");
    EXPECT_FALSE(check.ok);
    EXPECT_NE(check.log.find("undefined_name"), std::string::npos) << check.log;
}

TEST(GlslValidate, AcceptsValidShader) {
    const GlslCheck check =
        validate_glsl_fragment("#version 450\nlayout(location = 0) out vec4 o_color;\n"
                               "void main() { o_color = vec4(1.0); }\n");
    EXPECT_TRUE(check.ok) << check.log;
}

} // namespace
} // namespace hf
