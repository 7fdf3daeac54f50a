#!/usr/bin/env bash
# Writes docs/albedo/<function>.svg and .csv (`shadekit albedo` on OSMesa/llvmpipe, theta_v
# 0..89 degrees in 1-degree steps, the default --nodes 128) and regenerates the generated tables of
# docs/albedo.md: the largest albedo per function and parameter, and (unless --no-check) the
# check of the stated error against the double reference (--reference; a few minutes of CPU).
# Run from anywhere:
#   tests/albedo/make_albedo_figures.sh [--no-check] [path/to/shadekit]   (default: build/tools/cli/shadekit)
set -euo pipefail
cd "$(dirname "$0")/../.."
CHECK=1
if [ "${1:-}" = "--no-check" ]; then CHECK=0; shift; fi
SK="${1:-build/tools/cli/shadekit}"
[ -x "$SK" ] || { echo "make_albedo_figures: no shadekit at $SK (build it, or pass its path)" >&2; exit 2; }
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-/tmp/shadekit-albedo-cache}"
OUT=docs/albedo
DOC=docs/albedo.md
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
MAX="$TMP/max.md"
CHK="$TMP/check.md"
SV=1,10,100,1000,10000
S="shininess=$SV"
R="roughness=0.01,0.05,0.1,0.3,0.6,1"

echo "| function | parameters | largest albedo | at theta_v | its stated error | albedo at theta_v = 0 | at 89 |" > "$MAX"
echo "|---|---|---|---|---|---|---|" >> "$MAX"

# fig MODULE FUNCTION ARGS...: docs/albedo/FUNCTION.{svg,csv}, and its rows of the table.
fig() {
  local module="$1" fn="$2"
  shift 2
  "$SK" albedo -I glsl --module "$module" --function "$fn" --theta-v 0:89:90 "$@" \
    --csv "$OUT/$fn.csv" --svg "$OUT/$fn.svg" > /dev/null
  echo "- [\`$fn.svg\`](albedo/$fn.svg): \`shadekit albedo --module $module --function $fn --theta-v 0:89:90${*:+ $*}\`" >> "$TMP/cmds.md"
  awk -F, '
    /^#/ { next }
    !header { for (i = 1; i <= NF; ++i) name[i] = $i; ntheta = 0; header = 1
              for (i = 1; i <= NF; ++i) if ($i == "theta_v") tcol = i; next }
    {
      key = ""
      for (i = 2; i < tcol; ++i) key = key (i > 2 ? ", " : "") name[i] " = " $i
      if (!(key in best)) { order[++n] = key; best[key] = -1 }
      a = $(tcol + 1) + 0
      if ($(tcol + 1) == "nan") a = -1
      if (a > best[key]) { best[key] = a; bests[key] = $(tcol + 1); at[key] = $tcol; err[key] = $(tcol + 2) }
      if ($tcol + 0 == 0) a0[key] = $(tcol + 1)
      if ($tcol + 0 == 89) a89[key] = $(tcol + 1)
      fn = $1
    }
    END {
      for (k = 1; k <= n; ++k) {
        key = order[k]
        printf "| `%s` | %s | %s | %s | %s | %s | %s |\n", fn, key == "" ? "-" : key, bests[key], at[key], err[key], a0[key], a89[key]
      }
    }' "$OUT/$fn.csv" >> "$MAX"
}

: > "$TMP/cmds.md"
# The lecture's forms (not normalized: Lambert's albedo is pi; sk_phong, sk_blinn_phong and the
# Ashikhmin-Shirley specular return f without the cosine N.L).
fig shadekit/lambert.glsl sk_lambert
fig shadekit/phong.glsl sk_phong --param "$S"
fig shadekit/blinn_phong.glsl sk_blinn_phong --param "$S"
fig shadekit/oren_nayar.glsl sk_oren_nayar --param roughness=0,0.1,0.3,0.6,1
fig shadekit/ward.glsl sk_ward --param "$R"
fig shadekit/cook_torrance.glsl sk_cook_torrance --param "$R" --param F0=1
fig shadekit/ashikhmin_shirley.glsl sk_ashikhmin_shirley_specular --param nu=10,100,1000,10000 --param nv=10,1000 --param F0=1
# The energy-normalized forms.
fig shadekit/phong.glsl sk_phong_normalized --param "shininess=0,$SV"
fig shadekit/blinn_phong.glsl sk_blinn_phong_normalized --param "shininess=0,$SV"
fig shadekit/blinn_phong.glsl sk_blinn_phong_normalized_approx --param "shininess=0,$SV"
fig shadekit/cook_torrance.glsl sk_cook_torrance_walter --param "$R" --param F0=1
fig shadekit/ward.glsl sk_ward_normalized --param "$R"

