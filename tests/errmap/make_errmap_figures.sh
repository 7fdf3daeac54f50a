#!/usr/bin/env bash
# Writes docs/errmap/<stem>.E.png, .value.png and .svg (`shadekit errmap` on OSMesa/llvmpipe,
# target 450, 90 x 90 cells of 1 degree, phi_d = 90) for every model and variant of
# docs/models/ that has the (N, L, V, floats) signature, at 2-3 parameter values each, and
# regenerates the table of the worst E per map in docs/errmap.md. The CSVs (about 1 MB a map)
# stay in a temporary folder unless --keep-csv DIR is given. About 20 s on the 2-core machine.
# Run from anywhere:
#   tests/errmap/make_errmap_figures.sh [--keep-csv DIR] [path/to/shadekit]   (default: build/tools/cli/shadekit)
set -euo pipefail
cd "$(dirname "$0")/../.."
KEEP=""
if [ "${1:-}" = "--keep-csv" ]; then KEEP="$2"; shift 2; fi
SK="${1:-build/tools/cli/shadekit}"
[ -x "$SK" ] || { echo "make_errmap_figures: no shadekit at $SK (build it, or pass its path)" >&2; exit 2; }
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-/tmp/shadekit-errmap-cache}"
OUT=docs/errmap
DOC=docs/errmap.md
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
MAPS="$TMP/maps"
TABLE="$TMP/table.md"
CMDS="$TMP/cmds.md"
# Provenance: the commit, and whether the modules or references differ from it.
REV=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
DIRTY=$(git status --porcelain -- glsl tools/reference 2>/dev/null | head -1 || true)
echo "Modules and references of commit $REV${DIRTY:+, with uncommitted changes in glsl/ or tools/reference/}." > "$TABLE"
echo >> "$TABLE"
echo "| function | parameters | max E | at theta_h, theta_d | gpu | reference | cells E > 16 | of which gpu 0, reference < 1e-30 | E > 16 at theta_h | at theta_d | map |" >> "$TABLE"
echo "|---|---|---|---|---|---|---|---|---|---|---|" >> "$TABLE"
: > "$CMDS"

