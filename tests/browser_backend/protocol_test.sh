#!/usr/bin/env bash
# The browser backend against a browser that misbehaves (fake_chromium.py, no Chromium needed):
# every failure is one message naming the job, a non-zero exit, no output file, and no
# browser process or profile folder left behind; a job that hangs costs its timeout, and the
# jobs after it run in a fresh browser. See docs/browser-backend.md, "Tests".
#
#   protocol_test.sh SHADEKIT
. "$(dirname "$0")/test_lib.sh" protocol "$@"
printf 'x\n1\n2\n' >"$tmp/in.csv"

# check NAME WANT_STATUS WANT_TEXT MODE [shadekit args...]: runs shadekit with the fake browser
# in MODE, with its own TMPDIR; WANT_TEXT must appear in its output.
check() {
  local name=$1 want_status=$2 want_text=$3 mode=$4
  shift 4
  local pidfile=$tmp/pids.$name status start=$SECONDS
  : >"$pidfile"
  rm -rf "$tmp/t"/* "$tmp/out.csv"
  FAKE_CHROMIUM_MODE=$mode FAKE_CHROMIUM_PIDFILE=$pidfile SHADEKIT_CHROMIUM=${FAKE:-$here/fake_chromium.py} \
    TMPDIR=$tmp/t timeout 60 "$shadekit" "$@" >"$tmp/log" 2>&1
  status=$?
  local why=""
  [ "$status" = "$want_status" ] || why="exit status $status, expected $want_status"
  [ -z "$want_text" ] || grep -qF -- "$want_text" "$tmp/log" || why="${why:+$why; }no \"$want_text\" in the output"
  [ "$want_status" = 0 ] || [ ! -e "$tmp/out.csv" ] || why="${why:+$why; }an output file was written"
  local p
  for p in $(cat "$pidfile"); do
    alive "$p" && why="${why:+$why; }the fake browser (pid $p) is still running"
  done
  [ -z "$(ls -A "$tmp/t")" ] || why="${why:+$why; }left in TMPDIR: $(ls "$tmp/t" | tr '\n' ' ')"
  verdict "$name ($((SECONDS - start)) s)" "$why" "$tmp/log"
}

eval_args=(eval --backend browser --target 300es -I "$here" --module sk_probe/half.glsl --function sk_probe_half
           --inputs "$tmp/in.csv" --out "$tmp/out.csv" --timeout 3)
check ok 0 "" ok "${eval_args[@]}"
if [ -e "$tmp/out.csv" ] && [ "$(tail -n +2 "$tmp/out.csv" | tr '\n' ' ')" != "0.5 0.5 " ]; then
  echo "FAIL ok: out.csv holds $(tr '\n' ' ' <"$tmp/out.csv")"
  failed=$((failed + 1))
fi
check webgl_warning 1 "the page reported WebGL: INVALID_OPERATION" warn "${eval_args[@]}"
check console_error 1 "the page reported console error: something broke" console "${eval_args[@]}"
check page_throws 1 "the page threw: TypeError: sk_run is not a function" throw "${eval_args[@]}"
check short_readback 1 "the page's readback is not 8 floats" short "${eval_args[@]}"
check browser_crash 1 "the browser closed its DevTools socket" crash "${eval_args[@]}"
check job_hangs 1 "no result after 3 s (a shader that never terminates?); the browser was killed" hang "${eval_args[@]}"
check no_webgl 2 "no GL context (Chromium WebGL 2): this browser gives no WebGL 2 context" nowebgl "${eval_args[@]}"
check mute_browser 2 "did not start as a DevTools client: no reply from the browser after 3 s" mute "${eval_args[@]}"
FAKE=/nonexistent/chromium check no_browser 2 "--backend browser: SHADEKIT_CHROMIUM=/nonexistent/chromium is not an executable" ok "${eval_args[@]}"
desktop_args=("${eval_args[@]}")
desktop_args[4]=450
check desktop_target 2 "the browser backend runs GLSL ES targets only" ok "${desktop_args[@]}"
# piglit files are not run in the browser: a skip each, with why.
printf '[require]\nGLSL >= 1.10\n\n[test]\nclear\n' >"$tmp/x.shader_test"
check piglit_skipped 0 "piglit .shader_test files run on --backend osmesa or egl, not in the browser" ok \
  test --backend browser "$tmp/x.shader_test"
# A hung job, then the next one in a fresh browser: FAIL first, PASS second, two fakes started.
check hang_then_next 1 ":: second [300es]" hang1 \
  test --backend browser --timeout 3 -I "$here" "$here/half.toml"
grep -q "^FAIL .*:: first \[300es\]" "$tmp/log" && grep -q "^PASS .*:: second \[300es\]" "$tmp/log" && [ "$(wc -l <"$tmp/pids.hang_then_next")" = 2 ] ||
  { echo "FAIL hang_then_next: expected the first test to fail and a second browser"; failed=$((failed + 1)); }
# A run killed by SIGKILL: its browser dies with it (PR_SET_PDEATHSIG), its profile folder stays
# (nothing of shadekit runs after SIGKILL) until the next run removes it as a leftover.
rm -rf "$tmp/t"/*
: >"$tmp/pids.killed"
FAKE_CHROMIUM_MODE=hang FAKE_CHROMIUM_PIDFILE=$tmp/pids.killed SHADEKIT_CHROMIUM=$here/fake_chromium.py TMPDIR=$tmp/t \
  "$shadekit" "${eval_args[@]}" >/dev/null 2>&1 &
victim=$!
for _ in $(seq 100); do [ -s "$tmp/pids.killed" ] && break; sleep 0.05; done
sleep 0.3
kill -KILL "$victim"
wait "$victim" 2>/dev/null
sleep 0.5
why=""
for p in $(cat "$tmp/pids.killed"); do alive "$p" && why="the fake browser (pid $p) outlived its killed parent"; done
left=("$tmp"/t/shadekit-browser.*)
[ -d "${left[0]}" ] || why="${why:+$why; }no profile folder left by the killed run (the test needs one)"
[ -d "${left[0]}" ] && touch -d '2 minutes ago' "${left[0]}"
FAKE_CHROMIUM_MODE=ok SHADEKIT_CHROMIUM=$here/fake_chromium.py TMPDIR=$tmp/t "$shadekit" "${eval_args[@]}" >/dev/null 2>&1 ||
  why="${why:+$why; }the next run failed"
[ -z "$(ls -A "$tmp/t")" ] || why="${why:+$why; }left in TMPDIR after the next run: $(ls "$tmp/t" | tr '\n' ' ')"
verdict killed_run_leftover_removed "$why"
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
