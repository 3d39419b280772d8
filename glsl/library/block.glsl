// hfBlock(x, vertex, dx, dy, dz): box from the minimum corner `vertex`; sentinel for a negative
// edge length.
float hf_blockHF_SUFFIX(float x[HF_LEN_0], float vertex[HF_LEN_1], float dx, float dy,
                        float dz) {
    vec3 edges = vec3(dx, dy, dz);
    if (edges.x < 0.0 || edges.y < 0.0 || edges.z < 0.0) {
        return HF_SENTINEL;
    }
    vec3 p = hf_point(x);
    vec3 v = hf_point(vertex);
    vec3 t = (p - v) * (v + edges - p);
    return hf_set_intersection(hf_set_intersection(t.x, t.y), t.z);
}
