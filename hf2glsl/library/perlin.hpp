#pragma once
// The permutation and gradient tables of the reference's Perlin noise (src/hflibrary_lib/
// perlin.h), which hfA_NoiseP and hfA_Turbulence read. The reference fills them from R's
// unif_rand() in whatever state the R session's generator is; hfsketch fills them by the same
// procedure from a fixed std::mt19937 sequence (docs/semantics-attributes.md), so that every run,
// and the GLSL (glsl/library/perlin_tables.glsl, generated from these), sees the same tables.

#include <array>
#include <string>

namespace hf::library {

/// Entries of each table: the reference's B (its tables hold 2B + 2, the second half a copy of
/// the first, so entry k there is entry k mod B here for every k it reads).
inline constexpr int k_perlin_size = 256;

struct PerlinTables {
    /// A permutation of 0 .. B-1.
    std::array<int, k_perlin_size> permutation;
    /// Unit gradients (the reference's g3, normalised in double), each component rounded to
    /// float so that the GLSL const table holds the same numbers.
    std::array<std::array<float, 3>, k_perlin_size> gradient;
};

/// The tables, computed at the first call.
const PerlinTables& perlin_tables();

/// The text of glsl/library/perlin_tables.glsl: the tables as GLSL const arrays.
std::string perlin_tables_glsl();

} // namespace hf::library
