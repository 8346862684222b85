#!/usr/bin/env bash
# Installs the Debian packages fracsph needs to build, test and run (Debian 12). Idempotent:
# does nothing when everything is installed already.
set -euo pipefail
packages=(g++ cmake make git pkg-config
  libeigen3-dev libsqlite3-dev sqlite3 libhdf5-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox  # renders the report plots (SVG, PNG)
  python3-numpy python3-h5py  # scripts/relief-under-drop.py reads the wall of a checkpoint
  clang libclang-rt-14-dev  # clang + its runtime: the libFuzzer run of scripts/test.sh
  slurmctld slurmd slurm-client munge)  # the one-node Slurm cluster of the Slurm tests
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
