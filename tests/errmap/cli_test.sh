#!/usr/bin/env bash
# `shadekit errmap` on the GPU backend: the E column of the CSV against the GPU and reference
# values beside it (recomputed), those values against their sources (`shadekit eval` on the
# CSV's own inputs; sk_lambert's exact value N.L), the horizon at phi_d = 0, byte-identical
# outputs across runs, and bad input: one message, exit 2, nothing written.
# Usage: cli_test.sh path/to/shadekit [work folder]   (run from the package root)
set -uo pipefail
SK="${1:?usage: cli_test.sh path/to/shadekit [work folder]}"
WORK="${2:-$(mktemp -d)}"
rm -rf "$WORK"
mkdir -p "$WORK"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$WORK/mesa-cache}"
passed=0
failed=0
pass() { echo "PASS $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }

# expect_input_error NAME PATTERN ARGS...: exit 2, one line on stderr matching PATTERN, no output folder.
expect_input_error() {
  local name="$1" pattern="$2"
  shift 2
  "$SK" errmap -I glsl --out "$WORK/bad" "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$? lines
  lines=$(wc -l <"$WORK/err.txt")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -q -- "$pattern" "$WORK/err.txt" && [ ! -e "$WORK/bad" ]; then
    pass "$name"
  else
    fail "$name: exit $rc, $lines stderr lines (want 2, 1 matching '$pattern', no $WORK/bad):"
    sed 's/^/    /' "$WORK/err.txt"
  fi
}

CT=(--module shadekit/cook_torrance.glsl --function sk_cook_torrance)
expect_input_error "unknown function" "no function 'sk_nope'" --module shadekit/ward.glsl --function sk_nope
expect_input_error "no module" "shadekit/nope.glsl" --module shadekit/nope.glsl --function sk_x
expect_input_error "no N, L" "needs vec3 parameters named N and L" --module shadekit/fresnel.glsl --function sk_schlick --param F0=1
expect_input_error "vec3 parameter" "parameter X is a vec3" --module shadekit/ward.glsl --function sk_ward_anisotropic
expect_input_error "missing parameter" "needs --param F0" "${CT[@]}" --param roughness=0.3
expect_input_error "unknown parameter" "no float parameter 'shininess'" "${CT[@]}" --param roughness=0.3 --param F0=1 --param shininess=2
expect_input_error "parameter twice" "given twice" "${CT[@]}" --param roughness=0.3 --param roughness=0.4 --param F0=1
expect_input_error "value twice" "the value 0.3 is listed twice" "${CT[@]}" --param roughness=0.3,0.3 --param F0=1
expect_input_error "bad value" "'x' is not a finite number" "${CT[@]}" --param roughness=0.3,x --param F0=1
expect_input_error "empty value" "'' is not a finite number" "${CT[@]}" --param roughness= --param F0=1
expect_input_error "no '='" "expected NAME=V1,V2" "${CT[@]}" --param roughness --param F0=1
expect_input_error "size" "--size 1: expected 2..360" "${CT[@]}" --param roughness=0.3 --param F0=1 --size 1
expect_input_error "phi_d" "--phi-d 400: expected 0..360" "${CT[@]}" --param roughness=0.3 --param F0=1 --phi-d 400
expect_input_error "phi_h" "--phi-h -1: expected 0..360" "${CT[@]}" --param roughness=0.3 --param F0=1 --phi-h -1
expect_input_error "no reference" "no built-in reference for sk_ward_fast.*--reference" \
  --module shadekit/ward.glsl --function sk_ward_fast --param roughness=0.3
expect_input_error "reference misfit" "has parameter 'shininess'" \
  --module shadekit/ward.glsl --function sk_ward_fast --param roughness=0.3 --reference sk_phong
"$SK" errmap -I glsl --out "$WORK/bad" --module shadekit/lambert.glsl --function sk_lambert --size 4 \
  --backend egl --device 999 >"$WORK/out.txt" 2>"$WORK/err.txt"
rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <"$WORK/err.txt")" -eq 1 ] && grep -q "no GL context" "$WORK/err.txt" && [ ! -e "$WORK/bad" ]; then
  pass "no GL context"; else fail "no GL context: exit $rc"; sed 's/^/    /' "$WORK/err.txt"; fi

# Two runs, byte-identical; four files per map, one summary line each.
ARGS=("${CT[@]}" --param roughness=0.1,0.5 --param F0=0.04 --size 18)
for i in 1 2; do
  "$SK" errmap -I glsl "${ARGS[@]}" --out "$WORK/run$i" >"$WORK/summary$i.txt" 2>"$WORK/err$i.txt" ||
    fail "run $i: $(cat "$WORK/err$i.txt")"
done
if diff -r "$WORK/run1" "$WORK/run2" >/dev/null && cmp -s "$WORK/summary1.txt" "$WORK/summary2.txt"; then
  pass "byte-identical"; else fail "byte-identical: the two runs differ"; fi
