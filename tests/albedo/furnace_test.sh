#!/usr/bin/env bash
# The white-furnace test (docs/albedo.md): `shadekit albedo` on the GPU backend (OSMesa,
# llvmpipe in CI) for the energy-normalized forms, theta_v 0..89 degrees in 1-degree steps,
# F0 = 1 (no Fresnel loss). Asserts, with the error each row states:
#   - albedo <= 1 + error everywhere (energy conservation) for sk_phong_normalized,
#     sk_blinn_phong_normalized, sk_cook_torrance_walter and sk_ward_normalized;
#   - albedo = 1 within the error at theta_v = 0 for sk_phong_normalized and
#     sk_blinn_phong_normalized (their normalization makes it exactly 1 there);
#   - sk_blinn_phong_normalized_approx ((s + 8)/(8 pi), known NOT energy conserving): at V = N
#     the GPU value equals ((s + 8)/(8 pi)) / k(s) = (s + 8)(2^(-s/2) + s) / ((s + 2)(s + 4))
#     within the error, for every s; its maximum over all cases lies at theta_v = 0, at the s
#     whose exact value is largest (s = 9 of those run: 1.07518), and exceeds 1 by more than
#     the error.
# Usage: furnace_test.sh path/to/shadekit [work folder]   (run from the package root)
# SHADEKIT_ALBEDO_ARGS adds options to every run (e.g. "--backend egl --device 0" for a GPU).
set -uo pipefail
SK="${1:?usage: furnace_test.sh path/to/shadekit [work folder]}"
WORK="${2:-$(mktemp -d)}"
mkdir -p "$WORK"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$WORK/mesa-cache}"
THETA=0:89:90
START=$(date +%s%N)
passed=0
failed=0

# run NAME MODULE FUNCTION --param ...: one CSV per function in $WORK.
run() {
  local name="$1" module="$2" fn="$3"
  shift 3
  local out
  # shellcheck disable=SC2086
  if ! out=$("$SK" albedo -I glsl --module "$module" --function "$fn" --theta-v "$THETA" "$@" ${SHADEKIT_ALBEDO_ARGS:-} \
             --csv "$WORK/$name.csv" 2>&1); then
    echo "$out"
    if grep -q "no GL context" <<<"$out"; then exit 2; fi
    echo "FAIL $fn: shadekit albedo failed"
    failed=$((failed + 1))
    return 1
  fi
  return 0
}

# check NAME MODE: awk over the CSV; prints one line per failing row and a tally line
# "checks N failed M" that the caller adds up.
check() {
  local name="$1" mode="$2"
  awk -F, -v mode="$mode" -v name="$name" '
    /^#/ { next }
    !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
    {
      fn = $1; tv = $(col["theta_v"]) + 0; a = $(col["albedo"]); e = $(col["error"])
      p = ("shininess" in col) ? $(col["shininess"]) : $(col["roughness"])
      where = sprintf("%s %s theta_v %s", fn, p, tv)
      if (a == "nan" || e == "nan") { bad(where ": albedo " a " error " e); next }
      a += 0; e += 0
      if (mode != "approx") {
        ok(a <= 1 + e, sprintf("%s: albedo %.9g > 1 + error %.3g", where, a, e))
        if (mode == "exact1" && tv == 0)
          ok(a - 1 <= e && 1 - a <= e, sprintf("%s: albedo %.9g != 1 within %.3g", where, a, e))
      } else {
        if (tv == 0) {
          s = p + 0
          x = (s + 8) * (exp(-s / 2 * log(2)) + s) / ((s + 2) * (s + 4))
          ok(a - x <= e && x - a <= e, sprintf("%s: albedo %.9g, exact %.9g, error %.3g", where, a, x, e))
          if (x > xmax) { xmax = x; xs = s }
        }
        if (a > amax) { amax = a; amax_e = e; amax_at = where; amax_s = p + 0; amax_tv = tv }
      }
    }
    function ok(cond, msg) { ++checks; if (!cond) { ++fails; print "  FAIL " msg } }
    function bad(msg) { ++checks; ++fails; print "  FAIL " msg }
    END {
      if (mode == "approx") {
        printf "  %s: max albedo %.9g at %s (error %.3g); exact max of those run %.9g at s = %s\n", name, amax, amax_at, amax_e, xmax, xs
        ok(amax_tv == 0 && amax_s == xs, sprintf("maximum at %s, expected theta_v 0, s %s", amax_at, xs))
        ok(amax - xmax <= amax_e && xmax - amax <= amax_e, sprintf("maximum %.9g != exact %.9g within %.3g", amax, xmax, amax_e))
        ok(amax > 1 + amax_e, sprintf("maximum %.9g is not above 1 + %.3g", amax, amax_e))
      }
      if (checks == 0) { ++checks; ++fails; print "  FAIL " name ": no rows" }
      printf "checks %d failed %d\n", checks, fails
    }' "$WORK/$name.csv"
}

tally() {
  local name="$1" mode="$2" line out
  out=$(check "$name" "$mode")
  line=$(tail -n 1 <<<"$out")
  sed '$d' <<<"$out"
  local n f
  read -r _ n _ f <<<"$line"
  if [ "$f" -eq 0 ]; then
    echo "PASS $name: $n checks"
    passed=$((passed + 1))
  else
    echo "FAIL $name: $f of $n checks"
    failed=$((failed + 1))
  fi
}

S=shininess=0,1,10,100,1000,10000
R=roughness=0.01,0.05,0.1,0.3,0.6,1
run phong_normalized shadekit/phong.glsl sk_phong_normalized --param "$S" && tally phong_normalized exact1
run blinn_phong_normalized shadekit/blinn_phong.glsl sk_blinn_phong_normalized --param "$S" &&
  tally blinn_phong_normalized exact1
run cook_torrance_walter shadekit/cook_torrance.glsl sk_cook_torrance_walter --param "$R" --param F0=1 &&
  tally cook_torrance_walter bound
run ward_normalized shadekit/ward.glsl sk_ward_normalized --param "$R" && tally ward_normalized bound
run blinn_phong_normalized_approx shadekit/blinn_phong.glsl sk_blinn_phong_normalized_approx \
  --param shininess=0,1,2,4,6,8,9,10,12,16,32,100,1000,10000 && tally blinn_phong_normalized_approx approx

MS=$((($(date +%s%N) - START) / 1000000))
printf 'furnace: %d.%03d s (CSVs in %s)\n' $((MS / 1000)) $((MS % 1000)) "$WORK"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
