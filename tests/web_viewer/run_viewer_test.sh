#!/usr/bin/env bash
# The web viewer page (shadekit build --web) in headless Chromium, through the browser check's
# driver (tests/browser/run_webgl_check.sh --checker viewer_check --dir WEBDIR): see
# docs/web-viewer.md, "Tests".
#
#   run_viewer_test.sh --checker VIEWER_CHECK --shadekit SHADEKIT --manifest MANIFEST
#                      --driver RUN_WEBGL_CHECK [--plant | --ui]
#
# Builds the page into a temporary folder; without --plant renders each case's reference with
# `shadekit render` (OSMesa's llvmpipe, the default backend) and compares the page's pixels with
# it; with --plant swaps a broken line into a module's code in the page and checks where the
# page says the error is; with --ui opens the interactive page as it is and checks that it drew
# in WebGL 2 with no error. Exit status: run_webgl_check.sh's (0, 1, or 77 without Chromium).
set -uo pipefail
checker="" shadekit="" manifest="" driver="" plant=""
while (($#)); do
  case "$1" in
    --checker) checker=$2; shift 2 ;;
    --shadekit) shadekit=$2; shift 2 ;;
    --manifest) manifest=$2; shift 2 ;;
    --driver) driver=$2; shift 2 ;;
    --plant) plant=--plant; shift ;;
    --ui) plant=--ui; shift ;;
    *) echo "run_viewer_test.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
if [ -z "$checker" ] || [ -z "$shadekit" ] || [ -z "$manifest" ] || [ -z "$driver" ]; then
  echo "usage: run_viewer_test.sh --checker VIEWER_CHECK --shadekit SHADEKIT --manifest MANIFEST --driver RUN_WEBGL_CHECK [--plant]" >&2
  exit 2
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-viewer.XXXXXX") || exit 1
trap 'if [ "${SHADEKIT_BROWSER_KEEP:-0}" = 1 ]; then echo "kept $tmp"; else rm -rf "$tmp"; fi' EXIT
trap 'exit 1' INT TERM HUP
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$tmp/mesa-cache}
# Relative module paths in the line maps, as the page shows them: run from the manifest's folder.
cd "$(dirname "$manifest")" || exit 1
export SHADEKIT_SOURCE_DIR=$PWD
start=$SECONDS
if ! "$shadekit" build --manifest "$manifest" --web "$tmp/web" >"$tmp/build.log" 2>&1; then
  echo "FAIL: shadekit build --manifest $manifest --web $tmp/web"
  sed 's/^/    /' "$tmp/build.log"
  exit 1
fi
mkdir -p "$tmp/ref"
"$checker" plan "$tmp/web" "$tmp/ref" $plant >"$tmp/renders.txt" || exit 1
n=0
while read -r -a args; do
  if ! "$shadekit" render --manifest "$manifest" "${args[@]}" >"$tmp/render.log" 2>&1; then
    echo "FAIL: shadekit render ${args[*]}"
    sed 's/^/    /' "$tmp/render.log"
    exit 1
  fi
  n=$((n + 1))
done <"$tmp/renders.txt"
echo "# page built, $n reference pictures rendered ($((SECONDS - start)) s)"
SHADEKIT_VIEWER_CASES=$tmp/ref/cases.json "$driver" --checker "$checker" --dir "$tmp/web"
