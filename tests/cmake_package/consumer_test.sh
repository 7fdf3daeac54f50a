#!/usr/bin/env bash
# The installed CMake package in a scratch engine project (docs/cmake.md):
#   consumer_test.sh BUILD_TREE GENERATOR
# installs BUILD_TREE into a temporary prefix, copies the bundled package there (the copy the
# consumer owns and edits), configures tests/cmake_package/consumer with GENERATOR
# ("Ninja" or "Unix Makefiles") and CMAKE_PREFIX_PATH=<prefix>, then asserts what each build
# does: a fresh build writes every output; a second one does nothing; touching a module
# rebuilds exactly the programs whose depfiles name it (and the C++ that includes their
# headers); a manifest edit re-runs configure and rebuilds only the program it changed; an
# error in a module fails the build with module/file.glsl:LINE[:COL] in the log.
set -uo pipefail
export LC_ALL=C
build_tree=$(cd "$1" && pwd)
generator=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-cmake-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM INT HUP  # a ctest timeout still runs the EXIT trap
export MESA_SHADER_CACHE_DIR="$build_tree/mesa-cache"

# shellcheck source=checks.sh
. "$(dirname "$0")/checks.sh"

prefix=$tmp/prefix
pkg=$tmp/pkg
b=$tmp/build
out=$b/shadekit/consumer
# Installed in one folder, used from another: the package must be relocatable.
if ! cmake --install "$build_tree" --prefix "$tmp/staged" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"
  fail "cmake --install $build_tree"
  finish
fi
mv "$tmp/staged" "$prefix"
check "the installed package names no build or staging folder" \
  not grep -rqs -e "$build_tree" -e "$tmp/staged" "$prefix/lib/cmake/shadekit"
cp -r "$prefix/share/shadekit" "$pkg"
chmod -R u+w "$pkg"

if ! cmake -S "$here/consumer" -B "$b" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCONSUMER_MANIFEST="$pkg/manifest.toml" >"$tmp/configure.log" 2>&1; then
  cat "$tmp/configure.log"
  fail "configure the consumer with find_package(shadekit CONFIG REQUIRED) ($generator)"
  finish
fi
pass "configure the consumer with find_package(shadekit CONFIG REQUIRED) ($generator)"

build() {  # log name [cmake --build arguments]; returns the build's status
  local log=$tmp/$1.log t0 rc
  shift
  t0=$(date +%s.%N)
  cmake --build "$b" -j 2 "$@" >"$log" 2>&1
  rc=$?
  awk -v a="$t0" -v b="$(date +%s.%N)" -v n="$(basename "$log" .log)" 'BEGIN { printf "     (build %s: %.1f s)\n", n, b - a }'
  return $rc
}
# Keep going past the first failed command, so every failing program reports.
if [ "$generator" = Ninja ]; then keep_going=(-- -k 0); else keep_going=(-- -k); fi
# The programs whose command ran, sorted, one line: "gouraud lambert ..."
ran() {  # log name, custom target
  grep -o "shadekit: program [a-z0-9_-]* ($2)" "$tmp/$1.log" | awk '{print $3}' | sort | tr '\n' ' ' | sed 's/ $//'
}
compiled_main() { grep -q "Building CXX object CMakeFiles/consumer.dir/main.cpp.o" "$tmp/$1.log"; }
# Modification times of every output (the files written are the declared ones: checked
# below), "path mtime" per line.
stamps() { find "$out" -type f ! -name '*.d' -printf '%p %T@\n'; }
# The programs (sorted, one line) whose outputs changed between two stamps files.
changed() {
  join <(sort "$1") <(sort "$2") | awk '$2 != $3 {print $1}' | while read -r f; do
    n=$(basename "$f"); echo "${n%%.*}"
  done | sort -u | tr '\n' ' ' | sed 's/ $//'
}
# The programs whose depfile DIR/<program>.d names a file (the expected rebuild set).
readers() {
  local f
  for f in "$out"/*.d; do
    grep -q "$1" "$f" && basename "$f" .d
  done | sort | tr '\n' ' ' | sed 's/ $//'
}
up_to_date() {  # nothing left to do, asked of the build tool itself
  if [ "$generator" = Ninja ]; then
    ninja -C "$b" -n | grep -q "no work to do"
  else
    # The top-level Makefile's targets are phony (make -q always says 1 there): ask the
    # rules of the files themselves.
    local rel
    rel=$(sed "s|^$b/||" "$b/outputs.txt")
    (cd "$b" && make -q -f CMakeFiles/consumer_shaders.dir/build.make $rel &&
      make -q -f CMakeFiles/consumer.dir/build.make consumer)
  fi
}

# 1. A fresh build writes every output.
start=$(date +%s)
check "fresh build succeeds" build fresh
all="gouraud lambert toon uber uber-oren-nayar-cook-torrance"
check "fresh build runs one command per program: $all" test "$(ran fresh consumer)" = "$all"
missing=$(while read -r f; do [ -f "$f" ] || echo "$f"; done <"$b/outputs.txt")
check "fresh build writes every declared output ($(wc -l <"$b/outputs.txt") files)" test -z "$missing"
[ -z "$missing" ] || echo "$missing" | head
# What the tool wrote is exactly what the function declared (besides the depfiles), and each
# program's depfile names exactly its declared outputs.
check "the files written are the declared outputs, no more" \
  diff <(find "$out" -type f ! -name '*.d' | sort) <(sort "$b/outputs.txt")
# The outputs a depfile's rule names (before its first ':'), one a line.
depfile_targets() { sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$1" | head -1 | cut -d: -f1 | tr ' ' '\n' | grep -v '^$' | sort; }
declared_of() { awk -v p="$1" '{ n = $0; sub(/.*\//, "", n); sub(/\..*/, "", n); if (n == p) print }' "$b/outputs.txt" | sort; }
depfile_outputs_match() {
  local p
  for p in $all; do
    diff <(depfile_targets "$out/$p.d") <(declared_of "$p") || return 1
  done
}
check "each DIR/<program>.d names exactly the program's declared outputs" depfile_outputs_match
check "the consumer, which includes lambert.h, runs" "$b/consumer"
if [ -x "$b/api_consumer" ]; then
  check "the consumer linked with shadekit::shadekit runs" "$b/api_consumer"
