#!/usr/bin/env bash
# Campaign throughput on this machine: the same study of small jobs run with 1 worker and with 2
# workers, each timed by the campaign's own closing line ("this run: N jobs in S s wall with W
# workers"), in ROUNDS interleaved rounds (default 5, alternating order); prints jobs/s of each,
# each round's ratio and their median (issue 6's target: 2 workers >= 1.85x one).
#   bench/campaign-throughput.sh                 (16 zero-gravity drops, R = 1.5 h, ~1 s each)
#   JOBS=32 END_TIME=120 ROUNDS=3 bench/campaign-throughput.sh
# Run it on an otherwise idle machine: the second worker needs the second core.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
BUILD=${BUILD:-$root/build}
JOBS=${JOBS:-16}
END_TIME=${END_TIME:-80}
ROUNDS=${ROUNDS:-5}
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
# Interleaved rounds (this VM's speed changes from one process to the next, so one pair
# decides nothing), in alternating order (1 then 2 workers, then 2 then 1: ABBA), so that an
# effect of the running order does not bias the ratio; each round's ratio and their median.
if ! [[ $ROUNDS =~ ^[1-9][0-9]*$ ]]; then
  echo "campaign-throughput.sh: ROUNDS must be an integer >= 1, got '$ROUNDS'" >&2
  exit 2
fi
declare -A rate
ratios=()
for ((r = 1; r <= ROUNDS; r++)); do
  order="1 2"
  ((r % 2 == 0)) && order="2 1"
  for w in $order; do
    rm -rf "$work/c$w"
    line=$("$BUILD/fracsph" run "$work/study.yaml" -j "$w" --dir "$work/c$w" 2>&1 | grep '^this run:')
    echo "round $r, $w worker(s): $line"
    rate[$w]=$(sed -E 's/.*\(([0-9.]+) jobs\/s\).*/\1/' <<< "$line")
  done
  ratios+=("$(awk -v a="${rate[1]}" -v b="${rate[2]}" 'BEGIN { printf "%.2f", b / a }')")
done
echo "host: $(hostname), $(nproc) CPUs, $(date -u +%FT%TZ)"
median=$(printf '%s\n' "${ratios[@]}" | sort -n |
  awk '{ v[NR] = $1 } END { printf "%.2f", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
echo "2 workers / 1 worker = $median median of [$(IFS=,; echo "${ratios[*]}" | sed 's/,/, /g')]   (target >= 1.85)"
