#!/usr/bin/env bash
# The fuzz step of `./setup.sh test` (docs/fuzzing.md): builds the fuzz tree (clang, libFuzzer,
# AddressSanitizer + UndefinedBehaviorSanitizer) in build-fuzz, then runs every target briefly,
# as many at once as there are cores, FUZZ_SECONDS of fuzzing in all (default 90: with the
# build, about 1 minute on 2 cores, the step stays under 3 minutes), and fails on any finding.
#   tests/fuzz/ci.sh            (BUILD=folder, FUZZ_SECONDS=N to change)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build-fuzz}
BUDGET=${FUZZ_SECONDS:-90}

CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DSHADEKIT_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
  "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" > /dev/null
cmake --build "$BUILD" -j "$(nproc)"
tests/fuzz/package.sh "$BUILD" 100

targets=$(ls "$BUILD/campaign/bin" | wc -l)
parallel=$(nproc)
[ "$parallel" -le "$targets" ] || parallel=$targets
rounds=$(( (targets + parallel - 1) / parallel ))
seconds=$(( BUDGET / rounds ))
[ "$seconds" -ge 5 ] || seconds=5
echo "== fuzz: $targets targets, $parallel at a time, $seconds s each"
PARALLEL=$parallel "$BUILD/campaign/campaign.sh" "$seconds" "$BUILD/ci-run"
