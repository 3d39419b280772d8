// The built-in table as a whole: order, names, lookup and the shape of every row.

#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"

namespace hf {
namespace {

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

TEST(Builtins, GroupsFollowLibraryOrder) {
    const auto all = builtins();
    ASSERT_FALSE(all.empty());
    for (std::size_t i = 1; i < all.size(); ++i) {
        EXPECT_LE(all[i - 1].group, all[i].group)
            << all[i - 1].display_name << " before " << all[i].display_name;
    }
}

TEST(Builtins, EveryRowIsWellFormed) {
    std::set<std::string_view> names;
    for (const Builtin& row : builtins()) {
        SCOPED_TRACE(std::string(row.display_name));
        EXPECT_TRUE(names.insert(row.name).second) << "duplicate name";
        EXPECT_EQ(row.name, lower(row.display_name));
        EXPECT_NE(row.cpu, nullptr);
        EXPECT_TRUE(row.glsl_name.starts_with("hf_"));
        EXPECT_TRUE(row.glsl_file.ends_with(".glsl"));
        int defines_n = 0;
        bool uses_n = false;
        for (const ParamSpec& param : row.params) {
            defines_n += param.length.defines_n ? 1 : 0;
            uses_n = uses_n || param.length.per_n > 0;
            if (param.kind == ArgKind::Real) {
                EXPECT_FALSE(param.mutated);
            }
        }
        EXPECT_LE(defines_n, 1);
        EXPECT_EQ(uses_n, defines_n == 1) << "per-N lengths need exactly one defining array";
    }
}

TEST(Builtins, FindsByLowerCaseName) {
    const Builtin* sphere = find_builtin("hfsphere");
    ASSERT_NE(sphere, nullptr);
    EXPECT_EQ(sphere->display_name, "hfSphere");
    EXPECT_EQ(sphere->group, BuiltinGroup::Primitive);
    EXPECT_EQ(find_builtin("hfSphere"), nullptr);
    EXPECT_EQ(find_builtin("no_such_function"), nullptr);
    const Builtin* sqrt_row = find_builtin("sqrt");
    ASSERT_NE(sqrt_row, nullptr);
    EXPECT_EQ(sqrt_row->group, BuiltinGroup::Builtin);
}

TEST(Builtins, TransformationsWriteTheirFirstArgument) {
    for (const Builtin& row : builtins()) {
        if (row.group == BuiltinGroup::Transformation) {
            SCOPED_TRACE(std::string(row.display_name));
            ASSERT_FALSE(row.params.empty());
            EXPECT_EQ(row.params[0].kind, ArgKind::Array);
            EXPECT_TRUE(row.params[0].mutated);
        }
    }
}

} // namespace
} // namespace hf
