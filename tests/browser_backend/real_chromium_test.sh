#!/usr/bin/env bash
# The browser backend in real Chromium, where its bounds and messages matter most
# (docs/browser-backend.md, "Tests"):
# - spin: a shader that never terminates (sk_probe/spin.glsl), `--timeout 5`: one message, exit
#   1, no output file, within 60 s, and no process of that browser nor its folder left;
# - loop: a loop bound by a parameter (sk_probe/loop.glsl), which WebGL 1 (ANGLE) rejects and
#   glslang and Mesa accept: the job fails with ANGLE's log, read back to the module's line.
#
#   real_chromium_test.sh SHADEKIT
. "$(dirname "$0")/test_lib.sh" chromium "$@"
printf 'x\n1\n' >"$tmp/in.csv"

# run NAME TARGET MODULE FUNCTION: shadekit eval in the browser, output in $tmp/log, status in $status.
run() {
  rm -f "$tmp/out.csv"
  start=$SECONDS
  TMPDIR=$tmp/t timeout 120 "$shadekit" eval --backend browser --target "$2" -I "$here" --module "$3" \
    --function "$4" --inputs "$tmp/in.csv" --out "$tmp/out.csv" --timeout 5 >"$tmp/log" 2>&1
  status=$?
  took=$((SECONDS - start))
}
# common WANT_TEXT: exit 1, WANT_TEXT in the output, no output file, no browser process or folder.
common() {
  local why=""
  [ "$status" = 1 ] || why="exit status $status, expected 1"
  grep -qF -- "$1" "$tmp/log" || why="${why:+$why; }no \"$1\" in the output"
  [ ! -e "$tmp/out.csv" ] || why="${why:+$why; }an output file was written"
  [ "$took" -lt 60 ] || why="${why:+$why; }took $took s"
  sleep 1  # the browser's own children see their parent gone and exit
  local left=0 f
  for f in /proc/[0-9]*/cmdline; do  # (a grep over the list would find its own command line)
    { tr '\0' ' ' <"$f"; } 2>/dev/null | grep -qF -- "$tmp/t/" && left=$((left + 1))  # (gone meanwhile: not left)
  done
  [ "$left" = 0 ] || why="${why:+$why; }$left browser process(es) left"
  [ -z "$(ls -A "$tmp/t")" ] || why="${why:+$why; }left in TMPDIR: $(ls "$tmp/t" | tr '\n' ' ')"
  echo "$why"
}

run spin 300es sk_probe/spin.glsl sk_probe_spin
verdict "spin ($took s)" "$(common "sk_probe_spin on 300es: no result after 5 s (a shader that never terminates?); the browser was killed")" "$tmp/log"

run loop 100es sk_probe/loop.glsl sk_probe_loop
why=$(common "Loop index cannot be compared with non-constant expression")
line=$(grep -n "for (float i" "$here/sk_probe/loop.glsl" | cut -d: -f1)
grep -q "sk_probe/loop.glsl:$line: error: 'i' : Loop index" "$tmp/log" ||
  why="${why:+$why; }ANGLE's error is not read back to sk_probe/loop.glsl:$line"
verdict "loop ($took s)" "$why" "$tmp/log"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
