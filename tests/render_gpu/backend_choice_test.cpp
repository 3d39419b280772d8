// `--backend auto` (host/render/backend_choice.hpp): the gpu, but the cpu for GLSL over the limit
// on a software rasteriser; and the renderer strings that are software.

#include <gtest/gtest.h>

#include "host/render/backend_choice.hpp"

namespace hf::render {
namespace {

constexpr const char* k_llvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)";

TEST(BackendChoice, names_the_software_rasterisers) {
    EXPECT_TRUE(is_software_renderer(k_llvmpipe));
    EXPECT_TRUE(is_software_renderer("softpipe"));
    EXPECT_TRUE(is_software_renderer("Mesa X11 swrast"));
    EXPECT_TRUE(is_software_renderer("Google SwiftShader"));
    EXPECT_FALSE(is_software_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(is_software_renderer("AMD Radeon Graphics (radeonsi, navi21, LLVM 15.0.6)"));
    EXPECT_FALSE(is_software_renderer(""));
}

TEST(BackendChoice, sends_only_large_glsl_on_software_to_the_cpu) {
    EXPECT_EQ(choose_backend(k_software_glsl_limit, k_llvmpipe).backend, Backend::Gpu);
    const BackendChoice large = choose_backend(k_software_glsl_limit + 1, k_llvmpipe);
    EXPECT_EQ(large.backend, Backend::Cpu);
    EXPECT_NE(large.reason.find("llvmpipe"), std::string::npos) << large.reason;
    EXPECT_EQ(choose_backend(10 * k_software_glsl_limit, "NVIDIA H100 80GB HBM3/PCIe/SSE2").backend,
              Backend::Gpu);
}

} // namespace
} // namespace hf::render
