// hfA_Wave(x, borne1, borne2, freq): c = (1 + sin(freq x)) / 2 mapped onto [min, max] of the
// two bounds.
// Twin: eval_wave() in hf2glsl/library/attributes.cpp.
float hf_a_waveHF_SUFFIX(float x, float borne1, float borne2, float freq) {
    float c = (1.0 + sin(freq * x)) / 2.0;
    return borne1 > borne2 ? c * (borne1 - borne2) + borne2 : c * (borne2 - borne1) + borne1;
}
