#!/usr/bin/env bash
# The Debian package (docs/cmake.md):  deb_test.sh BUILD_TREE SOURCE_DIR
# builds it with `cpack -G DEB` and checks that its files are the install tree's (names and
# bytes) and that its Depends was computed by dpkg-shlibdeps. As root it then installs it with
# apt-get, runs the installed `shadekit build` on the installed bundled package, and removes
# it again (a trap: also when a check fails). Not root: that part is skipped (exit 77, which
# ctest reports as a skip) after the rest has passed.
set -uo pipefail
export LC_ALL=C
build_tree=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-deb.XXXXXX")
installed_here=0
cleanup() {
  if [ "$installed_here" = 1 ]; then
    echo "removing the shadekit package"
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 purge -y -q shadekit >"$tmp/remove.log" 2>&1 ||
      cat "$tmp/remove.log"
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 143' TERM INT HUP  # a ctest timeout still runs the EXIT trap
export MESA_SHADER_CACHE_DIR="$build_tree/mesa-cache"

# shellcheck source=checks.sh
. "$(dirname "$0")/checks.sh"

# The install tree, with its install manifest (the list of files installed).
prefix=$tmp/prefix
if ! cmake -DBUILD_TREE="$build_tree" -DPREFIX="$prefix" -DLIST="$tmp/install_manifest.txt" \
  -P "$source_dir/tests/cmake_package/install_tree.cmake" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"
  fail "install the build tree"
  finish
fi
if ! cpack -G DEB --config "$build_tree/CPackConfig.cmake" -B "$tmp/deb" >"$tmp/cpack.log" 2>&1; then
  cat "$tmp/cpack.log"
  fail "cpack -G DEB"
  finish
fi
deb=$(ls "$tmp"/deb/shadekit_*.deb 2>/dev/null | head -1)
check "cpack -G DEB writes shadekit_<version>_<arch>.deb" test -n "$deb"
[ -n "$deb" ] || finish

# Its files are the install tree's: the same names (dpkg-deb -c against the install manifest)...
sed "s|^$prefix/||" "$tmp/install_manifest.txt" | grep -v '^$' | sort >"$tmp/installed.txt"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ { print $6 }' | sed 's|^\./usr/||' | sort >"$tmp/packaged.txt"
check "dpkg-deb -c lists exactly the install manifest's $(wc -l <"$tmp/installed.txt") files (under /usr)" \
  diff "$tmp/installed.txt" "$tmp/packaged.txt"
# ... and the same bytes.
mkdir -p "$tmp/x"
dpkg-deb -x "$deb" "$tmp/x"
check "the package's files have the install tree's bytes" diff -r "$prefix" "$tmp/x/usr"
depends=$(dpkg-deb -f "$deb" Depends)
echo "     Depends: $depends"
check "Depends was computed from the binaries (libc6, libstdc++6, libtomlplusplus3, libfmt9)" \
  bash -c 'for p in libc6 libstdc++6 libtomlplusplus3 libfmt9; do grep -q "\b$p (>=" <<<"$1" || exit 1; done' _ "$depends"
check "Depends names the libraries opened with dlopen (libosmesa6, libegl1)" \
  bash -c 'grep -q "libosmesa6" <<<"$1" && grep -q "libegl1" <<<"$1"' _ "$depends"

# Installed with apt-get (root only: CI runs as root).
if [ "$(id -u)" -ne 0 ]; then
  echo "skipped: installing the package needs root (apt-get install ./shadekit_*.deb); CI runs as root"
  finish 77
fi
if dpkg-query -W -f='${Status}' shadekit 2>/dev/null | grep -q "install ok installed"; then
  echo "skipped: a shadekit package is already installed on this system; this test leaves it alone"
  finish 77
fi
installed_here=1
if ! (cd "$(dirname "$deb")" && DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 install -y -q \
  --no-install-recommends "./$(basename "$deb")") >"$tmp/apt.log" 2>&1; then
  cat "$tmp/apt.log"
  fail "apt-get install ./$(basename "$deb")"
  finish
fi
pass "apt-get install ./$(basename "$deb")"
check "dpkg -L shadekit lists the CMake package" bash -c 'dpkg -L shadekit | grep -qx /usr/lib/cmake/shadekit/shadekitConfig.cmake'
check "the installed shadekit is on the PATH at /usr/bin/shadekit" test "$(command -v shadekit)" = /usr/bin/shadekit
# find_package from the system prefix, no CMAKE_PREFIX_PATH; the version file's rule for 0.x.
find_in() {  # folder, version asked for
  mkdir -p "$tmp/$1"
  printf 'cmake_minimum_required(VERSION 3.25)\nproject(f NONE)\nfind_package(shadekit %s CONFIG REQUIRED)\nmessage(STATUS "shadekit: ${SHADEKIT_EXECUTABLE} ${SHADEKIT_MANIFEST}")\n' \
    "$2" >"$tmp/$1/CMakeLists.txt"
  cmake -S "$tmp/$1" -B "$tmp/$1/build" >"$tmp/$1.log" 2>&1
}
find_in find01 0.1
check "find_package(shadekit 0.1 CONFIG REQUIRED) finds /usr with no CMAKE_PREFIX_PATH" \
  grep -q "shadekit: /usr/bin/shadekit /usr/share/shadekit/manifest.toml" "$tmp/find01.log"
check "find_package(shadekit 0.2) fails" not find_in find02 0.2
check "... because the version file refuses 0.1.x (SameMinorVersion below 1.0)" \
  grep -q "version: 0.1" "$tmp/find02.log"
out=$tmp/out
(cd "$tmp" && /usr/bin/shadekit build --manifest /usr/share/shadekit/manifest.toml --out "$out" --depfile) \
  >"$tmp/build.log" 2>&1
status=$?
check "the installed shadekit builds the installed bundled package (Mesa included)" test "$status" -eq 0
[ "$status" -eq 0 ] || cat "$tmp/build.log"
check "its build validated with Mesa" grep -q "^Mesa: llvmpipe" "$tmp/build.log"
check "its build wrote headers, Vulkan SPIR-V and depfiles" \
  test -s "$out/include/uber.h" -a -s "$out/450/uber.frag.vk.spv" -a -s "$out/lambert.d"
check "its depfiles name the installed modules" grep -q "/usr/share/shadekit/glsl/shadekit/common.glsl" "$out/lambert.d"

installed_here=0
DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 purge -y -q shadekit >"$tmp/remove.log" 2>&1
check "apt-get purge shadekit" test $? -eq 0
check "after removal /usr/bin/shadekit is gone" test ! -e /usr/bin/shadekit
check "after removal /usr/share/shadekit is gone" test ! -e /usr/share/shadekit
finish
