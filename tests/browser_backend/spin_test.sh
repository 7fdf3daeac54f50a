#!/usr/bin/env bash
# A shader that never terminates, in real Chromium: `shadekit eval --backend browser --timeout 5`
# gives up on it after 5 s with one message, exit 1 and no output file, and no process of
# that browser nor its profile folder is left (docs/browser-backend.md, "Tests").
#
#   spin_test.sh SHADEKIT
set -uo pipefail
shadekit=${1:?usage: spin_test.sh SHADEKIT}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-spin.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
export MESA_SHADER_CACHE_DIR=$tmp/mesa-cache
mkdir -p "$tmp/t"
printf 'x\n1\n' >"$tmp/in.csv"
start=$SECONDS
TMPDIR=$tmp/t timeout 120 "$shadekit" eval --backend browser --target 300es -I "$here" --module sk_probe/spin.glsl \
  --function sk_probe_spin --inputs "$tmp/in.csv" --out "$tmp/out.csv" --timeout 5 >"$tmp/log" 2>&1
status=$?
took=$((SECONDS - start))
why=""
[ "$status" = 1 ] || why="exit status $status, expected 1"
grep -qF "sk_probe_spin on 300es: no result after 5 s (a shader that never terminates?); the browser was killed" "$tmp/log" ||
  why="${why:+$why; }not the timeout message"
[ ! -e "$tmp/out.csv" ] || why="${why:+$why; }an output file was written"
[ "$took" -lt 60 ] || why="${why:+$why; }took $took s"
sleep 1  # the browser's own children see their parent gone and exit
left=0
for f in /proc/[0-9]*/cmdline; do  # (a grep over the list would find its own command line)
  tr '\0' ' ' <"$f" 2>/dev/null | grep -qF -- "$tmp/t/" && left=$((left + 1))
done
[ "$left" = 0 ] || why="${why:+$why; }$left browser process(es) left"
[ -z "$(ls -A "$tmp/t")" ] || why="${why:+$why; }left in TMPDIR: $(ls "$tmp/t" | tr '\n' ' ')"
if [ -z "$why" ]; then
  echo "PASS spin ($took s): $(tail -1 "$tmp/log")"
  echo "1 passed, 0 failed"
  exit 0
fi
echo "FAIL spin: $why"
sed 's/^/    /' "$tmp/log"
echo "0 passed, 1 failed"
exit 1
