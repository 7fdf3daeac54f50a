#!/usr/bin/env bash
# Compiles and links every GLSL ES program of a shadekit build in headless Chromium: the
# 100es programs in WebGL 1, the 300es programs in WebGL 2 (see README.md).
#
#   run_webgl_check.sh --checker WEBGL_CHECK --shadekit SHADEKIT --manifest MANIFEST [BUILD_OPTION...]
#       builds MANIFEST into a fresh temporary folder (shadekit build --manifest MANIFEST
#       --out TMP BUILD_OPTION...), then checks that folder.
#   run_webgl_check.sh --checker WEBGL_CHECK --dir OUT_DIR
#       checks an existing output folder.
#
# Exit status: 0 all passed, 1 a failure, 77 Chromium is missing (ctest SKIP_RETURN_CODE;
# with SHADEKIT_REQUIRE_BROWSER=1 a missing Chromium is a failure, status 1).
# Environment: SHADEKIT_CHROMIUM (the browser binary; default: chromium, chromium-browser or
# google-chrome from PATH), SHADEKIT_BROWSER_TIMEOUT (seconds, default 180),
# SHADEKIT_BROWSER_KEEP=1 (keep the temporary folder: page, DOM dump, browser log).
#
# How Chromium is driven: a self-contained page, run with --dump-dom. Compile and link status
# queries are synchronous, so the page's inline script has finished, and written its results
# into the DOM, before the load event after which --dump-dom prints the DOM and the browser
# quits on its own: no protocol client is needed, and the whole exchange is two files (page in,
# DOM out). Console messages that the browser itself emits (WebGL warnings, uncaught errors)
# come from its log on stderr (--enable-logging=stderr); the page never writes to the console
# itself, so any CONSOLE line there is a failure. The DevTools protocol (--remote-debugging-pipe)
# would add console levels and navigation control, at the cost of a protocol client; for
# compile and link checks nothing needs more than one page load.
set -uo pipefail

checker="" shadekit="" manifest="" dir=""
while (($#)); do
  case "$1" in
    --checker) checker=$2; shift 2 ;;
    --shadekit) shadekit=$2; shift 2 ;;
    --manifest) manifest=$2; shift 2; break ;;
    --dir) dir=$2; shift 2 ;;
    *) echo "run_webgl_check.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
build_options=("$@")
if [ -z "$checker" ] || { [ -z "$dir" ] && { [ -z "$shadekit" ] || [ -z "$manifest" ]; }; }; then
  echo "usage: run_webgl_check.sh --checker WEBGL_CHECK (--dir OUT_DIR |" \
       "--shadekit SHADEKIT --manifest MANIFEST [BUILD_OPTION...])" >&2
  exit 2
fi

# The browser, or a clear one-line message: skip, or fail when a browser is required.
. "$(dirname "$0")/find_chromium.sh"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-webgl.XXXXXX") || exit 1
browser_pid=""
# Ends every process of this run's browser: its process group (timeout puts itself and the
# browser in a group of its own) and whatever left that group but names the temporary folder
# on its command line (crashpad handlers start their own sessions; their database is in it).
end_browser() {
  if [ -n "$browser_pid" ]; then
    kill -KILL -- "-$browser_pid" 2>/dev/null
    browser_pid=""
  fi
  local f p
  for f in $(grep -lF -- "$tmp/" /proc/[0-9]*/cmdline 2>/dev/null); do
    p=${f#/proc/}
    p=${p%/cmdline}
    [ "$p" != "$$" ] && kill -KILL "$p" 2>/dev/null
  done
  return 0
}
cleanup() {
  end_browser
  if [ "${SHADEKIT_BROWSER_KEEP:-0}" = 1 ]; then
    echo "kept $tmp"
  else
    rm -rf "$tmp"
  fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

start=$SECONDS
if [ -z "$dir" ]; then
  # shadekit validates with Mesa: its shader cache never goes to ~/.cache (ctest sets one).
  export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$tmp/mesa-cache}
  dir=$tmp/out
  if ! "$shadekit" build --manifest "$manifest" --out "$dir" "${build_options[@]}" >"$tmp/build.log" 2>&1; then
    echo "FAIL: shadekit build --manifest $manifest --out $dir ${build_options[*]}"
    sed 's/^/    /' "$tmp/build.log"
    exit 1
  fi
  echo "# built: shadekit build --manifest $manifest --out TMP${build_options[*]:+ ${build_options[*]}} ($((SECONDS - start)) s)"
fi

"$checker" page "$dir" "$tmp/page.html" || exit 1

# A fresh profile, config and home in the temporary folder; no background networking (the
# machine's network is closed, and the page needs none); SwiftShader through ANGLE, so WebGL
# works with no GPU. --no-sandbox: CI containers (and root) can't start Chromium's sandbox;
# the page is generated here and loads nothing else.
mkdir -p "$tmp/profile" "$tmp/home" "$tmp/config"
limit=${SHADEKIT_BROWSER_TIMEOUT:-180}
browser_start=$SECONDS
HOME=$tmp/home XDG_CONFIG_HOME=$tmp/config XDG_CACHE_HOME=$tmp/home/.cache \
  timeout -k 5 "$limit" "$browser" \
  --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
  --no-first-run --no-default-browser-check --disable-background-networking \
  --disable-component-update --disable-sync --disable-quic --disable-extensions \
  --disable-default-apps --disable-breakpad --metrics-recording-only \
  --user-data-dir="$tmp/profile" --enable-logging=stderr --v=0 \
  --dump-dom "file://$tmp/page.html" >"$tmp/dom.html" 2>"$tmp/browser.log" </dev/null &
browser_pid=$!
wait "$browser_pid"
rc=$?
end_browser
if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then
  echo "FAIL: Chromium did not finish within $limit s (killed); last lines of its log:"
  grep -v -i dbus "$tmp/browser.log" | tail -n 20 | sed 's/^/    /'
  exit 1
fi
if [ "$rc" != 0 ]; then
  echo "FAIL: Chromium exited with status $rc; last lines of its log:"
  grep -v -i dbus "$tmp/browser.log" | tail -n 20 | sed 's/^/    /'
  exit 1
fi
echo "# browser ran $((SECONDS - browser_start)) s ($browser)"

# Source paths in the line maps are shown relative to the manifest's folder (or the
# current one, for --dir).
root=$PWD
[ -n "$manifest" ] && root=$(cd "$(dirname "$manifest")" && pwd)
"$checker" report "$dir" "$tmp/dom.html" --log "$tmp/browser.log" --root "$root"
status=$?
echo "# total $((SECONDS - start)) s"
exit $status
