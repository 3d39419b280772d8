// The CPU renderer on the tape (render_cpu with Evaluation::Tape, cpu_renderer.hpp): the same
// pictures as the tree evaluator, the marching on shorter tile tapes, and the refusal of a model
// without a tape; Evaluator::focus's contract (evaluator.hpp).

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/simplify.hpp"
#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/cpu_reference/evaluation_choice.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

struct Case {
    const char* model;
    Style style;
};

class CpuTape : public testing::TestWithParam<Case> {};

TEST_P(CpuTape, draws_the_tree_evaluators_picture) {
    const CompileResult model = compile_model(std::string(GetParam().model) + ".hf");
    RenderOptions options = options_for(model, GetParam().style, 64);
    options.evaluation = Evaluation::Tree;
    const RenderResult tree = render_cpu(model, options, 2);
    options.evaluation = Evaluation::Tape;
    const RenderResult taped = render_cpu(model, options, 2);
    EXPECT_EQ(tree.stats.evaluation, "tree");
    EXPECT_EQ(taped.stats.evaluation, "tape");
    EXPECT_GT(taped.stats.tape_instructions, 0);
    EXPECT_GT(taped.stats.hits, 0);
    EXPECT_EQ(taped.stats.hits, tree.stats.hits);
    EXPECT_EQ(taped.hit_mask, tree.hit_mask);
    EXPECT_EQ(taped.hit_t, tree.hit_t);
    EXPECT_EQ(taped.image.pixels, tree.image.pixels);
}

INSTANTIATE_TEST_SUITE_P(
    Models, CpuTape,
    testing::Values(Case{"sphere", Style::Strokes}, Case{"chair", Style::Strokes},
                    Case{"loops", Style::Dither8}, Case{"sample", Style::Shaded},
                    Case{"gimbal", Style::Dither4}, Case{"still_life", Style::ColourPencil}),
    [](const testing::TestParamInfo<Case>& c) { return std::string(c.param.model); });

TEST(CpuTapeTiles, shorten_the_marching_of_a_union_model) {
    const CompileResult model = compile_model("chair.hf");
    RenderOptions options = options_for(model, Style::Strokes, 64);
    options.evaluation = Evaluation::Tape;
    const RenderResult result = render_cpu(model, options, 2);
    EXPECT_EQ(result.stats.evaluation, "tape");
    ASSERT_GT(result.stats.tape_tiles, 0);
    const double mean = static_cast<double>(result.stats.tile_tape_instructions) /
                        static_cast<double>(result.stats.tape_tiles);
    EXPECT_LT(mean, 0.9 * static_cast<double>(result.stats.tape_instructions));
}

TEST(CpuTapeTiles, are_not_made_for_the_lipschitz_marching) {
    const CompileResult model = compile_model("chair.hf");
    RenderOptions options = options_for(model, Style::Shaded, 32);
    options.evaluation = Evaluation::Tape;
    options.marching = Marching::Lipschitz;
    options.lipschitz = 5;
    const RenderResult result = render_cpu(model, options, 1);
    EXPECT_EQ(result.stats.evaluation, "tape");
    EXPECT_EQ(result.stats.tape_tiles, 0);
}

// A loop whose trip count depends on the point: no tape. It never runs in the box below.
const char* const k_point_loop_model = R"(
my_model(x[3], a[1])
{
  i = 0;
  while x[3] < -3.9 loop
    i = i + 1;
  endloop;
  my_model = 1 - x[1]*x[1] - x[2]*x[2] - x[3]*x[3] - i;
}
)";

TEST(CpuTapeRefusal, names_why_a_model_has_no_tape) {
    const CompileResult model = compile_text(k_point_loop_model);
    RenderOptions options = options_for(model, Style::Shaded, 16);
    options.bbox = Bbox{{-2, -2, -2}, {2, 2, 2}};
    options.evaluation = Evaluation::Tape;
    try {
        render_cpu(model, options, 1);
        FAIL() << "a model without a tape was rendered with Evaluation::Tape";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot be evaluated as a tape"), std::string::npos)
            << e.what();
    }
    options.evaluation = Evaluation::Automatic;
    const RenderResult result = render_cpu(model, options, 1);
    EXPECT_EQ(result.stats.evaluation, "tree");
    EXPECT_GT(result.stats.hits, 0);
    options.evaluation = Evaluation::Glsl;
    EXPECT_THROW(render_cpu(model, options, 1), std::invalid_argument);
}

// Automatic picks by timing: only models far apart are asserted (loops.hf's tape is about 13
// times faster than its tree, sardef.hf's SARDEF bisections about 29 times slower).
TEST(CpuEvaluationChoice, takes_the_faster_evaluator) {
    const CompileResult loops = compile_model("loops.hf");
    EXPECT_EQ(choose_cpu_evaluation(loops, options_for(loops, Style::Shaded, 16)),
              Evaluation::Tape);
    const CompileResult sardef = compile_model("sardef.hf");
    EXPECT_EQ(choose_cpu_evaluation(sardef, options_for(sardef, Style::Shaded, 16)),
              Evaluation::Tree);
    const CompileResult no_tape = compile_text(k_point_loop_model);
    EXPECT_EQ(choose_cpu_evaluation(no_tape, options_for(no_tape, Style::Shaded, 16)),
              Evaluation::Tree);
}

TEST(EvaluatorFocus, gives_the_sign_in_the_box_and_the_value_outside_sign_calls) {
    const CompileResult model = compile_text(R"(
my_model(x[3], a[1])
{
  left = 1 - (x[1] + 2)*(x[1] + 2) - x[2]*x[2] - x[3]*x[3];
  right = 1 - (x[1] - 2)*(x[1] - 2) - x[2]*x[2] - x[3]*x[3];
  my_model = left | right;
}
)");
    const tape::LowerResult lowered = tape::lower(*model.program, {});
    ASSERT_TRUE(lowered.tape);
    auto whole = std::make_shared<const tape::Tape>(*lowered.tape);
    hf::Evaluator f(model.program, {});
    EXPECT_THROW(f.focus(*whole), std::logic_error) << "focus needs a tape";
    f.use_tape(whole);
    const glm::dvec3 lo(1.0, -1.5, -1.5);
    const glm::dvec3 hi(3.0, 1.5, 1.5);
    const tape::Tape right_only = tape::simplify(*whole, lo, hi);
    ASSERT_LT(right_only.instructions.size(), whole->instructions.size());
    hf::Evaluator tree(model.program, {});
    f.focus(right_only);
    int differing_values = 0;
    for (int i = 0; i <= 20; ++i) {
        const glm::dvec3 p = lo + (hi - lo) * (static_cast<double>(i) / 20.0);
        const double exact = tree.value(p);
        EXPECT_EQ(f.sign_value(p) >= 0.0, exact >= 0.0) << "at i = " << i;
        EXPECT_EQ(f.value(p), exact) << "value() stays the whole field's";
        differing_values += f.sign_value(p) != exact ? 1 : 0;
    }
    EXPECT_GT(differing_values, 0) << "the focused tape is the right sphere alone";
    const glm::dvec3 near_left(-2.0, 0.0, 0.0);
    EXPECT_LT(f.sign_value(near_left), 0.0) << "the left sphere is not in the focused tape";
    f.unfocus();
    EXPECT_EQ(f.sign_value(near_left), tree.value(near_left));
    hf::Evaluator copy(f);
    EXPECT_EQ(copy.tape(), whole.get()) << "a copy evaluates the same tape";
}

} // namespace
} // namespace hf::render::test
