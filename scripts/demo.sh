#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the small default job end to
# end: a zero-gravity droplet, its surface tension from the virial pressure (Young–Laplace).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
build/fracsph simulate studies/scenes/zero-g-droplet.yaml --out out/zero-g-droplet
echo "Done: out/zero-g-droplet/result.json (results), series.csv (time series), snapshots/snapshots.xdmf (ParaView)"
