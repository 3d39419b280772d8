#!/usr/bin/env bash
# Builds hfsketch (the renderer only: scripts/test.sh builds the tests) and renders the default
# model (models/tiger.hf, else models/sphere.hf) to sketch.png in the repository root. Arguments
# go to `hfsketch render`; paths in them are relative to the repository root.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup --target hfsketch
binary="$HFSKETCH_BUILD_DIR/host/hfsketch"
model=models/tiger.hf
if [ ! -f "$model" ]; then
    model=models/sphere.hf
fi
exec "$binary" render "$model" -o sketch.png "$@"
