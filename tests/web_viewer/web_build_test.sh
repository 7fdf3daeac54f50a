#!/usr/bin/env bash
# shadekit build --web without a browser: the same inputs give byte-identical pages (at -j 1
# and at the default -j), the page loads nothing from a network, refused options and a broken
# module give one clear error, a non-zero exit and no folder.
#   web_build_test.sh SHADEKIT SOURCE_DIR
set -uo pipefail
sk=$1 src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-webbuild.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$tmp/mesa-cache}
fail=0
check() { if eval "$2"; then echo "PASS $1"; else echo "FAIL $1"; fail=1; fi; }
cd "$src" || exit 1

"$sk" build --web "$tmp/a" >"$tmp/a.log" 2>&1; rc_a=$?
"$sk" build --web "$tmp/b" -j 1 >"$tmp/b.log" 2>&1; rc_b=$?
check "build --web exits 0" '[ $rc_a = 0 ] && [ $rc_b = 0 ]'
check "index.html, viewer.js, variants.js written" '[ -s "$tmp/a/index.html" ] && [ -s "$tmp/a/viewer.js" ] && [ -s "$tmp/a/variants.js" ]'
check "byte-identical at -j 1 and the default -j" 'diff -r "$tmp/a" "$tmp/b" >/dev/null'
check "no network: no remote src/href, no fetch or XMLHttpRequest" \
  '! grep -Eq "(src|href)=\"?(https?:)?//" "$tmp/a/index.html" && ! grep -Eq "fetch\(|XMLHttpRequest|import\(" "$tmp/a/viewer.js"'
check "24 specializations of uber" \
  '[ "$(grep -c "\"uber@[0-9]-[0-9]\": {" "$tmp/a/variants.js")" = 24 ]'

# A second build into the same folder replaces the page (and leaves other files alone).
echo old >"$tmp/a/index.html"; echo keep >"$tmp/a/notes.txt"
"$sk" build --web "$tmp/a" >/dev/null 2>&1
check "rebuild replaces the page, keeps other files" 'cmp -s "$tmp/a/index.html" "$tmp/b/index.html" && [ -f "$tmp/a/notes.txt" ]'

"$sk" build --web "$tmp/c" --target 450 >"$tmp/c.log" 2>&1; rc=$?
check "--web --target: exit 2, one line, nothing written" '[ $rc = 2 ] && grep -q "excludes" "$tmp/c.log" && [ ! -e "$tmp/c" ]'

# A planted error in a module: the build fails at the module's line and writes nothing.
mkdir -p "$tmp/pkg" && cp -r manifest.toml glsl "$tmp/pkg/"
sed -i 's/  vec3 e = H - g.N;/  vec3 e = H - g.N +;/' "$tmp/pkg/glsl/shadekit/blinn_phong.glsl"
line=$(grep -n "vec3 e = H - g.N +;" "$tmp/pkg/glsl/shadekit/blinn_phong.glsl" | cut -d: -f1)
(cd "$tmp/pkg" && "$sk" build --web "$tmp/d" >"$tmp/d.log" 2>&1); rc=$?
check "broken module: exit 1, error at glsl/shadekit/blinn_phong.glsl:$line, nothing written" \
  '[ $rc = 1 ] && grep -q "glsl/shadekit/blinn_phong.glsl:$line" "$tmp/d.log" && [ ! -e "$tmp/d" ]'
[ $fail = 0 ] || { echo "--- logs"; cat "$tmp"/*.log; }
exit $fail