fi
echo "     (fresh build: $(($(date +%s) - start)) s)"

# 2. A second build does nothing.
check "a second build does nothing (the build tool says so)" up_to_date
build again
check "a second build runs no command" test -z "$(ran again consumer)"
check "a second build compiles nothing" not grep -q "Building CXX" "$tmp/again.log"

# 3.-5. A touched module rebuilds exactly the programs that read it.
touch_and_check() {  # module, expected programs (sorted, space-separated), main.cpp recompiled (yes/no)
  local module=$1 expected=$2 main=$3 name
  name=$(basename "$module" .glsl)
  check "the depfiles say $module is read by: $expected" test "$(readers "/$module")" = "$expected"
  stamps >"$tmp/before-$name"
  touch "$pkg/glsl/$module"
  check "touching $module: the build tool sees work" not up_to_date
  check "touching $module: the build succeeds" build "touch-$name"
  check "touching $module rebuilds exactly: $expected" test "$(ran "touch-$name" consumer)" = "$expected"
  stamps >"$tmp/after-$name"
  check "touching $module rewrites exactly the outputs of: $expected" \
    test "$(changed "$tmp/before-$name" "$tmp/after-$name")" = "$expected"
  if [ "$main" = yes ]; then
    check "touching $module recompiles main.cpp (lambert.h changed)" compiled_main "touch-$name"
  else
    check "touching $module does not recompile main.cpp" not grep -q "main.cpp.o" "$tmp/touch-$name.log"
  fi
  check "after it, nothing is left to do" up_to_date
}
touch_and_check shadekit/common.glsl "$all" yes
touch_and_check shadekit/ward.glsl "uber" no
touch_and_check shadekit/toon.glsl "toon uber" no

# 6. Editing the manifest re-runs configure; only the edited program is rebuilt.
stamps >"$tmp/before-manifest"
sed -i 's/^defines = { SK_DIFFUSE = "SK_DIFFUSE_OREN_NAYAR"/defines = { SK_CONSUMER_EDIT = 1, SK_DIFFUSE = "SK_DIFFUSE_OREN_NAYAR"/' "$pkg/manifest.toml"
check "the manifest edit took" grep -q SK_CONSUMER_EDIT "$pkg/manifest.toml"
check "after a manifest edit the build succeeds" build manifest
check "a manifest edit re-runs configure" grep -q "Configuring done" "$tmp/manifest.log"
check "a manifest edit of one program rebuilds that program alone" \
  test "$(ran manifest consumer)" = "uber-oren-nayar-cook-torrance"
stamps >"$tmp/after-manifest"
check "a manifest edit rewrites only that program's outputs" \
  test "$(changed "$tmp/before-manifest" "$tmp/after-manifest")" = "uber-oren-nayar-cook-torrance"
check "after it, nothing is left to do" up_to_date

# 7. An error in a module fails the build and names module/file.glsl:LINE[:COL].
cp "$pkg/glsl/shadekit/toon.glsl" "$tmp/toon.glsl"
stamps >"$tmp/before-error"
sed -i '15s/.*/#include "no_such_module.glsl"/' "$pkg/glsl/shadekit/toon.glsl"
check "a missing include fails the build" not build error-include "${keep_going[@]}"
check "the log names glsl/shadekit/toon.glsl:15:10" grep -q "glsl/shadekit/toon.glsl:15:10: error: cannot find \"no_such_module.glsl\"" "$tmp/error-include.log"
cp "$tmp/toon.glsl" "$pkg/glsl/shadekit/toon.glsl"
# The first plain `return 0.0;` of toon.glsl (sk_toon_level's last level), wherever it sits.
ret=$(grep -n '^  return 0.0;$' "$pkg/glsl/shadekit/toon.glsl" | head -1 | cut -d: -f1)
sed -i "${ret}s/return 0.0;/return sk_no_such_level;/" "$pkg/glsl/shadekit/toon.glsl"
check "an undeclared identifier fails the build" not build error-glsl "${keep_going[@]}"
check "the log names glsl/shadekit/toon.glsl:$ret (glslang)" grep -q "glsl/shadekit/toon.glsl:$ret: error: 'sk_no_such_level' : undeclared identifier" "$tmp/error-glsl.log"
stamps >"$tmp/after-error"
check "a failed build writes nothing" test -z "$(changed "$tmp/before-error" "$tmp/after-error")"
check "the same error fails the Mesa-validated toon" not build error-mesa --target consumer_mesa
check "the log names glsl/shadekit/toon.glsl:$ret:COL (Mesa)" grep -Eq "glsl/shadekit/toon.glsl:$ret:[0-9]+: error: .sk_no_such_level. undeclared" "$tmp/error-mesa.log"
check "Mesa's toon wrote nothing" test -z "$(find "$b/shadekit/consumer_mesa" -type f ! -name '*.d' 2>/dev/null)"
cp "$tmp/toon.glsl" "$pkg/glsl/shadekit/toon.glsl"
check "with the module fixed the build succeeds" build fixed
check "with the module fixed only its readers are rebuilt" test "$(ran fixed consumer)" = "toon uber"
check "after it, nothing is left to do" up_to_date
echo "     ($generator: $(($(date +%s) - start)) s of builds)"
finish
