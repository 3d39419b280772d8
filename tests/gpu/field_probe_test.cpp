// The host's headless contexts, GL helpers and field probe, on hand-written GLSL (no front end),
// through each backend.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/field_probe.hpp"
#include "host/gl/float_target.hpp"
#include "host/gl/float_texture.hpp"
#include "tests/gpu/backends.hpp"

namespace hf::test {
namespace {

class FieldProbeTest : public testing::TestWithParam<Backend> {
  protected:
    void SetUp() override {
        std::string error;
        context_ = create_context(GetParam(), error);
        ASSERT_NE(context_, nullptr) << error;
    }

    /// hf_model of `glsl` at `points`; fails the test when anything goes wrong.
    std::vector<float> probe(const std::string& glsl, const std::vector<glm::vec3>& points,
                             const std::vector<float>& params = {}) {
        std::string error;
        std::optional<host::FieldProbe> field = host::FieldProbe::create(gl(), glsl, error);
        EXPECT_TRUE(field) << error;
        if (!field) {
            return {};
        }
        std::optional<std::vector<float>> values = field->evaluate(points, params, error);
        EXPECT_TRUE(values) << error;
        return values.value_or(std::vector<float>{});
    }

    const host::GlFunctions& gl() const { return context_->gl(); }

    std::unique_ptr<host::GlContext> context_;
};

/// Points with small integer coordinates, so that 25 - dot(p, p) is exact in float.
std::vector<glm::vec3> integer_points(int count) {
    std::vector<glm::vec3> points;
    for (int i = 0; i < count; ++i) {
        points.emplace_back(i % 7 - 3, (i / 7) % 5 - 2, (i / 35) % 3 - 1);
    }
    return points;
}

const char* const k_sphere = "float hf_model(vec3 p) { return 25.0 - dot(p, p); }\n";

TEST_P(FieldProbeTest, context_is_opengl_4_5_core) {
    GLint major = 0;
    GLint minor = 0;
    gl().glGetIntegerv(GL_MAJOR_VERSION, &major);
    gl().glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45);
    GLint profile = 0;
    gl().glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_EQ(profile & GL_CONTEXT_CORE_PROFILE_BIT, GL_CONTEXT_CORE_PROFILE_BIT);
    const std::string description = context_->describe();
    EXPECT_EQ(description.rfind(context_->backend() + ": ", 0), 0u) << description;
    EXPECT_NE(description.find(", OpenGL 4."), std::string::npos) << description;
}

TEST_P(FieldProbeTest, sphere_values_are_exact) {
    const std::vector<glm::vec3> points = integer_points(1000);
    const std::vector<float> values = probe(k_sphere, points);
    ASSERT_EQ(values.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::vec3 p = points[i];
        ASSERT_EQ(values[i], 25.0f - (p.x * p.x + p.y * p.y + p.z * p.z)) << "point " << i;
    }
}

TEST_P(FieldProbeTest, points_beyond_one_batch_keep_their_order) {
    // 256 x 256 points per draw: 70001 needs two draws, the second a partial row.
    const std::vector<glm::vec3> points = integer_points(70001);
    const std::vector<float> values =
        probe("float hf_model(vec3 p) { return p.x + 10.0 * p.y + 100.0 * p.z; }\n", points);
    ASSERT_EQ(values.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::vec3 p = points[i];
        ASSERT_EQ(values[i], p.x + 10.0f * p.y + 100.0f * p.z) << "point " << i;
    }
}

TEST_P(FieldProbeTest, no_points_give_no_values) { EXPECT_TRUE(probe(k_sphere, {}).empty()); }

TEST_P(FieldProbeTest, nan_reaches_the_host) {
    const std::vector<float> values =
        probe("float hf_model(vec3 p) { return p.x > 0.0 ? uintBitsToFloat(0x7fc00000u) : 1.0; }\n",
              {{1, 0, 0}, {-1, 0, 0}});
    ASSERT_EQ(values.size(), 2u);
    EXPECT_TRUE(std::isnan(values[0])) << values[0];
    EXPECT_EQ(values[1], 1.0f);
}

TEST_P(FieldProbeTest, params_set_u_a) {
    const std::vector<float> values =
        probe("uniform float u_a[3];\n"
              "float hf_model(vec3 p) { return u_a[0] + 10.0 * u_a[2] + p.x; }\n",
              {{0.5f, 0, 0}}, {1.0f, 2.0f, 3.0f});
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0], 31.5f);
}

TEST_P(FieldProbeTest, unused_u_a_is_not_an_error) {
    const std::vector<float> values =
        probe("uniform float u_a[2];\nfloat hf_model(vec3 p) { return p.y; }\n", {{0, 7, 0}},
              {1.0f, 2.0f});
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0], 7.0f);
}

TEST_P(FieldProbeTest, compile_error_returns_the_info_log) {
    std::string error;
    const std::optional<host::FieldProbe> field = host::FieldProbe::create(
        gl(), "float hf_model(vec3 p) {\n    return undefined_name;\n}\n", error);
    EXPECT_FALSE(field);
    const std::string prefix = "fragment shader did not compile:\n";
    EXPECT_EQ(error.substr(0, prefix.size()), prefix) << error;
    // The log text is the driver's; each names the undeclared identifier.
    EXPECT_NE(error.find("undefined_name"), std::string::npos) << error;
}

TEST_P(FieldProbeTest, rgb_target_is_refused) {
    std::string error;
    EXPECT_FALSE(host::FloatTarget::create(gl(), 4, 4, 3, error));
    EXPECT_EQ(error, "float target: GL_RGB32F is not colour-renderable; use 4 channels");
}

TEST_P(FieldProbeTest, texture_with_wrong_texel_count_is_refused) {
    std::string error;
    const std::vector<float> texels(5);
    EXPECT_FALSE(host::create_float_texture(gl(), 2, 2, 1, texels, error));
    EXPECT_EQ(error, "float texture: 5 floats given, 4 needed");
}

TEST_P(FieldProbeTest, float_target_round_trips_through_read_back) {
    std::string error;
    const std::vector<float> texels = {1.5f, -2.0f, 3.25f, 1e30f, 0.0f, -0.0f, 7.0f, 8.0f};
    std::optional<host::GlTexture> texture =
        host::create_float_texture(gl(), 2, 1, 4, texels, error);
    ASSERT_TRUE(texture) << error;
    std::optional<std::vector<float>> back =
        host::read_float_texture(gl(), texture->id(), 2, 1, 4, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(*back, texels);
}

std::string case_name(const testing::TestParamInfo<Backend>& backend) {
    return backend_name(backend.param);
}

INSTANTIATE_TEST_SUITE_P(Backends, FieldProbeTest, testing::Values(Backend::Egl, Backend::Osmesa),
                         case_name);

} // namespace
} // namespace hf::test
