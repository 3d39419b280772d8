// The table of built-ins: the section tables of hf2glsl/library/ joined in LIBRARY.md order.

#include "hf2glsl/builtins.hpp"

#include <string_view>
#include <unordered_map>
#include <vector>

#include "hf2glsl/library/groups.hpp"

namespace hf {
namespace {

std::vector<Builtin> join_groups() {
    std::vector<Builtin> all;
    for (const std::span<const Builtin> group :
         {math_builtins(), primitive_builtins(), convolution_builtins(), transformation_builtins(),
          blend_builtins(), distance_builtins(), attribute_builtins()}) {
        all.insert(all.end(), group.begin(), group.end());
    }
    return all;
}

std::unordered_map<std::string_view, const Builtin*> index_by_name() {
    std::unordered_map<std::string_view, const Builtin*> index;
    for (const Builtin& builtin : builtins()) {
        index.emplace(builtin.name, &builtin);
    }
    return index;
}

} // namespace

std::span<const Builtin> builtins() {
    static const std::vector<Builtin> all = join_groups();
    return all;
}

const Builtin* find_builtin(std::string_view lowercase_name) {
    static const std::unordered_map<std::string_view, const Builtin*> index = index_by_name();
    const auto found = index.find(lowercase_name);
    return found == index.end() ? nullptr : found->second;
}

} // namespace hf
