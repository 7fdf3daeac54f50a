#!/usr/bin/env bash
# Runs a command that needs Chromium (the browser backend), or exits 77 (ctest's skip) with one
# line saying why when there is none; with SHADEKIT_REQUIRE_BROWSER=1 (./setup.sh test, which
# installs it) a missing Chromium is a failure instead. The same search as shadekit's own:
# $SHADEKIT_CHROMIUM, else chromium, chromium-browser or google-chrome in PATH.
#
#   with_chromium.sh COMMAND [ARG...]
set -uo pipefail
browser=${SHADEKIT_CHROMIUM:-}
if [ -z "$browser" ]; then
  for b in chromium chromium-browser google-chrome; do
    if command -v "$b" >/dev/null 2>&1; then browser=$(command -v "$b"); break; fi
  done
fi
if [ -z "$browser" ] || ! [ -x "$browser" ]; then
  why="no chromium, chromium-browser or google-chrome in PATH; install Debian's chromium or set SHADEKIT_CHROMIUM"
  if [ "${SHADEKIT_REQUIRE_BROWSER:-0}" = 1 ]; then
    echo "FAIL: Chromium not found ($why), and SHADEKIT_REQUIRE_BROWSER=1"
    exit 1
  fi
  echo "SKIP: Chromium not found ($why)"
  exit 77
fi
exec "$@"
