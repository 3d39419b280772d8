// The renderer's hash (docs/rendering.md, "Hash"): PCG's output permutation on uint32.
// C++ twin: host/render/hash.hpp (same names, same order, uint arithmetic wraps in both).

// PCG output permutation of v (wrapping uint32 arithmetic).
uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// hash(a, b, seed) = pcg(a + pcg(b + pcg(seed))).
uint hash(uint a, uint b, uint seed) {
    return pcg(a + pcg(b + pcg(seed)));
}

// hash mapped to [0, 1): float(hash >> 8) / 2^24, exact in float so both back ends agree.
float hash01(uint a, uint b, uint seed) {
    return float(hash(a, b, seed) >> 8u) / 16777216.0;
}
