#!/usr/bin/env bash
# `shadekit albedo` input handling: bad input is one message and exit 2; a missing GL context
# is a clear message and exit 2; the CSV and SVG are byte-identical across runs.
# Usage: cli_test.sh path/to/shadekit [work folder]   (run from the package root)
set -uo pipefail
SK="${1:?usage: cli_test.sh path/to/shadekit [work folder]}"
WORK="${2:-$(mktemp -d)}"
mkdir -p "$WORK"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$WORK/mesa-cache}"
passed=0
failed=0
pass() { echo "PASS $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }

# expect_input_error NAME PATTERN ARGS...: exit 2, one line on stderr matching PATTERN.
expect_input_error() {
  local name="$1" pattern="$2"
  shift 2
  "$SK" albedo -I glsl "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$? lines
  lines=$(wc -l <"$WORK/err.txt")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$pattern" "$WORK/err.txt"; then
    pass "$name"
  else
    fail "$name: exit $rc, $lines stderr lines (want 2, 1 matching '$pattern'):"
    sed 's/^/    /' "$WORK/err.txt"
  fi
}

P=(--module shadekit/phong.glsl --function sk_phong_normalized)
expect_input_error "unknown function" "no function 'sk_nope'" --module shadekit/phong.glsl --function sk_nope --param shininess=1
expect_input_error "missing parameter" "needs --param shininess" "${P[@]}"
expect_input_error "unknown parameter" "no float parameter 'roughness'" "${P[@]}" --param shininess=1 --param roughness=1
expect_input_error "parameter twice" "given twice" "${P[@]}" --param shininess=1 --param shininess=2
expect_input_error "bad value" "'x' is not a finite number" "${P[@]}" --param shininess=1,x
expect_input_error "empty value" "'' is not a finite number" "${P[@]}" --param shininess=
expect_input_error "theta_v 90" "need 0 <= FROM <= TO < 90" "${P[@]}" --param shininess=1 --theta-v 0:90:10
expect_input_error "theta_v reversed" "need 0 <= FROM <= TO < 90" "${P[@]}" --param shininess=1 --theta-v 50:10:5
expect_input_error "theta_v negative" "need 0 <= FROM <= TO < 90" "${P[@]}" --param shininess=1 --theta-v -5:10:5
expect_input_error "theta_v shape" "expected FROM:TO:STEPS" "${P[@]}" --param shininess=1 --theta-v 0:10
expect_input_error "theta_v steps" "STEPS must be an integer" "${P[@]}" --param shininess=1 --theta-v 0:10:2.5
expect_input_error "nodes" "--nodes 2: expected an even number in 8..512" "${P[@]}" --param shininess=1 --nodes 2
expect_input_error "odd nodes" "--nodes 33: expected an even" "${P[@]}" --param shininess=1 --nodes 33
expect_input_error "vec3 parameter" "parameter X is a vec3" --module shadekit/ward.glsl --function sk_ward_anisotropic
expect_input_error "no N, L" "needs vec3 parameters named N and L" --module shadekit/fresnel.glsl --function sk_schlick
expect_input_error "no module" "shadekit/nope.glsl" --module shadekit/nope.glsl --function sk_x

# No GL context: an EGL device that does not exist.
"$SK" albedo -I glsl --module shadekit/lambert.glsl --function sk_lambert --theta-v 0:0:1 --nodes 8 \
  --backend egl --device 999 >"$WORK/out.txt" 2>"$WORK/err.txt"
rc=$?
if [ "$rc" -eq 2 ] && grep -q "no GL context" "$WORK/err.txt"; then pass "no GL context"; else
  fail "no GL context: exit $rc"; sed 's/^/    /' "$WORK/err.txt"; fi

# expect_run_error NAME PATTERN ARGS...: exit 1 with PATTERN on stderr (a failure at run time).
expect_run_error() {
  local name="$1" pattern="$2"
  shift 2
  "$SK" albedo -I glsl -I tests/albedo/fixtures "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$?
  if [ "$rc" -eq 1 ] && grep -q -- "$pattern" "$WORK/err.txt"; then pass "$name"; else
    fail "$name: exit $rc (want 1 and '$pattern'):"; sed 's/^/    /' "$WORK/err.txt"; fi
}
F=(--module albedo_fixture.glsl --param k=1 --theta-v 0:10:2 --nodes 8)
expect_run_error "inf" "NaN or Inf at some node; albedo nan" "${F[@]}" --function sk_fixture_inf
grep -q '^sk_fixture_inf,1,0,nan,nan$' "$WORK/out.txt" && pass "inf: nan in the csv" || fail "inf: nan in the csv"
# A loop that never ends: llvmpipe cuts it short (caught by the node count), another driver
# runs until the watchdog kills the draw; either way exit 1 and a message naming the draw.
expect_run_error "endless loop" "albedo of sk_fixture_spin on 450" "${F[@]}" --function sk_fixture_spin --timeout 5
expect_run_error "watchdog" "the job was killed" "${P[@]}" --param shininess=1,2,3,4,5,6,7,8 --theta-v 0:80:40 --nodes 256 --timeout 0.2

# Byte-identical outputs; F0 defaults to 1; the SVG is a labelled plot.
for i in 1 2; do
  "$SK" albedo -I glsl --module shadekit/cook_torrance.glsl --function sk_cook_torrance_walter \
    --param roughness=0.1,0.5 --theta-v 0:80:5 --nodes 8 --csv "$WORK/run$i.csv" --svg "$WORK/run$i.svg" \
    >"$WORK/summary$i.txt" 2>&1 || fail "albedo run $i failed: $(cat "$WORK/summary$i.txt")"
done
if cmp -s "$WORK/run1.csv" "$WORK/run2.csv" && cmp -s "$WORK/run1.svg" "$WORK/run2.svg"; then pass "byte-identical"; else
  fail "byte-identical: the two runs differ"; fi
if grep -q '^function,roughness,F0,theta_v,albedo,error$' "$WORK/run1.csv" &&
   [ "$(grep -c '^sk_cook_torrance_walter,0.5,1,' "$WORK/run1.csv")" -eq 5 ]; then pass "csv columns, F0 = 1"; else
  fail "csv columns, F0 = 1:"; cat "$WORK/run1.csv"; fi
if grep -q '^<svg ' "$WORK/run1.svg" && grep -q 'theta_v (degrees)' "$WORK/run1.svg" &&
   grep -q 'albedo rho(theta_v)' "$WORK/run1.svg" && [ "$(grep -c '<polyline' "$WORK/run1.svg")" -eq 2 ]; then
  pass "svg plot"; else fail "svg plot"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
