#!/usr/bin/env bash
# The example engine (examples/engine) against an installed shadekit:
#   example_test.sh BUILD_TREE SOURCE_DIR PNG_COMPARE
# installs BUILD_TREE into a prefix (staged in one folder, used from another: relocatable),
# configures and builds examples/engine against that prefix alone, then checks that the engine
# draws what the installed `shadekit render` draws for the same program and settings (within
# 1/255 per channel), for uber 1.20 through a compatibility context and uber 4.50 with its std140
# blocks filled from the generated header's structs; the same in a GLFW window under Xvfb;
# and that --watch reloads an edited module (an error first: reported, the old program kept),
# giving the picture `shadekit render` draws from the edited package.
# SHADEKIT_EGL_DEVICE=N draws on EGL device N (a GPU) instead of Mesa's surfaceless platform.
# SHADEKIT_REQUIRE_DISPLAY=1 (./setup.sh test): the window check fails instead of skipping
# when Xvfb or GLFW is missing.
set -uo pipefail
export LC_ALL=C
build_tree=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
compare=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-example.XXXXXX")
engine_pid=""
cleanup() {
  [ -n "$engine_pid" ] && kill "$engine_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 143' TERM INT HUP
export MESA_SHADER_CACHE_DIR="$build_tree/mesa-cache"
device=${SHADEKIT_EGL_DEVICE:--1}

# shellcheck source=../cmake_package/checks.sh
. "$source_dir/tests/cmake_package/checks.sh"

# Pictures within N/255 per channel (quiet: the check's description has the figures).
within() { "$compare" "$1" "$2" --tolerance "$3" >/dev/null; }
figures() { "$compare" "$1" "$2" | sed 's/^png_compare: //'; }

prefix=$tmp/prefix
if ! cmake --install "$build_tree" --prefix "$tmp/staged" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"; fail "cmake --install $build_tree"; finish
fi
mv "$tmp/staged" "$prefix"
pkg=$tmp/pkg  # the package the engine is built from and watches: a copy it may edit
cp -r "$prefix/share/shadekit" "$pkg"
chmod -R u+w "$pkg"
shadekit=$prefix/bin/shadekit

b=$tmp/engine-build
if ! cmake -S "$source_dir/examples/engine" -B "$b" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DENGINE_MANIFEST="$pkg/manifest.toml" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS=-Werror \
  >"$tmp/configure.log" 2>&1; then
  cat "$tmp/configure.log"; fail "configure examples/engine against the installed package"; finish
fi
pass "configure examples/engine against the installed package"
if ! cmake --build "$b" -j 2 >"$tmp/build.log" 2>&1; then
  cat "$tmp/build.log"; fail "build examples/engine (warnings are errors)"; finish
fi
pass "build examples/engine (warnings are errors)"
engine=$b/engine
check "the engine's build read nothing of shadekit's build tree" \
  not grep -qs -e "$build_tree" "$b/CMakeCache.txt" "$b/build.ninja"
check "the engine runs on the installed libshadekit" \
  sh -c "ldd '$engine' | grep -q '$prefix/lib/libshadekit.so'"

# engine flags | shadekit render flags, one case a line: the same settings both ways.
cases=(
  "--target 120|--target 120"
  "--target 450|--target 450"
  "--target 120 --diffuse oren_nayar --specular cook_torrance --roughness 0.5 --f0 0.04|--target 120 --uniform sk_diffuse_model=1 --uniform sk_specular_model=5 --uniform roughness=0.5 --uniform F0=0.04"
  "--target 450 --diffuse oren_nayar --specular cook_torrance --roughness 0.5 --f0 0.04|--target 450 --uniform sk_diffuse_model=1 --uniform sk_specular_model=5 --uniform roughness=0.5 --uniform F0=0.04"
  "--target 450 --diffuse ashikhmin_shirley --specular ashikhmin_shirley --nu 10 --nv 1000 --rotate 30,20|--target 450 --uniform sk_diffuse_model=2 --uniform sk_specular_model=3 --uniform nu=10 --uniform nv=1000 --rotate 30,20"
  "--target 120 --diffuse toon --specular phong --shininess 8 --light-position -0.4,0.5,1,0 --material-diffuse 0.2,0.5,0.8 --size 200x150|--target 120 --uniform sk_diffuse_model=3 --uniform sk_specular_model=1 --shininess 8 --light-position -0.4,0.5,1,0 --material-diffuse 0.2,0.5,0.8 --size 200x150"
  "--target 450 --specular ward --roughness 0.2 --light-position 1,1,2,1 --samples 0 --background 0,0,0|--target 450 --uniform sk_specular_model=4 --uniform roughness=0.2 --light-position 1,1,2,1 --samples 0 --background 0,0,0"
)
n=0
for c in "${cases[@]}"; do
  n=$((n + 1))
  e_args=${c%%|*}
  r_args=${c#*|}
  # shellcheck disable=SC2086
  if ! "$engine" $e_args --device "$device" -o "$tmp/engine-$n.png" 2>"$tmp/engine-$n.log"; then
    cat "$tmp/engine-$n.log"; fail "engine $e_args"; continue
  fi
  # shellcheck disable=SC2086
  if ! "$shadekit" render --manifest "$pkg/manifest.toml" --program uber $r_args --backend egl --device "$device" \
    -o "$tmp/render-$n.png" >"$tmp/render-$n.log" 2>&1; then
    cat "$tmp/render-$n.log"; fail "shadekit render $r_args"; continue
  fi
  check "engine $e_args: $(figures "$tmp/engine-$n.png" "$tmp/render-$n.png")" \
    within "$tmp/engine-$n.png" "$tmp/render-$n.png" 1
done
check "the engine's pictures differ between models (the flags reach the shaders)" \
  not within "$tmp/engine-1.png" "$tmp/engine-3.png" 8

# The same in a window (GLFW on Xvfb's GLX, llvmpipe).
if [ "$device" = -1 ] && command -v xvfb-run >/dev/null && "$engine" --help | grep -q -- --window &&
  grep -q "ENGINE_HAS_GLFW" "$b/build.ninja"; then
  if xvfb-run -a -s "-screen 0 640x480x24" "$engine" --window --frames 5 --target 450 -o "$tmp/window.png" \
    >"$tmp/window.log" 2>&1; then
    check "a GLFW window (Xvfb): $(figures "$tmp/window.png" "$tmp/render-2.png")" \
      within "$tmp/window.png" "$tmp/render-2.png" 1
  else
    cat "$tmp/window.log"; fail "engine --window under xvfb-run"
  fi
elif [ "${SHADEKIT_REQUIRE_DISPLAY:-0}" = 1 ] && [ "$device" = -1 ]; then
  fail "a GLFW window: xvfb-run or GLFW is missing (apt-get install xvfb xauth libglfw3-dev)"
else
  echo "skip a GLFW window: no xvfb-run or no GLFW (or a GPU run)"
fi

# --watch: an edit with an error is reported at the module's line and the old program kept;
# the fix is reloaded; the picture is then the one the edited package renders.
lambert=$pkg/glsl/shadekit/lambert.glsl
"$engine" --target 450 --device "$device" --watch --reloads 1 -o "$tmp/watch.png" >"$tmp/watch.log" 2>&1 &
engine_pid=$!
for _ in $(seq 100); do grep -q "watching" "$tmp/watch.log" && break; sleep 0.1; done
check "engine --watch starts watching the package" grep -q "watching .* files of $pkg/manifest.toml" "$tmp/watch.log"
cp "$lambert" "$tmp/lambert.orig"
# sk_lambert_g's line: the programs call the models on the per-light geometry
line=$(grep -n 'return max(g.nl, 0.0);' "$lambert" | head -1 | cut -d: -f1)
sed -i 's/return max(g.nl, 0.0);/return max(g.nl, 0.0) +;/' "$lambert"
for _ in $(seq 100); do grep -q "keeping the program" "$tmp/watch.log" && break; sleep 0.1; done
# glslang reports a syntax error without a column: LINE, and :COL where it has one.
check "an edit with an error is reported at the module's line" grep -Eq "shadekit/lambert.glsl:$line(:[0-9]+)?: error" "$tmp/watch.log"
check "... and the running program is kept" grep -q "has errors: keeping the program that runs" "$tmp/watch.log"
sed 's/return max(g.nl, 0.0);/return 0.5 * max(g.nl, 0.0);/' "$tmp/lambert.orig" >"$lambert"
for _ in $(seq 200); do kill -0 "$engine_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$engine_pid" 2>/dev/null; then
  fail "engine --watch --reloads 1 exits after the reload (still running after 20 s)"
  kill "$engine_pid"
fi
wait "$engine_pid"
status=$?
engine_pid=""
check "engine --watch --reloads 1 exits 0 after the reload" test "$status" -eq 0
check "the fix is reloaded" grep -q "reloaded uber (450)" "$tmp/watch.log"
"$shadekit" render --manifest "$pkg/manifest.toml" --program uber --target 450 --backend egl --device "$device" \
  -o "$tmp/render-edited.png" >/dev/null 2>&1
check "the reloaded picture is the edited package's: $(figures "$tmp/watch.png" "$tmp/render-edited.png")" \
  within "$tmp/watch.png" "$tmp/render-edited.png" 1
check "... and not the original's" not within "$tmp/watch.png" "$tmp/render-2.png" 8

# Stopped while watching: exit 0, no partial PNG left beside the picture.
"$engine" --target 120 --device "$device" --watch -o "$tmp/stop.png" >"$tmp/stop.log" 2>&1 &
engine_pid=$!
for _ in $(seq 100); do grep -q "watching" "$tmp/stop.log" && break; sleep 0.1; done
kill -TERM "$engine_pid"
wait "$engine_pid"
status=$?
engine_pid=""
check "SIGTERM while watching: exit 0" test "$status" -eq 0
check "... the picture is whole and nothing temporary is left" \
  sh -c "test -s '$tmp/stop.png' && ! ls '$tmp'/stop.png.* 2>/dev/null | grep -q ."
cat "$tmp/watch.log" | sed 's/^/     watch: /'
finish
