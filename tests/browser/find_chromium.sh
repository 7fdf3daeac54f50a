# Sourced by the browser tests (run_webgl_check.sh, tests/browser_backend/with_chromium.sh):
# sets $browser to Chromium ($SHADEKIT_CHROMIUM, else chromium, chromium-browser or
# google-chrome in PATH: the search shadekit's own browser backend makes), or ends the test
# with one line: exit 77 (ctest's skip), or 1 under SHADEKIT_REQUIRE_BROWSER=1.
browser=${SHADEKIT_CHROMIUM:-}
if [ -z "$browser" ]; then
  for b in chromium chromium-browser google-chrome; do
    if command -v "$b" >/dev/null 2>&1; then browser=$(command -v "$b"); break; fi
  done
fi
if [ -z "$browser" ] || ! [ -x "$browser" ]; then
  why="no chromium, chromium-browser or google-chrome in PATH; install Debian's chromium or set SHADEKIT_CHROMIUM"
  [ -n "${SHADEKIT_CHROMIUM:-}" ] && why="SHADEKIT_CHROMIUM=$SHADEKIT_CHROMIUM is not an executable"
  if [ "${SHADEKIT_REQUIRE_BROWSER:-0}" = 1 ]; then
    echo "FAIL: Chromium not found ($why), and SHADEKIT_REQUIRE_BROWSER=1"
    exit 1
  fi
  echo "SKIP: Chromium not found ($why)"
  exit 77
fi
