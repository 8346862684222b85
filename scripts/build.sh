#!/usr/bin/env bash
# Configures and builds fracsph: scripts/build.sh [BUILD_DIR] [extra cmake args...]
# FRACSPH_BUILD_TARGETS="t1 t2" builds only those targets (and what they need) instead of all.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
shift || true
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
targets=()
for t in ${FRACSPH_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
