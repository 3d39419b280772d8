// hfA_HSVToRGB(input, output): input = (h in degrees, s, v) (0 past its end), output = the RGB
// (as many as it holds); 1. h is brought into [0, 360] by adding or subtracting 360, as the
// reference, by mod() where |h| > 3.6e8 (where the reference's loop would not end).
// Twin: eval_hsv_to_rgb() in hf2glsl/library/attributes.cpp.
float hf_a_hsvtorgbHF_SUFFIX(float hsv[HF_LEN_0], inout float rgb[HF_LEN_1]) {
    float h = HF_LEN_0 > 0 ? hsv[0] : 0.0;
    float s = HF_LEN_0 > 1 ? hsv[1] : 0.0;
    float v = HF_LEN_0 > 2 ? hsv[2] : 0.0;
    if (abs(h) > 3.6e8) {
        h = h - 360.0 * trunc(h / 360.0);
    }
    // At most a million passes: |h| <= 3.6e8 here.
    while (h < 0.0) {
        h += 360.0;
    }
    while (h > 360.0) {
        h -= 360.0;
    }
    vec3 c;
    if (h < 120.0) {
        c = vec3((120.0 - h) / 60.0, h / 60.0, 0.0);
    } else if (h < 240.0) {
        c = vec3(0.0, (240.0 - h) / 60.0, (h - 120.0) / 60.0);
    } else {
        c = vec3((h - 240.0) / 60.0, 0.0, (360.0 - h) / 60.0);
    }
    c = vec3(c.x < 1.0 ? c.x : 1.0, c.y < 1.0 ? c.y : 1.0, c.z < 1.0 ? c.z : 1.0);
    for (int i = 0; i < min(HF_LEN_1, 3); ++i) {
        rgb[i] = (1.0 - s + s * c[i]) * v;
    }
    return 1.0;
}
