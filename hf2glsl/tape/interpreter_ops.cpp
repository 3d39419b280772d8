#include "hf2glsl/tape/interpreter_ops.hpp"

#include <cstddef>

#include "hf2glsl/tape/gpu_tape.hpp"

namespace hf::tape {

namespace {

struct OpGlsl {
    Op op;
    const char* point;
    const char* interval;
};

// In HF_TAPE_OPS order (checked below). The point form calls the GLSL library's own functions
// (glsl/library/core.glsl, math.glsl), the interval form their interval twins
// (interval_core.glsl, iv_math.glsl), as the emitter does for the built-ins.
constexpr OpGlsl k_op_glsl[] = {
    {Op::Constant, "v = uintBitsToFloat(w.y);", "v = vec2(uintBitsToFloat(w.y));"},
    {Op::X, "v = p.x;", "v = hf_tape_box_x;"},
    {Op::Y, "v = p.y;", "v = hf_tape_box_y;"},
    {Op::Z, "v = p.z;", "v = hf_tape_box_z;"},
    {Op::Neg, "v = -a;", "v = hf_iv_neg(a);"},
    {Op::Not, "v = hf_truthy(a) ? 0.0 : 1.0;", "v = hf_iv_not(a);"},
    {Op::Square, "v = a * a;", "v = hf_iv_square(a);"},
    {Op::Sqrt, "v = hf_sqrt(a);", "v = hf_sqrt_iv(a);"},
    {Op::Exp, "v = hf_exp(a);", "v = hf_exp_iv(a);"},
    {Op::Log, "v = hf_log(a);", "v = hf_log_iv(a);"},
    {Op::Logd, "v = hf_logd(a);", "v = hf_logd_iv(a);"},
    {Op::Sin, "v = hf_sin(a);", "v = hf_sin_iv(a);"},
    {Op::Cos, "v = hf_cos(a);", "v = hf_cos_iv(a);"},
    {Op::Tan, "v = hf_tan(a);", "v = hf_tan_iv(a);"},
    {Op::Asin, "v = hf_asin(a);", "v = hf_asin_iv(a);"},
    {Op::Acos, "v = hf_acos(a);", "v = hf_acos_iv(a);"},
    {Op::Atan, "v = hf_atan(a);", "v = hf_atan_iv(a);"},
    {Op::Abs, "v = hf_abs(a);", "v = hf_abs_iv(a);"},
    {Op::Sinh, "v = hf_sinh(a);", "v = hf_sinh_iv(a);"},
    {Op::Cosh, "v = hf_cosh(a);", "v = hf_cosh_iv(a);"},
    {Op::Tanh, "v = hf_tanh(a);", "v = hf_tanh_iv(a);"},
    {Op::Sign, "v = hf_sign(a);", "v = hf_sign_iv(a);"},
    {Op::Ceil, "v = hf_ceil(a);", "v = hf_ceil_iv(a);"},
    {Op::Floor, "v = hf_floor(a);", "v = hf_floor_iv(a);"},
    {Op::Int, "v = hf_int(a);", "v = hf_int_iv(a);"},
    {Op::Frac, "v = hf_frac(a);", "v = hf_frac_iv(a);"},
    {Op::RoundHalfUp, "v = hf_round_half_up(a);", "v = hf_iv_round_half_up(a);"},
    {Op::Add, "v = a + b;", "v = hf_iv_add(a, b);"},
    {Op::Sub, "v = a - b;", "v = hf_iv_sub(a, b);"},
    {Op::Mul, "v = a * b;", "v = hf_iv_mul(a, b);"},
    {Op::Div, "v = hf_divide(a, b);", "v = hf_iv_divide(a, b);"},
    {Op::Pow, "v = hf_tape_power(a, b);", "v = hf_iv_power(a, b);"},
    {Op::Mod, "v = hf_mod(a, b);", "v = hf_mod_iv(a, b);"},
    {Op::Atan2, "v = hf_atan2(a, b);", "v = hf_atan2_iv(a, b);"},
    {Op::Min, "v = hf_min(a, b);", "v = hf_min_iv(a, b);"},
    {Op::Max, "v = hf_max(a, b);", "v = hf_max_iv(a, b);"},
    {Op::Union, "v = hf_set_union(a, b);", "v = hf_iv_set_union(a, b);"},
    {Op::Intersection, "v = hf_set_intersection(a, b);", "v = hf_iv_set_intersection(a, b);"},
    {Op::Subtraction, "v = hf_set_subtraction(a, b);", "v = hf_iv_set_subtraction(a, b);"},
    {Op::Less, "v = a < b ? 1.0 : 0.0;", "v = hf_iv_less(a, b);"},
    {Op::LessEqual, "v = a <= b ? 1.0 : 0.0;", "v = hf_iv_less_equal(a, b);"},
    {Op::Equal, "v = hf_equal(a, b);", "v = hf_iv_equal(a, b);"},
    {Op::NotEqual, "v = hf_not_equal(a, b);", "v = hf_iv_not_equal(a, b);"},
    {Op::And, "v = hf_truthy(a) && hf_truthy(b) ? 1.0 : 0.0;", "v = hf_iv_and(a, b);"},
    {Op::Or, "v = hf_truthy(a) || hf_truthy(b) ? 1.0 : 0.0;", "v = hf_iv_or(a, b);"},
    {Op::Select, "v = hf_truthy(a) ? b : c;",
     "{ int truth = hf_iv_truth(a); v = truth > 0 ? b : (truth == 0 ? c : hf_iv_hull(b, c)); }"},
    {Op::FailIf, "if (hf_truthy(a)) { hf_fail(); }", "if (hf_iv_truth(a) > 0) { hf_fail(); }"},
};

constexpr const char* k_op_names[] = {
#define HF_TAPE_NAME(name, spelling, operands, fails) #name,
    HF_TAPE_OPS(HF_TAPE_NAME)
#undef HF_TAPE_NAME
};

constexpr bool rows_in_op_order() {
    if (std::size(k_op_glsl) != std::size(k_op_names)) {
        return false;
    }
    for (std::size_t k = 0; k < std::size(k_op_glsl); ++k) {
        if (static_cast<std::size_t>(k_op_glsl[k].op) != k) {
            return false;
        }
    }
    return true;
}
static_assert(rows_in_op_order(), "k_op_glsl needs one row per HF_TAPE_OPS operation, in order");

const OpGlsl& row(Op op) { return k_op_glsl[static_cast<std::size_t>(op)]; }

} // namespace

const char* point_glsl(Op op) { return row(op).point; }

const char* interval_glsl(Op op) { return row(op).interval; }

std::string interpreter_cases(bool interval, std::uint32_t op_groups) {
    std::string text;
    // Group 0 first, then each optional group, as the interpreter's files had them by hand.
    for (const std::uint32_t group :
         {0u, k_logic_ops, k_rounding_ops, k_exponential_ops, k_trigonometry_ops}) {
        if (group != 0 && (op_groups & group) == 0) {
            continue;
        }
        for (std::size_t k = 0; k < std::size(k_op_glsl); ++k) {
            const OpGlsl& op = k_op_glsl[k];
            if (op_group(op.op) == group) {
                text += std::string("HF_TAPE_CASE(HF_OP_") + k_op_names[k] + ") " +
                        (interval ? op.interval : op.point) + "\n";
            }
        }
    }
    return text;
}

} // namespace hf::tape
