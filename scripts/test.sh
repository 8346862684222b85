#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole test suite —
# every unit and physics test in the Release build (not the long physics tests, label physics_long:
# ctest --test-dir build -L physics_long), then the Slurm tests against a one-node
# cluster started on this machine, then the fast unit tests again under AddressSanitizer +
# UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

echo "== Release build"
scripts/build.sh build
echo "== Tests (Release: unit + physics)"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 1500 -LE "slurm|physics_long"
echo "== Slurm tests (a one-node cluster: scripts/slurm-one-node.sh; with CI=true they fail if it cannot start)"
ctest --test-dir build --output-on-failure -L slurm --timeout 300

echo "== Sanitizer build (ASan + UBSan), unit tests"
# Only what the unit tests need (their executable and the CLI they call), not the physics suites.
FRACSPH_BUILD_TARGETS="fracsph_unit_tests fracsph" scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRACSPH_SANITIZE=ON -DFRACSPH_BUILD_BENCH=OFF
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L unit --timeout 900
if command -v clang++ >/dev/null; then
  # Bounded libFuzzer run of the study parser and validator (clang only); the corpus starts from
  # the shipped studies and the bad-input regression files, and a crash fails the run.
  echo "== Fuzz: study parser (libFuzzer, 30 s)"
  FRACSPH_BUILD_TARGETS=fuzz_study scripts/build.sh build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DFRACSPH_BUILD_FUZZ=ON \
    -DFRACSPH_BUILD_TESTS=OFF -DFRACSPH_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  corpus=$(mktemp -d)
  build-fuzz/fuzz/fuzz_study -max_total_time=30 -seed=1 -rss_limit_mb=2048 -artifact_prefix=build-fuzz/ \
    "$corpus" tests/data/bad_studies studies
  rm -rf "$corpus"
fi
echo "== All tests passed"
