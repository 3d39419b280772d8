// LIBRARY.md section 7: the attribute functions of HyperFun 2 (the `s` array). They parse and
// type-check with the kinds of the reference's registration table (int_global.c), but nothing
// computes attributes yet: every one evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twins: glsl/library/a_*.glsl, which do the same.

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using library::Args;
using library::k_real;

/// What every attribute function computes until colour output exists.
double eval_attribute_placeholder(Args, EvalStatus&) { return 0.0; }

/// Its interval form: 0, arrays unchanged (docs/interval.md).
Interval iv_attribute_placeholder(std::span<const IntervalArg>, IntervalStatus&) {
    return iv::point(0.0);
}

/// An array argument of any length that the function only reads.
constexpr ParamSpec k_array{ArgKind::Array, {.any = true}};
/// An array argument of any length that the reference writes into (an output of attributes;
/// hfA_Crackles and hfA_Circles also write one element past the attributes they read).
constexpr ParamSpec k_output{ArgKind::Array, {.any = true}, true};

// Parameter lists in HyperFun order; the names are those of the reference's file headers.

/// (x, borne1, borne2, freq): `x` is a coordinate value here.
constexpr ParamSpec k_wave[] = {k_real, k_real, k_real, k_real};
/// (x, block_size, gap_size, output, input_block, input_gap)
constexpr ParamSpec k_checker_board[] = {k_array, k_array, k_array, k_output, k_array, k_array};
/// (f1, f2, output, input1, input2, operator)
constexpr ParamSpec k_union[] = {k_real, k_real, k_output, k_array, k_array, k_real};
/// (x, output, freq, input_attr, input_map)
constexpr ParamSpec k_crackles[] = {k_array, k_output, k_real, k_output, k_array};
/// (x, output, input_attr, input_map)
constexpr ParamSpec k_circles[] = {k_array, k_output, k_output, k_array};
/// (x, freq, phase)
constexpr ParamSpec k_noise_g[] = {k_array, k_real, k_real};
/// (x)
constexpr ParamSpec k_noise_p[] = {k_array};
/// (x, freq)
constexpr ParamSpec k_turbulence[] = {k_array, k_real};
/// (f, s, r, g, b): the reference sets s[1..3] = r, g, b where f >= 0.
constexpr ParamSpec k_set_color[] = {k_real, k_output, k_real, k_real, k_real};
/// (f, s, s1)
constexpr ParamSpec k_set_attributes[] = {k_real, k_output, k_array};
/// (s, s1, s2, f, fmin, fmax)
constexpr ParamSpec k_lerp[] = {k_output, k_array, k_array, k_real, k_real, k_real};
/// (f, a, b); also hfA_Pulse.
constexpr ParamSpec k_three_reals[] = {k_real, k_real, k_real};
/// (a)
constexpr ParamSpec k_one_real[] = {k_real};
/// (f, a); also hfA_Modulo (a, b).
constexpr ParamSpec k_two_reals[] = {k_real, k_real};
/// (t, output, input_attr, input_map)
constexpr ParamSpec k_look_up_table[] = {k_real, k_output, k_array, k_array};
/// (s, knots, x, xmin, xmax)
constexpr ParamSpec k_spline[] = {k_output, k_array, k_real, k_real, k_real};
/// (input, output): hfA_RGBToHSV and hfA_HSVToRGB.
constexpr ParamSpec k_convert[] = {k_array, k_output};

constexpr BuiltinGroup k_group = BuiltinGroup::Attribute;
constexpr CpuImpl k_cpu = eval_attribute_placeholder;
constexpr IntervalImpl k_interval = iv_attribute_placeholder;

