#!/usr/bin/env bash
# Runs a command that needs Chromium (the browser backend), or exits 77 (ctest's skip) with one
# line saying why when there is none; with SHADEKIT_REQUIRE_BROWSER=1 (./setup.sh test, which
# installs it) a missing Chromium is a failure instead (tests/browser/find_chromium.sh).
#
#   with_chromium.sh COMMAND [ARG...]
set -uo pipefail
. "$(dirname "$0")/../browser/find_chromium.sh"
exec "$@"
