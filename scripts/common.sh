# shellcheck shell=bash
# Sourced by the scripts of this folder: installs the Debian packages hfsketch needs when they
# are missing, then configures and builds it.
#
# Environment:
#   BUILD_TYPE            CMake build type (default Release)
#   HFSKETCH_CMAKE_FLAGS  extra CMake flags, separated by spaces (CI: -DHFSKETCH_WERROR=ON)
#   HFSKETCH_BUILD_DIR    build folder, relative to the repository root (default build)

hfsketch_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
HFSKETCH_BUILD_DIR=${HFSKETCH_BUILD_DIR:-build}

# Build tools, GL headers and libraries (EGL, Mesa's software drivers for EGL and OSMesa, GLFW),
# glslang, GLM, stb, libpng, CLI11, nlohmann-json (the JSON of --stats and bench), GoogleTest, and for
# the viewer's tests Xvfb, xprop and xwininfo (x11-utils) and XTEST input (libxtst6); for the
# package and its tests (scripts/package.sh, tests/install) dpkg-shlibdeps (dpkg-dev), file
# (CPack finds the programs with it), lintian and man (man-db); for the --svg tests
# rsvg-convert (librsvg2-bin), which draws the SVG back into pixels.
hfsketch_packages=(
    cmake ninja-build g++ pkg-config
    libgl-dev libegl-dev libgl1-mesa-dri libosmesa6-dev libglfw3-dev
    glslang-dev glslang-tools libglm-dev libstb-dev libpng-dev libcli11-dev nlohmann-json3-dev libgtest-dev
    xvfb x11-utils libxtst6 dpkg-dev file lintian man-db librsvg2-bin
)

# What scripts/fuzz.sh needs besides: clang, its sanitizer and libFuzzer runtimes, and
# llvm-symbolizer (in llvm-14) for readable stack traces.
hfsketch_fuzz_packages=(clang-14 libclang-rt-14-dev llvm-14)

# Installs the missing packages (hfsketch_packages and the arguments) as root; as anyone else,
# names them and exits.
hfsketch_install_packages() {
    local wanted=("${hfsketch_packages[@]}" "$@")
    if ! command -v dpkg-query >/dev/null 2>&1; then
        echo "hfsketch: not a Debian system: make sure these are installed: ${wanted[*]}" >&2
        return 0
    fi
    local missing=() package
    for package in "${wanted[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
            missing+=("$package")
        fi
    done
    if [ ${#missing[@]} -eq 0 ]; then
        return 0
    fi
    if [ "$(id -u)" -eq 0 ]; then
        echo "hfsketch: installing ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update
        apt-get install -y --no-install-recommends "${missing[@]}"
    else
        echo "hfsketch: these Debian packages are missing: ${missing[*]}" >&2
        echo "install them as root: apt-get install --no-install-recommends ${missing[*]}" >&2
        exit 1
    fi
}

# Configures (Ninja when present, on the first configure of the build folder) and builds; the
# arguments go to `cmake --build` (--target NAME builds just that).
hfsketch_build() {
    local generator=() flags=()
    if [ ! -f "$HFSKETCH_BUILD_DIR/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
        generator=(-G Ninja)
    fi
    read -r -a flags <<<"${HFSKETCH_CMAKE_FLAGS:-}"
    cmake -S . -B "$HFSKETCH_BUILD_DIR" "${generator[@]}" \
        -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "${flags[@]}"
    cmake --build "$HFSKETCH_BUILD_DIR" -j"$(nproc)" "$@"
}

# Everything a script needs before it runs: packages, then a build, from the repository root.
# The arguments go to hfsketch_build (--target hfsketch builds only the renderer).
hfsketch_setup() {
    cd "$hfsketch_root" || exit 1
    hfsketch_install_packages
    hfsketch_build "$@"
}