# check MODULE FUNCTION THETA ARGS...: one row of the check table (docs/albedo.md).
check() {
  local module="$1" fn="$2" theta="$3"
  shift 3
  "$SK" albedo -I glsl --module "$module" --function "$fn" --theta-v "$theta" --reference "$@" \
    --csv "$TMP/check.csv" > /dev/null
  awk -F, -v theta="$theta" '
    function abs(x) { return x < 0 ? -x : x }
    /^#/ { next }
    !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
    {
      fn = $1; ++n
      a = $(col["albedo"]); e = $(col["error"]); c = $(col["coarse"]); q = $(col["quadrature"])
      r = $(col["rounding"]); s = $(col["ref_same_rule"]); f = $(col["ref_finer_rule"])
      tot = abs(a - f); qa = abs(s - f); fl = abs(a - s); slack = 1e-9 * abs(f)  # 9 digits printed
      if (tot > e) ++over
      if (tot / e > wt) wt = tot / e
      if (qa > q + slack) ++qover
      if (qa > abs(a - c) + r + slack) ++two
      if (qa > maxq) maxq = qa
      if (fl / r > wf) wf = fl / r
      if (e > maxe) maxe = e
    }
    END {
      printf "| `%s` | %s | %d | %d | %.2g | %d | %d | %.2g | %.2g | %.2g |\n", fn, theta, n, over, wt, qover, two, maxq, wf, maxe
    }' "$TMP/check.csv" >> "$CHK"
}

if [ "$CHECK" = 1 ]; then
  {
    echo "| function | theta_v | cases | error exceeded | largest \\|albedo - finer\\| / error | quadrature estimate exceeded | \\|fine - coarse\\| + rounding alone exceeded | largest \\|same - finer\\| | largest \\|albedo - same\\| / rounding | largest error |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
  } > "$CHK"
  check shadekit/phong.glsl sk_phong_normalized 0:88:12 --param "shininess=0,$SV"
  check shadekit/blinn_phong.glsl sk_blinn_phong_normalized 0:88:12 --param "shininess=0,$SV"
  check shadekit/blinn_phong.glsl sk_blinn_phong_normalized_approx 0:88:12 --param "shininess=0,$SV"
  check shadekit/ward.glsl sk_ward_normalized 0:88:12 --param "$R"
  check shadekit/cook_torrance.glsl sk_cook_torrance_walter 0:88:12 --param "$R"
  check shadekit/cook_torrance.glsl sk_cook_torrance_walter 80:89:10 --param "$R"
  check shadekit/oren_nayar.glsl sk_oren_nayar 0:88:12 --param roughness=0,0.1,0.3,0.6,1
  check shadekit/lambert.glsl sk_lambert 0:89:10
fi

# splice FILE NAME: replaces the lines between <!-- BEGIN NAME --> and <!-- END NAME --> in $DOC.
splice() {
  awk -v file="$1" -v name="$2" '
    $0 == "<!-- BEGIN " name " -->" { print; while ((getline line < file) > 0) print line; skip = 1; next }
    $0 == "<!-- END " name " -->" { skip = 0 }
    !skip { print }' "$DOC" > "$TMP/doc.md"
  cp "$TMP/doc.md" "$DOC"
}
splice "$MAX" albedo-max
splice "$TMP/cmds.md" albedo-commands
[ "$CHECK" = 1 ] && splice "$CHK" albedo-check
echo "make_albedo_figures: wrote $OUT/*.svg, $OUT/*.csv and the tables of $DOC"
