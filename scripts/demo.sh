#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the quick demo study end to
# end on the embedded SQLite: 4 zero-gravity droplets (2 radii × 2 fluid strengths), each in its
# own worker process, results and time series in campaigns/quick-demo/campaign.db.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
build/fracsph run studies/quick-demo.yaml -j "$(nproc)" --dir campaigns/quick-demo
build/fracsph status campaigns/quick-demo
echo "Done: campaigns/quick-demo/campaign.db (SQLite: jobs, results, series, provenance);"
echo "      per-job result files in campaigns/quick-demo/results/"
