#!/bin/sh
# Opt-in external corpus (not in ctest): lint every .glsl file of the npm package `lygia` as a
# fragment stage and print the findings by rule.
#   tests/lint/lygia.sh [SHADEKIT] [TIMEOUT_SECONDS]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
shadekit=${1:-$root/build/tools/cli/shadekit}
limit=${2:-600}
cache=$root/build/.cache/npm
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$root/build/.cache/mesa}
if [ ! -d "$cache/node_modules/lygia" ]; then
  mkdir -p "$cache"
  npm install --prefix "$cache" --no-audit --no-fund --silent lygia >/dev/null
fi
pkg=$cache/node_modules/lygia
out=$root/build/.cache/lygia-lint.txt
find "$pkg" -name '*.glsl' -not -path '*/node_modules/lygia/node_modules/*' | sort > "$out.files"
echo "lygia $(node -p "require('$pkg/package.json').version" 2>/dev/null || echo '?'): $(wc -l < "$out.files") .glsl files"
start=$(date +%s)
# Each file as a fragment stage; -I the package root so "lygia/..." includes resolve too.
rc=0
(cd "$pkg" && xargs -a "$out.files" timeout "$limit" "$shadekit" lint -I "$pkg/.." -I "$pkg" \
    --target 120 --target 330 --target 100es --target 300es > "$out" 2> "$out.err") || rc=$?
echo "exit $rc in $(( $(date +%s) - start )) s; findings: $(grep -c ': \(warning\|error\): ' "$out" || true)"
echo "by rule:"
sed -n 's/.*\[\([a-z0-9-]*\)\]$/\1/p' "$out" | sort | uniq -c | sort -rn
echo "(full list: $out)"
