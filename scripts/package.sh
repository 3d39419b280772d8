#!/usr/bin/env bash
# Builds the Debian package build/hfsketch_VERSION_ARCH.deb (cpack -G DEB: the programs, man
# pages, completions and docs under /usr; dependencies from dpkg-shlibdeps). Arguments go to
# cpack.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup
cd "$HFSKETCH_BUILD_DIR"
cpack -G DEB "$@"
