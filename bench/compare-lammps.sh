#!/usr/bin/env bash
# fracsph's whole step side by side with LAMMPS on the same ~97k-particle periodic liquid, in one
# run: LAMMPS SPH (sph/rhosum + sph/taitwater, the SPH peer) and LAMMPS lj/cut (one bare pair
# loop, the ceiling), then BM_WholeStepPeerSkin/<N>/{1,2} (fracsph at the inputs' skin 0.1 h: the
# like-for-like ratios) and BM_WholeStep/<N>/{1,2} (fracsph's default skin 0.2 h) of
# build/bench/bench_step. Prints the neighbour entries per second of each and fracsph's ratios.
#   bench/compare-lammps.sh            (N=46: 46³ = 97 336 particles)
#   N=22 NWARM=100 NRUN=200 MIN_TIME=5 ROUNDS=1 bench/compare-lammps.sh
# Entries/s = N × mean neighbours within h (LAMMPS: compute coord/atom, cutoff 1, after the run;
# fracsph: the same count from its lists) × steps / loop seconds; a step counted once.
# Installs LAMMPS if missing (bench/lammps-install.sh: Debian's `lammps` for lj/cut, an SPH build
# from Debian's source package cached in $LAMMPS_CACHE, default /work/cache/lammps). Builds and
# runs hold the shared lock /tmp/fracsph-build.lock (the machine's 2 cores are shared).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
N=${N:-46}
NWARM=${NWARM:-100}
NRUN=${NRUN:-200}
MIN_TIME=${MIN_TIME:-5}
ROUNDS=${ROUNDS:-3}
BUILD=${BUILD:-$root/build}
lock=${FRACSPH_BUILD_LOCK:-/tmp/fracsph-build.lock}
export FRACSPH_BUILD_LOCK=$lock

eval "$("$here/lammps-install.sh")"
if [[ ! -x $BUILD/bench/bench_step ]]; then
  flock "$lock" "$root/scripts/build.sh" "$BUILD" > /dev/null
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The SPH input of ../shared/notes/lammps-baseline.md, verbatim.
cat > "$work/sph.in" << 'EOF'
units              lj
atom_style         sph
dimension          3
boundary           p p p
newton             on
atom_modify        map array
variable           a    equal 0.2944
variable           h    equal 1.0
variable           c    equal 1.2
variable           rho0 equal 1.0
variable           m    equal ${a}^3
variable           dt   equal 0.05
variable           nd   equal 1.0/${a}^3
lattice            sc ${nd}
region             box block 0 ${N} 0 ${N} 0 ${N}
create_box         1 box
create_atoms       1 box
mass               1 ${m}
set                group all sph/rho ${rho0}
velocity           all create 6.4e-5 4928459 dist gaussian mom yes
pair_style         hybrid/overlay sph/rhosum 1 sph/taitwater
pair_coeff         1 1 sph/rhosum ${h}
pair_coeff         1 1 sph/taitwater ${rho0} ${c} 0.1 ${h}
neighbor           0.1 bin
neigh_modify       every 1 delay 0 check yes
compute            rho_peratom all sph/rho/atom
compute            e_peratom all sph/e/atom
compute            esph all reduce sum c_e_peratom
compute            rhomin all reduce min c_rho_peratom
compute            rhomax all reduce max c_rho_peratom
compute            ke all ke
variable           etot equal c_ke+c_esph
fix                integrate all sph
timestep           ${dt}
thermo_style       custom step c_ke c_esph v_etot c_rhomin c_rhomax
thermo_modify      norm no format float %.10g
thermo             50
run                ${nwarm}
run                ${nrun}
compute            cn all coord/atom cutoff 1.0
compute            cnavg all reduce ave c_cn
thermo_style       custom step c_cnavg
run                0
EOF

# lj/cut 1.0 on the same lattice, mass, velocities, skin and rebuild rule: the bare pair loop.
# The well is made negligible (ε = 10⁻⁸, σ = 0.25): a simple-cubic lattice is unstable under a real
# LJ well (ε = 10⁻³ lost atoms within 100 steps at N = 46³), while the particles, nearly free at
# 0.05 rms, keep the density and the neighbour count; the cost of the loop does not depend on ε.
cat > "$work/lj.in" << 'EOF'
units              lj
atom_style         atomic
dimension          3
boundary           p p p
newton             on
variable           a    equal 0.2944
variable           m    equal ${a}^3
variable           nd   equal 1.0/${a}^3
lattice            sc ${nd}
region             box block 0 ${N} 0 ${N} 0 ${N}
create_box         1 box
create_atoms       1 box
mass               1 ${m}
velocity           all create 6.4e-5 4928459 dist gaussian mom yes
pair_style         lj/cut 1.0
pair_coeff         1 1 1.0e-8 0.25 1.0
neighbor           0.1 bin
neigh_modify       every 1 delay 0 check yes
fix                integrate all nve
timestep           0.05
thermo             50
run                ${nwarm}
run                ${nrun}
compute            cn all coord/atom cutoff 1.0
compute            cnavg all reduce ave c_cn
thermo_style       custom step c_cnavg
run                0
EOF

