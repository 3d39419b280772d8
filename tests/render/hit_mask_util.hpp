#pragma once
// Helpers of the hit-mask tests (tests/render/marching_test.cpp on the CPU,
// tests/render_gpu/hit_mask_test.cpp on the GPU): a model file compiled for the tests, its
// options, and the comparison of two marchings' hits and depths.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"
#include "tests/gpu/model_cases.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {

/// The bar: hit/miss agrees on at least this fraction of the pixels...
inline constexpr double k_min_mask_agreement = 0.999;
/// ... and where both hit, the depths differ by at most this fraction of the bbox diagonal.
inline constexpr double k_max_depth_error = 1e-3;

/// Compiles a model case (with its GLSL when `glsl`); throws std::runtime_error when it does not.
inline CompileResult compile_render_case(const hf::test::ModelCase& model, bool glsl) {
    hf::test::CompiledCase compiled = hf::test::compile_case(model, glsl);
    if (!compiled.error.empty()) {
        throw std::runtime_error(compiled.error);
    }
    return std::move(compiled.compiled);
}

/// What `hfsketch render` uses for a model at size x size: its bbox and parameter comments.
inline RenderOptions case_options(const CompileResult& model, Style style, int size) {
    RenderOptions options = options_for(model, style, size);
    options.params = model.info.params.value_or(std::vector<double>{});
    return options;
}

/// How two marchings of the same rays compare.
struct HitComparison {
    long long rays = 0;
    long long disagree = 0; ///< hit by one and not the other
    long long both_hit = 0;
    double max_depth_error = 0; ///< largest |t_a - t_b| where both hit, over the diagonal

    double agreement() const {
        return rays > 0 ? 1.0 - static_cast<double>(disagree) / static_cast<double>(rays) : 0.0;
    }
    void add(bool hit_a, double t_a, bool hit_b, double t_b, double diagonal) {
        ++rays;
        if (hit_a != hit_b) {
            ++disagree;
        } else if (hit_a) {
            ++both_hit;
            max_depth_error = std::max(max_depth_error, std::abs(t_a - t_b) / diagonal);
        }
    }
};

inline std::ostream& operator<<(std::ostream& out, const HitComparison& c) {
    return out << c.rays << " rays, " << c.disagree << " disagree (agreement " << c.agreement()
               << "), " << c.both_hit << " hit by both, largest depth difference "
               << c.max_depth_error << " D";
}

/// Compares two renders' hit masks and hits' t (RenderResult::hit_mask, hit_t).
inline HitComparison compare_hits(const std::vector<std::uint8_t>& mask_a,
                                  const std::vector<float>& depth_a,
                                  const std::vector<std::uint8_t>& mask_b,
                                  const std::vector<float>& depth_b, double diagonal) {
    HitComparison comparison;
    for (std::size_t k = 0; k < mask_a.size() && k < mask_b.size(); ++k) {
        comparison.add(mask_a[k] != 0, depth_a[k], mask_b[k] != 0, depth_b[k], diagonal);
    }
    return comparison;
}

} // namespace hf::render::test
