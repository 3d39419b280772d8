#pragma once
// The GPU-versus-CPU comparison every regression test makes: one model and options rendered on
// the GPU and by the CPU reference, the pictures within k_gpu_cpu_tolerance.

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/renderer.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {

/// Renders `model` with `options` through `gl_api` and on the CPU and expects the same
/// picture (PNGs of both and the diff under the test's diff folder on failure), with the model
/// in view: a blank picture would match a blank reference. The GPU's counters go to
/// `gpu_stats` when given.
inline void expect_gpu_matches_cpu(const CompileResult& model, const RenderOptions& options,
                                   GlApi gl_api = GlApi::Egl, RenderStats* gpu_stats = nullptr) {
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, gl_api, error);
    ASSERT_TRUE(gpu) << error;
    if (gpu_stats != nullptr) {
        *gpu_stats = gpu->stats;
    }
    const RenderResult cpu = render_cpu(model, options);
    EXPECT_TRUE(
        images_match(gpu->image, cpu.image, k_gpu_cpu_tolerance, diff_folder(diff_root())));
    EXPECT_GT(cpu.stats.hits, 0) << "the model is not in view";
}

} // namespace hf::render::test
