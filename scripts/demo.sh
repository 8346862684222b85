#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the quick demo study end to
# end on the embedded SQLite: six small drops sliding down a wall (3 Bo sin(alpha) x 2 s_fs), each
# in its own worker process; then the scaling-law fit per s_fs and the report with its plots.
# A second run resumes: only what is not done runs again.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
dir=campaigns/quick-demo
# --new: the demo always runs afresh (an earlier one, of any physics version, is kept in a
# previous-* folder inside it).
build/fracsph run studies/quick-demo.yaml -j "$(nproc)" --dir "$dir" --new
build/fracsph fit "$dir"
build/fracsph report "$dir"
build/fracsph status "$dir"
echo "Done. Report: $dir/report/report.html (open in a browser) and $dir/report/report.md;"
echo "      everything in $dir/campaign.db (SQLite: jobs, results, series, provenance, fits)."
