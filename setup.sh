#!/usr/bin/env bash
# Installs what shadekit needs from Debian 12 when it is missing, then configures and builds.
# Idempotent; works as root (no sudo) or as a user with sudo.
#   ./setup.sh            install, build, run the main job: shadekit build -> out/
#   ./setup.sh test       install, build (plain and ASan+UBSan), run the whole test suite
#   ./setup.sh deps       install only
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake pkg-config ninja-build
  glslang-dev glslang-tools spirv-tools
  libosmesa6-dev libegl-dev libegl-mesa0 libopengl-dev
  libglm-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libstb-dev nlohmann-json3-dev libtinyobjloader-dev
  valgrind
)
# Only the test suite needs these: clang++ compiles the generated C++ headers beside g++,
# Debian's python3-jsonschema checks the reflection JSON against its schema, and Chromium
# compiles the ES variants in WebGL 1 and WebGL 2 (ANGLE on SwiftShader); the example engine
# (examples/engine) opens its GLFW window on Xvfb; Debian's piglit holds the .shader_test
# files of the piglit fixed set (tests/piglit/fixed_set.tsv; 34 MB download).
TEST_PACKAGES=(clang python3-jsonschema chromium dpkg-dev file libglfw3-dev xvfb xauth piglit)  # dpkg-dev, file: cpack -G DEB (dpkg-shlibdeps; file finds the ELF files)
TEST_PACKAGES+=(libclang-rt-14-dev)  # libFuzzer and clang's sanitizer runtimes: the fuzz step (docs/fuzzing.md)
[ "${1:-build}" = "test" ] && PACKAGES+=("${TEST_PACKAGES[@]}")

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
MODE="${1:-build}"
[ "$MODE" = "deps" ] && exit 0

# Mesa's shader cache stays inside the build tree, never in ~/.cache.
export MESA_SHADER_CACHE_DIR="$PWD/build/mesa-cache"
JOBS=$(nproc)

configure_and_build() {  # folder, extra cmake args...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
}
# Debug info as line tables only (-g1): file:line in backtraces, perf and sanitizer reports, and
# builds about a quarter faster than with full -g (measured: cmd_validate.cpp 17.3 s -> 12.7 s at
# -O2, 21.3 s -> 18.6 s in the sanitized -O0 tree).
PLAIN=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
SANITIZED=(-DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DSHADEKIT_SANITIZE=ON)

case "$MODE" in
  build)
    # The main job needs the shadekit binary alone, not the test binaries (./setup.sh test).
    cmake -S . -B build -G Ninja "${PLAIN[@]}" >/dev/null
    cmake --build build -j "$JOBS" --target shadekit
    ./build/tools/cli/shadekit build --manifest manifest.toml --out out --depfile
    ;;
  test)
    configure_and_build build "${PLAIN[@]}"
    configure_and_build build-asan "${SANITIZED[@]}"
    status=0
    # Chromium was installed above: a browser test that cannot start it fails, not skips.
    export SHADEKIT_REQUIRE_BROWSER=1
    # Likewise piglit: the fixed set of its files fails rather than skips without them.
    export SHADEKIT_REQUIRE_PIGLIT=1
    # Likewise Xvfb and GLFW: the example engine's window check fails rather than skips.
    export SHADEKIT_REQUIRE_DISPLAY=1
    echo "== tests (RelWithDebInfo)"
    (cd build && ctest --output-on-failure -j "$JOBS") || status=1
    echo "== tests (AddressSanitizer + UndefinedBehaviorSanitizer)"
    (cd build-asan && ctest --output-on-failure -j "$JOBS") || status=1
    echo "== fuzz (libFuzzer on every parser, briefly; docs/fuzzing.md)"
    tests/fuzz/ci.sh || status=1
    exit $status
    ;;
  *)
    echo "setup.sh: unknown mode '$MODE' (build, test or deps)" >&2
    exit 2
    ;;
esac
