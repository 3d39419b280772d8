# shellcheck shell=bash
# Sourced by the end-to-end test scripts: `write_large_model FILE` writes a model of 6,000
# statements (a chain of max), whose GLSL is over 256 KiB: `--backend auto` sends it to the cpu
# on a software rasteriser (host/render/backend_choice.hpp).
write_large_model() {
    {
        echo "large(x[3], a[1])"
        echo "{"
        echo "  f = -1;"
        for i in $(seq 1 6000); do
            echo "  f = max(f, 0.3 - abs(x[1] - $i * 0.0001) - abs(x[2]) - abs(x[3]));"
        done
        echo "  large = f;"
        echo "}"
    } > "$1"
}