# map MODULE FUNCTION ARGS...: the maps of one command, and their rows of the table.
map() {
  local module="$1" fn="$2"
  shift 2
  rm -rf "$TMP/run"
  "$SK" errmap -I glsl --module "$module" --function "$fn" --size 90 "$@" --out "$TMP/run" > "$TMP/summary.txt"
  echo "- \`shadekit errmap -I glsl --module $module --function $fn --size 90${*:+ $*} --out $OUT\`" >> "$CMDS"
  mkdir -p "$MAPS"
  for csv in "$TMP"/run/*.csv; do
    local stem
    stem=$(basename "$csv" .csv)
    awk -F, -v fn="$fn" -v stem="$stem" '
      function bad(e) { return e == "inf" || e == "nan" || e + 0 > 16 }
      /^# shadekit errmap/ { p = $0; sub(/.*; /, "", p); if (p == "no parameters") p = "-"; gsub(/ /, ", ", p); gsub(/=/, " = ", p); next }
      /^# grid/ { if (match($0, /phi_h [^,]*/)) { ph = substr($0, RSTART + 6, RLENGTH - 6); if (ph != "0") p = p ", phi_h = " ph }
                  if (match($0, /phi_d [^,]*/)) { pd = substr($0, RSTART + 6, RLENGTH - 6); if (pd != "90") p = p ", phi_d = " pd }
                  sub(/^-, /, "", p); next }
      /^#/ || $1 == "theta_h" { next }
      {
        e = $12; k = (e == "inf" || e == "nan") ? 1e308 : e + 0
        if (!seen || k > best) { best = k; bestE = e; at = $1 ", " $2; g = $9; r = $10; seen = 1 }
        if (bad(e)) {
          ++above
          if ($9 + 0 == 0 && $10 + 0 < 1e-30) ++under
          if (above == 1 || $1 + 0 < h0) h0 = $1 + 0
          if (above == 1 || $1 + 0 > h1) h1 = $1 + 0
          if (above == 1 || $2 + 0 < d0) d0 = $2 + 0
          if (above == 1 || $2 + 0 > d1) d1 = $2 + 0
        }
      }
      END {
        hr = above ? (h0 == h1 ? h0 : h0 "-" h1) : "-"; dr = above ? (d0 == d1 ? d0 : d0 "-" d1) : "-"
        printf "| `%s` | %s | %.3g | %s | %.6g | %.6g | %d | %d | %s | %s | [svg](errmap/%s.svg) |\n", fn, p, bestE == "inf" || bestE == "nan" ? bestE : bestE + 0, at, g, r, above, under, hr, dr, stem
      }' "$csv" >> "$TABLE"
    cp "$csv" "$MAPS/"
  done
  for f in "$TMP"/run/*.png "$TMP"/run/*.svg; do cp "$f" "$MAPS/"; done
}

S=shininess=1,100,10000
map shadekit/lambert.glsl sk_lambert
map shadekit/toon.glsl sk_toon
map shadekit/phong.glsl sk_phong --param "$S"
map shadekit/phong.glsl sk_phong_normalized --param "$S"
map shadekit/blinn_phong.glsl sk_blinn_phong --param "$S"
map shadekit/blinn_phong.glsl sk_blinn_phong_normalized --param "$S"
map shadekit/blinn_phong.glsl sk_blinn_phong_normalized_approx --param shininess=1,10000
map shadekit/oren_nayar.glsl sk_oren_nayar --param roughness=0.3,1
map shadekit/oren_nayar.glsl sk_oren_nayar_paper --param roughness=0.3,1
map shadekit/oren_nayar.glsl sk_oren_nayar_qualitative --param roughness=0.3,1
map shadekit/oren_nayar.glsl sk_oren_nayar_fast --reference sk_oren_nayar --param roughness=0.3,1
map shadekit/ashikhmin_shirley.glsl sk_ashikhmin_shirley_diffuse --param F0=0.04,0.5
# The lecture's (nu, nv) pairs: (100, 100), (100, 5000) and (5000, 10).
map shadekit/ashikhmin_shirley.glsl sk_ashikhmin_shirley_specular --param nu=100 --param nv=100,5000 --param F0=0.04
map shadekit/ashikhmin_shirley.glsl sk_ashikhmin_shirley_specular --param nu=5000 --param nv=10 --param F0=0.04
# At phi_h = 0 the half vector stays in the plane of N and t2 (t1 = +y here), so the slice sees
# nv only; phi_h = 90 turns it into the plane of t1, where nu acts.
map shadekit/ashikhmin_shirley.glsl sk_ashikhmin_shirley_specular --param nu=100 --param nv=5000 --param F0=0.04 --phi-h 90
map shadekit/ward.glsl sk_ward --param roughness=0.1,0.3,0.6
map shadekit/ward.glsl sk_ward_fast --reference sk_ward --param roughness=0.1,0.3,0.6
map shadekit/ward.glsl sk_ward_normalized --param roughness=0.1,0.3,0.6
map shadekit/cook_torrance.glsl sk_cook_torrance --param roughness=0.1,0.3,0.7 --param F0=0.04
map shadekit/cook_torrance.glsl sk_cook_torrance_walter --param roughness=0.1,0.3,0.7 --param F0=0.04

# Replace the committed figures only now that every map is made.
rm -f "$OUT"/*.png "$OUT"/*.svg
mkdir -p "$OUT"
cp "$MAPS"/*.png "$MAPS"/*.svg "$OUT/"
if [ -n "$KEEP" ]; then mkdir -p "$KEEP"; cp "$MAPS"/*.csv "$KEEP/"; fi

# splice FILE NAME: replaces the lines between <!-- BEGIN NAME --> and <!-- END NAME --> in $DOC.
splice() {
  awk -v file="$1" -v name="$2" '
    $0 == "<!-- BEGIN " name " -->" { print; while ((getline line < file) > 0) print line; skip = 1; next }
    $0 == "<!-- END " name " -->" { skip = 0 }
    !skip { print }' "$DOC" > "$TMP/doc.md"
  cp "$TMP/doc.md" "$DOC"
}
splice "$TABLE" errmap-max
splice "$CMDS" errmap-commands
echo "make_errmap_figures: wrote $OUT/*.png, $OUT/*.svg and the tables of $DOC"
