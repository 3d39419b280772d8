#pragma once
// The built-in table in parts: one accessor per section of LIBRARY.md. builtins() joins them in
// this order.

#include <span>

#include "hf2glsl/builtins.hpp"

namespace hf {

/// Section 1: sqrt, exp, ..., mod, atan2, ceil, floor, int, frac (library/math.cpp).
std::span<const Builtin> math_builtins();
/// Section 2: hfSphere ... hfBezierVolume (library/primitives.cpp).
std::span<const Builtin> primitive_builtins();
/// Section 3: hfConvPoint ... hfConvArc (library/convolution.cpp).
std::span<const Builtin> convolution_builtins();
/// Section 4: hfScale3D ... hfSpaceMapExp (library/transformations.cpp).
std::span<const Builtin> transformation_builtins();
/// Section 5: hfBlendUni, hfBlendInt (library/blends.cpp).
std::span<const Builtin> blend_builtins();
/// Section 6: distance primitives and SARDEF operations (library/distance.cpp).
std::span<const Builtin> distance_builtins();
/// Section 7: attribute functions (library/attributes.cpp).
std::span<const Builtin> attribute_builtins();

} // namespace hf
