#!/usr/bin/env bash
# Writes docs/web-viewer.png: the viewer page (shadekit build --web) as headless Chromium shows
# it (docs/web-viewer.md). Run from anywhere:
#   tests/web_viewer/make_screenshot.sh [path/to/shadekit]     (default: build/tools/cli/shadekit)
set -euo pipefail
cd "$(dirname "$0")/../.."
SK="${1:-build/tools/cli/shadekit}"
[ -x "$SK" ] || { echo "make_screenshot: no shadekit at $SK (build it, or pass its path)" >&2; exit 2; }
browser=${SHADEKIT_CHROMIUM:-$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)}
[ -n "$browser" ] || { echo "make_screenshot: no chromium in PATH (or set SHADEKIT_CHROMIUM)" >&2; exit 2; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-shot.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$tmp/mesa-cache}"
"$SK" build --web "$tmp/web" >/dev/null
mkdir -p "$tmp/profile" "$tmp/home"
HOME=$tmp/home timeout -k 5 120 "$browser" --headless=new --no-sandbox --use-angle=swiftshader \
  --enable-unsafe-swiftshader --no-first-run --disable-background-networking --disable-component-update \
  --disable-extensions --user-data-dir="$tmp/profile" --hide-scrollbars --window-size=960,660 \
  --screenshot="$tmp/shot.png" "file://$tmp/web/index.html" >/dev/null 2>"$tmp/browser.log" </dev/null || {
  echo "make_screenshot: chromium failed:" >&2; tail -n 5 "$tmp/browser.log" >&2; exit 1; }
cp "$tmp/shot.png" docs/web-viewer.png
echo "wrote docs/web-viewer.png"
