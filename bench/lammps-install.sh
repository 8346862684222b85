#!/usr/bin/env bash
# Installs the two LAMMPS binaries compare-lammps.sh needs, if missing:
#  - Debian's `lammps` package (binary `lmp`): the bare lj/cut pair loop, the ceiling;
#  - LAMMPS with the SPH package, built from Debian's own source package (its binary package
#    lacks SPH), serial, cached OUTSIDE the repository in $LAMMPS_CACHE (default
#    /work/cache/lammps), so it is built once (about 4 minutes on 2 cores) and reused.
# Prints nothing on success but the paths: "LMP=<path>" and "LMP_SPH=<path>".
set -euo pipefail
cache=${LAMMPS_CACHE:-/work/cache/lammps}
lock=${FRACSPH_BUILD_LOCK:-/tmp/fracsph-build.lock}
sudo_=""
[[ $(id -u) -eq 0 ]] || sudo_=sudo

if ! command -v lmp > /dev/null; then
  $sudo_ apt-get install -y -q lammps > /dev/null
fi

sph=$cache/build/lmp
if [[ ! -x $sph ]]; then
  mkdir -p "$cache"
  if ! ls "$cache"/lammps-*/CMakeLists.txt "$cache"/lammps-*/cmake/CMakeLists.txt > /dev/null 2>&1; then
    # apt-get source needs a deb-src entry; add one mirroring the configured deb sources.
    if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
      for f in /etc/apt/sources.list.d/*.sources; do
        [[ -f $f ]] || continue
        sed 's/^Types: deb$/Types: deb-src/' "$f" | $sudo_ tee "/etc/apt/sources.list.d/$(basename "$f" .sources)-src.sources" > /dev/null
      done
      $sudo_ apt-get update -q > /dev/null
    fi
    command -v dpkg-source > /dev/null || $sudo_ apt-get install -y -q dpkg-dev > /dev/null
    (cd "$cache" && apt-get source -q lammps > "$cache/source.log" 2>&1)
  fi
  src=$(ls -d "$cache"/lammps-*/cmake | head -1)
  # CMAKE_DISABLE_FIND_PACKAGE_MPI: the `lammps` package pulls in the Open MPI runtime without
  # its headers, and LAMMPS's unconditional find_package(MPI) then fails; the build is serial.
  # The shared build lock: the machine's 2 cores are shared with other builds and benchmarks.
  flock "$lock" cmake -S "$src" -B "$cache/build" -DCMAKE_BUILD_TYPE=Release -DPKG_SPH=ON -DBUILD_MPI=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON \
    -DBUILD_OMP=OFF -DBUILD_SHARED_LIBS=OFF -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF -DWITH_GZIP=OFF \
    > "$cache/configure.log" 2>&1
  flock "$lock" cmake --build "$cache/build" -j"$(nproc)" > "$cache/build.log" 2>&1
fi
echo "LMP=$(command -v lmp)"
echo "LMP_SPH=$sph"
