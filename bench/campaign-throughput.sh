#!/usr/bin/env bash
# Campaign throughput on this machine: the same study of small jobs run with 1 worker and with 2
# workers, each timed by the campaign's own closing line ("this run: N jobs in S s wall with W
# workers"); prints jobs/s of each and the ratio (issue 6's target: 2 workers >= 1.85x one).
#   bench/campaign-throughput.sh                 (16 zero-gravity drops, R = 1.5 h, ~5 s each)
#   JOBS=32 END_TIME=120 bench/campaign-throughput.sh
# Run it on an otherwise idle machine: the second worker needs the second core.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
BUILD=${BUILD:-$root/build}
JOBS=${JOBS:-16}
END_TIME=${END_TIME:-80}
if [[ ! -x $BUILD/fracsph ]]; then
  flock "${FRACSPH_BUILD_LOCK:-/tmp/fracsph-build.lock}" "$root/scripts/build.sh" "$BUILD" > /dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Different viscosities make the jobs distinct (and equally long: the step count is set by the
# sound-speed limit below mu ~ 8, physics.md).
cat > "$work/study.yaml" << EOF2
study: throughput
scene: zero_gravity_droplet
droplet_radius_h: 1.5
relax: {time: 20}
stop: {end_time: $END_TIME}
grid:
  fluid.viscosity: {from: 0.03, to: 0.06, count: $JOBS}
EOF2
declare -A rate
for w in 1 2; do
  line=$("$BUILD/fracsph" run "$work/study.yaml" -j "$w" --dir "$work/c$w" 2>&1 | grep '^this run:')
  echo "$w worker(s): $line"
  rate[$w]=$(sed -E 's/.*\(([0-9.]+) jobs\/s\).*/\1/' <<< "$line")
done
echo "host: $(hostname), $(nproc) CPUs, $(date -u +%FT%TZ)"
awk -v a="${rate[1]}" -v b="${rate[2]}" 'BEGIN { printf "2 workers / 1 worker = %.2f   (target >= 1.85)\n", b / a }'
