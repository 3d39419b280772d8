#pragma once
// The geometry of models/cube.hf for the GPU tests that check pictures against it: its corners
// and faces in world coordinates, and where a world point lands in the image.

#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"

namespace hf::render::test {

/// The corners of models/cube.hf in world coordinates: the block [-3, 3]^3 under the model's
/// two rotations, corner k at ((k & 1) ? 3 : -3, (k & 2) ? 3 : -3, (k & 4) ? 3 : -3) before
/// them. Which way each turn goes is read off the field itself: of the eight ways to compose
/// the turns, the one whose corners lie on the surface.
inline std::vector<glm::dvec3> cube_corners(const CompileResult& model) {
    hf::Evaluator f(model.program, std::vector<double>{0.0});
    const auto turn_x = [](glm::dvec3 p, double a) {
        return glm::dvec3(p.x, std::cos(a) * p.y - std::sin(a) * p.z,
                          std::sin(a) * p.y + std::cos(a) * p.z);
    };
    const auto turn_y = [](glm::dvec3 p, double a) {
        return glm::dvec3(std::cos(a) * p.x + std::sin(a) * p.z, p.y,
                          -std::sin(a) * p.x + std::cos(a) * p.z);
    };
    for (int variant = 0; variant < 8; ++variant) {
        const double ax = (variant & 1) ? -0.6155 : 0.6155;
        const double ay = (variant & 2) ? -0.7854 : 0.7854;
        const bool x_first = (variant & 4) != 0;
        std::vector<glm::dvec3> corners;
        bool fits = true;
        for (int k = 0; k < 8; ++k) {
            glm::dvec3 c((k & 1) ? 3.0 : -3.0, (k & 2) ? 3.0 : -3.0, (k & 4) ? 3.0 : -3.0);
            glm::dvec3 w = x_first ? turn_y(turn_x(c, ax), ay) : turn_x(turn_y(c, ay), ax);
            fits = fits && f.value(w * 0.99) >= 0 && f.value(w * 1.01) < 0;
            corners.push_back(w);
        }
        if (fits) {
            return corners;
        }
    }
    ADD_FAILURE() << "no composition of the turns puts the cube's corners on its surface";
    return {};
}

/// One face of the cube: outward unit normal and its four corners in order around it.
struct CubeFace {
    glm::dvec3 normal;
    std::array<glm::dvec3, 4> corners;
};

/// The six faces of the cube of `corners` (cube_corners), face 2 axis + side (side 1: +).
inline std::vector<CubeFace> cube_faces(const std::vector<glm::dvec3>& corners) {
    std::vector<CubeFace> faces;
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            const int u = 1 << ((axis + 1) % 3);
            const int v = 1 << ((axis + 2) % 3);
            const int base = side != 0 ? (1 << axis) : 0;
            CubeFace face;
            face.corners = {corners[base], corners[base | u], corners[base | u | v],
                            corners[base | v]};
            const glm::dvec3 centre =
                (face.corners[0] + face.corners[1] + face.corners[2] + face.corners[3]) * 0.25;
            face.normal = glm::normalize(centre);
            faces.push_back(face);
        }
    }
    return faces;
}

} // namespace hf::render::test
