// Elements 1..3 of a point, centre or vertex array as a vector. Twin: library::point
// (hf2glsl/library/library_util.hpp).

vec3 hf_point(float a[3]) {
    return vec3(a[0], a[1], a[2]);
}