run_lammps() {  # binary input log
  (cd "$work" && flock "$lock" "$1" -in "$2" -var N "$N" -var nwarm "$NWARM" -var nrun "$NRUN" -log "$3" -screen none)
}
# Rounds interleave the three programs, so a slow spell of this shared machine hits all of them
# alike; each round's ratios are printed, and their median.
particles=$((N * N * N))
for ((r = 1; r <= ROUNDS; r++)); do
  echo "round $r/$ROUNDS: LAMMPS SPH ($LMP_SPH), N = $N³ ..." >&2
  run_lammps "$LMP_SPH" sph.in "sph.$r.log"
  echo "round $r/$ROUNDS: LAMMPS lj/cut ($LMP) ..." >&2
  run_lammps "$LMP" lj.in "lj.$r.log"
  echo "round $r/$ROUNDS: fracsph BM_WholeStep ..." >&2
  flock "$lock" "$BUILD/bench/bench_step" --benchmark_filter="^BM_WholeStep(PeerSkin)?/$particles/[12]/" \
    --benchmark_min_time="$MIN_TIME" --benchmark_format=json > "$work/fracsph.$r.json" 2> /dev/null
done

python3 - "$work" "$NRUN" "$ROUNDS" << 'EOF'
import json, re, statistics, sys
work, nrun, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])

def lammps(log):
    text = open(f"{work}/{log}").read()
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
    secs, steps, atoms = [(float(t), int(s), int(a)) for t, s, a in loops if int(s) == nrun][0]
    # The last thermo block (run 0) prints "step c_cnavg".
    cn = float(re.findall(r"^\s*\d+\s+([0-9.eE+-]+)\s*$", text.split("c_cnavg")[-1], re.M)[0])
    return dict(atoms=atoms, neigh=cn, ms=1e3 * secs / steps, rate=atoms * cn * steps / secs)

# Two fracsph cases: BM_WholeStepPeerSkin (skin 0.1 h, the `neighbor 0.1` of both LAMMPS inputs:
# the like-for-like ratios) and BM_WholeStep (fracsph's default skin 0.2 h).
ratios = {k: [] for k in ("sph", "lj", "threads", "sph_default", "threads_default")}
for r in range(1, rounds + 1):
    sph, lj = lammps(f"sph.{r}.log"), lammps(f"lj.{r}.log")
    bench = json.load(open(f"{work}/fracsph.{r}.json"))
    ctx = bench["context"]
    rows = [("LAMMPS sph/rhosum + sph/taitwater, 1 core", sph), ("LAMMPS lj/cut 1.0, 1 core", lj)]
    ours = {}
    for b in bench["benchmarks"]:
        kind, _, threads = b["name"].split("/")[:3]
        ours[(kind, int(threads))] = dict(atoms=int(b["particles"]), neigh=b["neighbours_within_h"],
                                          ms=b["real_time"], rate=b["neighbour_entries_per_s"])
        rows.append((f"fracsph {b['name']}", ours[(kind, int(threads))]))
    print(f"round {r}: host {ctx.get('host_name')}, {ctx.get('num_cpus')} CPUs @ {ctx.get('mhz_per_cpu')} MHz, "
          f"{ctx.get('date')}")
    print(f"{'case':58s} {'N':>8s} {'nbrs<h':>7s} {'ms/step':>9s} {'M entries/s':>12s}")
    for name, row in rows:
        print(f"{name:58s} {row['atoms']:8d} {row['neigh']:7.1f} {row['ms']:9.1f} {row['rate'] / 1e6:12.1f}")
    one = ours[("BM_WholeStepPeerSkin", 1)]["rate"]
    ratios["sph"].append(one / sph["rate"])
    ratios["lj"].append(one / lj["rate"])
    if ("BM_WholeStepPeerSkin", 2) in ours:
        ratios["threads"].append(ours[("BM_WholeStepPeerSkin", 2)]["rate"] / one)
    default = ours[("BM_WholeStep", 1)]["rate"]
    ratios["sph_default"].append(default / sph["rate"])
    if ("BM_WholeStep", 2) in ours:
        ratios["threads_default"].append(ours[("BM_WholeStep", 2)]["rate"] / default)
    print()

def show(label, key, target):
    vals = ratios[key]
    if vals:
        each = ", ".join(f"{v:.2f}" for v in vals)
        print(f"{label} = {statistics.median(vals):.2f} median of [{each}]   (target >= {target})")

print("like for like (fracsph at the peers' skin 0.1 h, BM_WholeStepPeerSkin):")
show("fracsph 1 thread / LAMMPS SPH   ", "sph", 2)
show("fracsph 1 thread / LAMMPS lj/cut", "lj", 0.5)
show("fracsph 2 threads / 1 thread    ", "threads", 1.8)
print("fracsph's default skin 0.2 h (BM_WholeStep):")
show("fracsph 1 thread / LAMMPS SPH   ", "sph_default", 2)
show("fracsph 2 threads / 1 thread    ", "threads_default", 1.8)
EOF
