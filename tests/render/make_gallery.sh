#!/usr/bin/env bash
# Writes docs/gallery/*.png and docs/gallery.md: every model of the package rendered by
# `shadekit render` (OSMesa/llvmpipe), the lecture's settings, the GLSL variants and three
# contact sheets. Run from anywhere:
#   tests/render/make_gallery.sh [path/to/shadekit]     (default: build/tools/cli/shadekit)
set -euo pipefail
cd "$(dirname "$0")/../.."
SK="${1:-build/tools/cli/shadekit}"
[ -x "$SK" ] || { echo "make_gallery: no shadekit at $SK (build it, or pass its path)" >&2; exit 2; }
SK="$(cd "$(dirname "$SK")" && pwd)/$(basename "$SK")"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-/tmp/shadekit-gallery-cache}"
OUT=docs/gallery
mkdir -p "$OUT"
rm -f "$OUT"/*.png
MD=$(mktemp)
trap 'rm -f "$MD"' EXIT
SIZE=192x192
# AS pictures: F0 = 0.1 instead of the notes' F0 = M_s (white light -> the coupled diffuse
# term would be 0 and the sphere black outside the highlight).

# pic NAME "CAPTION" ARGS...: one render with a caption; its command goes into the page.
pic() {
  local name="$1" caption="$2"
  shift 2
  "$SK" render --size "$SIZE" --label "$caption" -o "$OUT/$name.png" "$@"
  IMGS+=("![$caption](gallery/$name.png)")
  CMDS+=("- \`$name.png\`: \`shadekit render $*\`")
}
sheet() {
  local name="$1" title="$2" cell="$3"
  shift 3
  "$SK" render --size "$cell" --label "$title" -o "$OUT/$name.png" "$@"
  IMGS+=("![$title](gallery/$name.png)")
  CMDS+=("- \`$name.png\`: \`shadekit render --size $cell $*\`")
}
section() {
  if ((${#IMGS[@]})); then
    { echo; echo "${IMGS[*]}"; echo; printf '%s\n' "${CMDS[@]}"; } >> "$MD"
  fi
  IMGS=(); CMDS=()
  [ $# -gt 0 ] && { echo; echo "## $1"; [ $# -gt 1 ] && { echo; echo "$2"; }; } >> "$MD"
  return 0
}
IMGS=(); CMDS=()
U="--program uber"

section "Diffuse models" "Lambert, Oren-Nayar at the lecture's roughness 0.3 (flatter, brighter towards the rim than Lambert), toon's four bands."
pic lambert "lambert" --program lambert
pic oren_nayar_r0.3 "oren-nayar r 0.3" $U --uniform sk_diffuse_model=1 --uniform sk_specular_model=0 --uniform sk_roughness=0.3
pic oren_nayar_r1.0 "oren-nayar r 1" $U --uniform sk_diffuse_model=1 --uniform sk_specular_model=0 --uniform sk_roughness=1
pic toon "toon" --program toon

section "Specular models (Lambert diffuse)" "Phong and Blinn-Phong at shininess 32; Ward at roughness 0.3; Cook-Torrance at the lecture's roughness 0.3 and 0.7 with F0 = 0.1, then at 0.3 with the notes' F0 = M_s: under a white light F0 = 1, and the notes' distribution (no 1/pi) saturates the whole highlight."
pic phong "phong s 32" $U --uniform sk_specular_model=1
pic blinn_phong "blinn-phong s 32" $U --uniform sk_specular_model=2
pic ward_r0.3 "ward r 0.3" $U --uniform sk_specular_model=4 --uniform sk_roughness=0.3
pic cook_torrance_r0.3 "cook-torrance r 0.3" $U --uniform sk_specular_model=5 --uniform sk_roughness=0.3 --uniform sk_F0=0.1
pic cook_torrance_r0.7 "cook-torrance r 0.7" $U --uniform sk_specular_model=5 --uniform sk_roughness=0.7 --uniform sk_F0=0.1
pic cook_torrance_r0.3_notes "cook-torrance r 0.3 F0=Ms" $U --uniform sk_specular_model=5 --uniform sk_roughness=0.3

section "Ashikhmin-Shirley, the lecture's exponents" "Diffuse and specular both Ashikhmin-Shirley, F0 = 0.1. (nu, nv) = (100, 100) is isotropic; (100, 5000) stretches the highlight across the tangent t1 = N x (1,0,0); (5000, 10) the other way. Last: (100, 5000) on a torus."
for nn in "100 100" "100 5000" "5000 10"; do
  set -- $nn
  pic "ashikhmin_shirley_${1}_${2}" "AS nu $1 nv $2" $U --uniform sk_diffuse_model=2 --uniform sk_specular_model=3 \
    --uniform sk_nu="$1" --uniform sk_nv="$2" --uniform sk_F0=0.1
done
pic ashikhmin_shirley_torus "AS 100 x 5000 torus" $U --mesh torus --uniform sk_diffuse_model=2 --uniform sk_specular_model=3 \
  --uniform sk_nu=100 --uniform sk_nv=5000 --uniform sk_F0=0.1

section "Gouraud against per-pixel lighting on a coarse sphere (12 x 6)" "The Gouraud program evaluates Lambert + Blinn-Phong per vertex (what the fixed pipeline does): the highlight is lost between the vertices and the facets show. The uber-program lights every pixel."
pic gouraud_coarse "gouraud (per vertex)" --program gouraud --mesh sphere:12x6
pic blinn_phong_coarse "blinn-phong per pixel" $U --mesh sphere:12x6 --uniform sk_specular_model=2
pic phong_coarse "phong per pixel" $U --mesh sphere:12x6 --uniform sk_specular_model=1

section "GLSL variants" "One source, one picture per generated variant (uber, Oren-Nayar + Cook-Torrance r 0.3): legacy 1.20 lit through the fixed-function state, core 3.30 and 4.50 through the mirrored sk_ uniforms, and the specialized program (models fixed by -D)."
for t in 120 330 450; do
  pic "variant_$t" "uber $t" $U --target "$t" --uniform sk_diffuse_model=1 --uniform sk_specular_model=5
done
pic variant_specialized "specialized 450" --program uber-oren-nayar-cook-torrance --target 450

section "Contact sheets"
sheet sheet_cook_torrance "cook-torrance roughness (F0 0.1)" 128x128 $U --uniform sk_specular_model=5 --uniform sk_F0=0.1 --sheet roughness=0:1:6
sheet sheet_blinn_phong "blinn-phong shininess" 128x128 $U --uniform sk_specular_model=2 --sheet shininess=1:512:6:log
sheet sheet_ashikhmin_shirley "ashikhmin-shirley nu (columns) x nv (rows)" 96x96 $U --uniform sk_diffuse_model=2 \
  --uniform sk_specular_model=3 --uniform sk_F0=0.1 --sheet nu=10:10000:4:log,nv=10:10000:4:log
section

{
  echo "# Gallery"
  echo
  echo "Every shading model of the package rendered by \`shadekit render\` on Mesa llvmpipe (OSMesa),"
  echo "192 x 192, 4x multisampling, target 4.50 unless the caption says otherwise. Default scene: a"
  echo "white directional light from the upper right (eye-space direction (0.5, 0.7, 1)), light ambient"
  echo "0.05, material diffuse (0.8, 0.45, 0.3), specular 0.6, ambient 0.2, shininess 32; uniforms the"
  echo "command does not set keep the render defaults (docs/render.md). Regenerate with"
  echo "\`tests/render/make_gallery.sh [path/to/shadekit]\`; each picture's command is listed under it."
  echo
  echo "The same models in a browser, in WebGL 1 and 2 with sliders: [the web viewer](web-viewer.md) ([screenshot](web-viewer.png))."
  cat "$MD"
} > docs/gallery.md
du -ch "$OUT"/*.png | tail -1
