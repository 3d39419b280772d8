// hfA_RGBToHSV(input, output): output = (h in degrees, s, v) of the RGB input (0 past its end),
// as many as it holds; 1. Minimum and maximum as the reference's LocalMIN / LocalMAX.
// Twin: eval_rgb_to_hsv() in hf2glsl/library/attributes.cpp.
float hf_a_rgbtohsvHF_SUFFIX(float rgb[HF_LEN_0], inout float hsv[HF_LEN_1]) {
    float r = HF_LEN_0 > 0 ? rgb[0] : 0.0;
    float g = HF_LEN_0 > 1 ? rgb[1] : 0.0;
    float b = HF_LEN_0 > 2 ? rgb[2] : 0.0;
    float gb_min = g < b ? g : b;
    float gb_max = g > b ? g : b;
    float lowest = r < gb_min ? r : gb_min;
    float highest = r > gb_max ? r : gb_max;
    float delta = highest - lowest;
    float s = highest > 0.0 ? delta / highest : 0.0;
    float h = 0.0;
    if (delta > 0.0) {
        if (highest == r && highest != g) {
            h += (g - b) / delta;
        }
        if (highest == g && highest != b) {
            h += 2.0 + (b - r) / delta;
        }
        if (highest == b && highest != r) {
            h += 4.0 + (r - g) / delta;
        }
        h *= 60.0;
    }
    float result[3] = float[3](h, s, highest);
    for (int i = 0; i < min(HF_LEN_1, 3); ++i) {
        hsv[i] = result[i];
    }
    return 1.0;
}
