// egl_attempt_order and the other device choices over faked EGL device lists: a hardware device
// first, software last, a chosen device alone.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/context/egl_device_order.hpp"

namespace hf::host {
namespace {

EglDeviceInfo hardware(int index, std::string drm_node = "") {
    return {index, false, std::move(drm_node), "", ""};
}

EglDeviceInfo software(int index) { return {index, true, "", "", ""}; }

const EglAttempt k_surfaceless{EglPlatform::Surfaceless};
const EglAttempt k_default{EglPlatform::DefaultDisplay};

EglAttempt device(int index) { return {EglPlatform::Device, index}; }

struct OrderCase {
    const char* name;
    std::vector<EglDeviceInfo> devices;
    std::optional<int> chosen;
    std::vector<EglAttempt> order;
};

class AttemptOrder : public testing::TestWithParam<OrderCase> {};

TEST_P(AttemptOrder, is) {
    const OrderCase& test_case = GetParam();
    EXPECT_EQ(egl_attempt_order(test_case.devices, test_case.chosen), test_case.order);
}

INSTANTIATE_TEST_SUITE_P(
    Devices, AttemptOrder,
    testing::Values(
        OrderCase{"no_devices", {}, std::nullopt, {k_surfaceless, k_default}},
        OrderCase{"hardware_before_surfaceless_before_default",
                  {hardware(0)},
                  std::nullopt,
                  {device(0), k_surfaceless, k_default}},
        // Mesa's llvmpipe device listed before an NVIDIA GPU, as libglvnd may list them.
        OrderCase{"hardware_first_software_last",
                  {software(0), hardware(1)},
                  std::nullopt,
                  {device(1), k_surfaceless, k_default, device(0)}},
        OrderCase{"hardware_devices_in_index_order",
                  {hardware(0), software(1), hardware(2)},
                  std::nullopt,
                  {device(0), device(2), k_surfaceless, k_default, device(1)}},
        OrderCase{
            "software_only", {software(0)}, std::nullopt, {k_surfaceless, k_default, device(0)}},
        OrderCase{"chosen_software_device_alone", {software(0), hardware(1)}, 0, {device(0)}},
        OrderCase{"chosen_hardware_device_alone", {software(0), hardware(1)}, 1, {device(1)}},
        OrderCase{"chosen_missing_device_none", {software(0)}, 3, {}},
        OrderCase{"chosen_without_devices_none", {}, 0, {}}),
    [](const testing::TestParamInfo<OrderCase>& param) { return param.param.name; });

TEST(SoftwareRenderer, names_mesas_cpu_rasterisers) {
    EXPECT_TRUE(is_software_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(is_software_renderer("softpipe"));
    EXPECT_TRUE(is_software_renderer("Mesa X11 Software Rasterizer"));
    EXPECT_TRUE(is_software_renderer("SWR (LLVM 12.0.0, 256 bits)"));
    EXPECT_TRUE(is_software_renderer("zink (llvmpipe (LLVM 15.0.6, 256 bits))"));
    EXPECT_FALSE(is_software_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(is_software_renderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)"));
    EXPECT_FALSE(is_software_renderer("Mesa Intel(R) UHD Graphics 630 (CFL GT2)"));
}

struct FallbackCase {
    const char* name;
    std::vector<EglDeviceInfo> devices;
    EglAttempt attempt;
    const char* gl_renderer;
    std::optional<int> chosen;
    bool fallback;
};

class SoftwareFallback : public testing::TestWithParam<FallbackCase> {};

TEST_P(SoftwareFallback, is) {
    const FallbackCase& test_case = GetParam();
    EXPECT_EQ(is_software_fallback(test_case.devices, test_case.attempt, test_case.gl_renderer,
                                   test_case.chosen),
              test_case.fallback);
}

INSTANTIATE_TEST_SUITE_P(
    Contexts, SoftwareFallback,
    testing::Values(
        FallbackCase{"surfaceless_llvmpipe_beside_a_gpu",
                     {software(0), hardware(1)},
                     k_surfaceless,
                     "llvmpipe (LLVM 15.0.6, 256 bits)",
                     std::nullopt,
                     true},
        FallbackCase{"software_device_beside_a_gpu",
                     {software(0), hardware(1)},
                     device(0),
                     "llvmpipe (LLVM 15.0.6, 256 bits)",
                     std::nullopt,
                     true},
        FallbackCase{"the_gpu",
                     {software(0), hardware(1)},
                     device(1),
                     "NVIDIA H100 80GB HBM3/PCIe/SSE2",
                     std::nullopt,
                     false},
        FallbackCase{"surfaceless_on_a_mesa_gpu",
                     {hardware(0)},
                     k_surfaceless,
                     "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)",
                     std::nullopt,
                     false},
        FallbackCase{"software_only_machine",
                     {software(0)},
                     k_surfaceless,
                     "llvmpipe (LLVM 15.0.6, 256 bits)",
                     std::nullopt,
                     false},
        FallbackCase{
            "no_devices", {}, k_default, "llvmpipe (LLVM 15.0.6, 256 bits)", std::nullopt, false},
        FallbackCase{"software_device_chosen",
                     {software(0), hardware(1)},
                     device(0),
                     "llvmpipe (LLVM 15.0.6, 256 bits)",
                     0,
                     false}),
    [](const testing::TestParamInfo<FallbackCase>& param) { return param.param.name; });

TEST(NoSuchDevice, says_what_egl_offers) {
    EXPECT_EQ(no_such_egl_device(1, {software(0)}),
              "there is no EGL device 1 (EGL offers device 0)");
    EXPECT_EQ(no_such_egl_device(5, {software(0), hardware(1), hardware(2)}),
              "there is no EGL device 5 (EGL offers devices 0 to 2)");
    EXPECT_EQ(no_such_egl_device(0, {}), "there is no EGL device 0 (EGL offers none)");
}

TEST(DescribeDevice, names_kind_node_and_name) {
    EXPECT_EQ(describe_egl_device(software(0)), "device 0: software, no DRM node");
    EXPECT_EQ(describe_egl_device(hardware(1, "/dev/dri/card1")),
              "device 1: hardware, /dev/dri/card1");
    EXPECT_EQ(
        describe_egl_device({2, false, "/dev/dri/renderD128", "NVIDIA", "NVIDIA H100 80GB HBM3"}),
        "device 2: hardware, /dev/dri/renderD128, NVIDIA NVIDIA H100 80GB HBM3");
    EXPECT_EQ(describe_egl_device({3, false, "", "", "Some GPU"}),
              "device 3: hardware, no DRM node, Some GPU");
}

} // namespace
} // namespace hf::host