S1=sk_cook_torrance_roughness-0.1_F0-0.04
if [ "$(ls "$WORK/run1" | wc -l)" -eq 8 ] && [ -s "$WORK/run1/$S1.E.png" ] && [ -s "$WORK/run1/$S1.value.png" ] &&
   grep -q 'theta_h (degrees)' "$WORK/run1/$S1.svg" && grep -q 'data:image/png;base64,' "$WORK/run1/$S1.svg" &&
   [ "$(wc -l <"$WORK/summary1.txt")" -eq 2 ] && grep -q "^sk_cook_torrance roughness=0.1 F0=0.04: max E .* of 324 cells above 16$" "$WORK/summary1.txt"; then
  pass "files and summary"; else fail "files and summary:"; ls "$WORK/run1"; cat "$WORK/summary1.txt"; fi

# E recomputed from the CSV's gpu, reference and S (E = |gpu - reference| / S; 0 when equal).
check_e() {
  awk -F, '
    function abs(x) { return x < 0 ? -x : x }
    /^#/ || $1 == "theta_h" { next }
    { ++n
      want = ($9 == $10) ? 0 : abs($9 - $10) / $11
      if (abs($12 - want) > 1e-5 * want + 1e-300) { ++bad; if (bad < 4) print "  row " NR ": E " $12 " recomputed " want }
    }
    END { if (n == 0 || bad) { print "  " n " rows, " bad + 0 " wrong"; exit 1 } }' "$1"
}
if check_e "$WORK/run1/$S1.csv" && check_e "$WORK/run1/sk_cook_torrance_roughness-0.5_F0-0.04.csv"; then
  pass "E recomputed"; else fail "E recomputed"; fi

# The gpu column is the function on the CSV's own inputs: `shadekit eval` gives the same floats
# (printed to 9 digits there).
awk -F, 'BEGIN { print "N.x,N.y,N.z,L.x,L.y,L.z,V.x,V.y,V.z,roughness,F0" }
  /^#/ || $1 == "theta_h" { next } { print "0,0,1," $3 "," $4 "," $5 "," $6 "," $7 "," $8 ",0.1,0.04" }' \
  "$WORK/run1/$S1.csv" >"$WORK/replay.csv"
"$SK" eval -I glsl "${CT[@]}" --inputs "$WORK/replay.csv" --out "$WORK/replayed.csv" 2>"$WORK/err.txt" || fail "eval: $(cat "$WORK/err.txt")"
if paste -d, <(grep -v '^#' "$WORK/run1/$S1.csv" | tail -n +2 | cut -d, -f9) <(tail -n +2 "$WORK/replayed.csv") |
   awk -F, 'function abs(x) { return x < 0 ? -x : x }   # 17 digits against eval'"'"'s 9, the same float
     abs($1 - $2) > 1e-8 * abs($1) { ++bad } END { exit bad ? 1 : 0 }' && [ "$(tail -n +2 "$WORK/replayed.csv" | wc -l)" -eq 324 ]; then
  pass "gpu column replayed by shadekit eval"; else fail "gpu column replayed by shadekit eval"; fi

# sk_lambert at phi_d = 0: exactly the cells with theta_h + theta_d < 90 (L at theta_h + theta_d),
# the reference is N.L of the float input (normalized), and E follows.
"$SK" errmap -I glsl --module shadekit/lambert.glsl --function sk_lambert --size 9 --phi-d 0 --out "$WORK/lambert" \
  >"$WORK/summary.txt" 2>"$WORK/err.txt" || fail "lambert: $(cat "$WORK/err.txt")"
L="$WORK/lambert/sk_lambert_phi_d-0.csv"
if [ "$(grep -v '^#' "$L" | tail -n +2 | wc -l)" -eq 45 ] &&
   awk -F, 'function abs(x) { return x < 0 ? -x : x }
     /^#/ || $1 == "theta_h" { next }
     { nl = $5 / sqrt($3 * $3 + $4 * $4 + $5 * $5)  # the reference normalizes the float L
       if ($1 + $2 >= 90 || abs($10 - nl) > 5e-9 * nl || $4 != 0 || $7 != 0) ++bad }
     END { exit bad ? 1 : 0 }' "$L" && check_e "$L"; then
  pass "lambert: horizon at phi_d 0, reference N.L"; else fail "lambert: horizon at phi_d 0, reference N.L"; cat "$L"; fi

# A variant against the exact function's reference.
"$SK" errmap -I glsl --module shadekit/ward.glsl --function sk_ward_fast --reference sk_ward --param roughness=0.3 \
  --size 6 --out "$WORK/ward" >"$WORK/summary.txt" 2>"$WORK/err.txt"
if [ $? -eq 0 ] && grep -q '^sk_ward_fast roughness=0.3: max E' "$WORK/summary.txt" &&
   grep -q '(reference sk_ward)' "$WORK/ward/sk_ward_fast_roughness-0.3.csv" && grep -q 'against sk_ward' "$WORK/ward/sk_ward_fast_roughness-0.3.svg"; then
  pass "--reference"; else fail "--reference"; cat "$WORK/err.txt"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
