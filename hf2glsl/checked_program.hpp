#pragma once
// A program that passed the checker: the annotated tree plus the frame layout of each object.
// Both back ends (CPU evaluator, GLSL emitter) read only this.

#include <string>
#include <vector>

#include "hf2glsl/ast.hpp"
#include "hf2glsl/diagnostics.hpp"

namespace hf {

/// The three header arrays always take array slots 0, 1 and 2.
inline constexpr int k_slot_x = 0;
inline constexpr int k_slot_a = 1;
inline constexpr int k_slot_s = 2;

/// One array of an object's frame.
struct ArraySlot {
    std::string name;
    int length = 0;
    /// Some read may see an unassigned element: the GLSL back end keeps per-element flags.
    bool tracked = false;
};

/// One scalar of an object's frame (slots in order of first assignment in the text).
struct ScalarSlot {
    std::string name;
    /// Some read may see it unassigned: the GLSL back end keeps an "assigned" flag.
    bool tracked = false;
};

/// Where an object's values live.
struct ObjectLayout {
    std::vector<ScalarSlot> scalars;
    std::vector<ArraySlot> arrays; ///< x, a, s, then the declared arrays in order
};

struct CheckedProgram {
    SourceFile source;
    Program program;
    std::vector<ObjectLayout> layouts; ///< parallel to program.objects
    int main_object = 0;
};

} // namespace hf
