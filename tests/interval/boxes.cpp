#include "tests/interval/boxes.hpp"

namespace hf::test {

double HashStream::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1p-53;
}

std::vector<Box> random_boxes(const Bbox& model_box, int count, std::uint64_t seed) {
    constexpr double k_sizes[] = {0.0, 1.0 / 512.0, 1.0 / 64.0, 1.0 / 16.0, 0.25, 1.0};
    HashStream hash(seed);
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
        const double size = k_sizes[i % 6];
        Box box{};
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = model_box.min[static_cast<std::size_t>(axis)];
            const double extent = model_box.max[static_cast<std::size_t>(axis)] - lo;
            const double centre = lo - 0.2 * extent + 1.4 * extent * hash.next();
            const double half = 0.5 * size * extent * (0.25 + 0.75 * hash.next());
            box.lo[axis] = centre - half;
            box.hi[axis] = centre + half;
        }
        boxes.push_back(box);
    }
    return boxes;
}

std::vector<glm::dvec3> box_samples(const Box& box, int interior, HashStream& hash) {
    std::vector<glm::dvec3> points;
    for (int corner = 0; corner < 8; ++corner) {
        points.emplace_back((corner & 1) != 0 ? box.hi.x : box.lo.x,
                            (corner & 2) != 0 ? box.hi.y : box.lo.y,
                            (corner & 4) != 0 ? box.hi.z : box.lo.z);
    }
    points.push_back(0.5 * (box.lo + box.hi));
    for (int i = 0; i < interior; ++i) {
        const glm::dvec3 t(hash.next(), hash.next(), hash.next());
        points.push_back(box.lo + t * (box.hi - box.lo));
    }
    return points;
}

} // namespace hf::test