// hfA_SmoothStep is registered with arity 6 but only three kinds, so no call of it parses in
// the reference; its code reads (f, a, b) as hfA_Clamp's does, which is the signature used here.
constexpr Builtin k_rows[] = {
    {"hfa_wave", "hfA_Wave", k_group, k_wave, k_cpu, "hf_a_wave", "a_wave.glsl", "", k_interval, "iv_a_wave.glsl", ""},
    {"hfa_checkerboard", "hfA_CheckerBoard", k_group, k_checker_board, k_cpu, "hf_a_checkerboard",
     "a_checker_board.glsl", "", k_interval, "iv_a_checker_board.glsl", ""},
    {"hfa_union", "hfA_Union", k_group, k_union, k_cpu, "hf_a_union", "a_union.glsl", "", k_interval, "iv_a_union.glsl", ""},
    {"hfa_crackles", "hfA_Crackles", k_group, k_crackles, k_cpu, "hf_a_crackles", "a_crackles.glsl",
     "", k_interval, "iv_a_crackles.glsl", ""},
    {"hfa_circles", "hfA_Circles", k_group, k_circles, k_cpu, "hf_a_circles", "a_circles.glsl", "", k_interval, "iv_a_circles.glsl", ""},
    {"hfa_noiseg", "hfA_NoiseG", k_group, k_noise_g, k_cpu, "hf_a_noiseg", "a_noise_g.glsl", "", k_interval, "iv_a_noise_g.glsl", ""},
    {"hfa_noisep", "hfA_NoiseP", k_group, k_noise_p, k_cpu, "hf_a_noisep", "a_noise_p.glsl", "", k_interval, "iv_a_noise_p.glsl", ""},
    {"hfa_turbulence", "hfA_Turbulence", k_group, k_turbulence, k_cpu, "hf_a_turbulence",
     "a_turbulence.glsl", "", k_interval, "iv_a_turbulence.glsl", ""},
    {"hfa_setcolor", "hfA_SetColor", k_group, k_set_color, k_cpu, "hf_a_setcolor",
     "a_set_color.glsl", "", k_interval, "iv_a_set_color.glsl", ""},
    {"hfa_setattributes", "hfA_SetAttributes", k_group, k_set_attributes, k_cpu,
     "hf_a_setattributes", "a_set_attributes.glsl", "", k_interval, "iv_a_set_attributes.glsl", ""},
    {"hfa_lerp", "hfA_Lerp", k_group, k_lerp, k_cpu, "hf_a_lerp", "a_lerp.glsl", "", k_interval, "iv_a_lerp.glsl", ""},
    {"hfa_cerp", "hfA_Cerp", k_group, k_lerp, k_cpu, "hf_a_cerp", "a_cerp.glsl", "", k_interval, "iv_a_cerp.glsl", ""},
    {"hfa_clamp", "hfA_Clamp", k_group, k_three_reals, k_cpu, "hf_a_clamp", "a_clamp.glsl", "", k_interval, "iv_a_clamp.glsl", ""},
    {"hfa_floor", "hfA_Floor", k_group, k_one_real, k_cpu, "hf_a_floor", "a_floor.glsl", "", k_interval, "iv_a_floor.glsl", ""},
    {"hfa_pulse", "hfA_Pulse", k_group, k_three_reals, k_cpu, "hf_a_pulse", "a_pulse.glsl", "", k_interval, "iv_a_pulse.glsl", ""},
    {"hfa_lookuptable", "hfA_LookUpTable", k_group, k_look_up_table, k_cpu, "hf_a_lookuptable",
     "a_look_up_table.glsl", "", k_interval, "iv_a_look_up_table.glsl", ""},
    {"hfa_smoothlookuptable", "hfA_SmoothLookUpTable", k_group, k_look_up_table, k_cpu,
     "hf_a_smoothlookuptable", "a_smooth_look_up_table.glsl", "", k_interval, "iv_a_smooth_look_up_table.glsl", ""},
    {"hfa_step", "hfA_Step", k_group, k_two_reals, k_cpu, "hf_a_step", "a_step.glsl", "", k_interval, "iv_a_step.glsl", ""},
    {"hfa_smoothstep", "hfA_SmoothStep", k_group, k_three_reals, k_cpu, "hf_a_smoothstep",
     "a_smooth_step.glsl", "", k_interval, "iv_a_smooth_step.glsl", ""},
    {"hfa_modulo", "hfA_Modulo", k_group, k_two_reals, k_cpu, "hf_a_modulo", "a_modulo.glsl", "", k_interval, "iv_a_modulo.glsl", ""},
    {"hfa_spline", "hfA_Spline", k_group, k_spline, k_cpu, "hf_a_spline", "a_spline.glsl", "", k_interval, "iv_a_spline.glsl", ""},
    {"hfa_rgbtohsv", "hfA_RGBToHSV", k_group, k_convert, k_cpu, "hf_a_rgbtohsv",
     "a_rgb_to_hsv.glsl", "", k_interval, "iv_a_rgb_to_hsv.glsl", ""},
    {"hfa_hsvtorgb", "hfA_HSVToRGB", k_group, k_convert, k_cpu, "hf_a_hsvtorgb",
     "a_hsv_to_rgb.glsl", "", k_interval, "iv_a_hsv_to_rgb.glsl", ""},
};

} // namespace

std::span<const Builtin> attribute_builtins() { return k_rows; }

} // namespace hf
