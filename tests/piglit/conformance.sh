#!/bin/sh
# Opt-in conformance check (not part of ctest): runs a seeded random sample of piglit's
# glsl-1.10/1.20/1.30 .shader_test files through piglit's own shader_runner and through our
# piglit_run, then prints the agreement rate on the files we did not skip, every
# disagreement, and the time per file of both runners.
#   tests/piglit/conformance.sh [BUILD_DIR] [SAMPLE_SIZE] [SEED]
set -eu
BUILD=${1:-build-pg}
N=${2:-500}
SEED=${3:-1234}
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-/tmp/mesa-pg}
RUN="$BUILD/tests/piglit/piglit_run"
[ -x "$RUN" ] || { echo "build piglit_run first: ninja -C $BUILD piglit_run" >&2; exit 2; }
if ! dpkg -s piglit >/dev/null 2>&1; then
  echo "installing piglit (about 2 GB)..." >&2
  apt-get install -y piglit >/dev/null
fi
SR=$(dpkg -L piglit | grep -E '/bin/shader_runner$' | head -1)
ROOT=$(dirname "$(dirname "$SR")")
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for v in 1.10 1.20 1.30; do
  for d in "$ROOT/tests/spec/glsl-$v" "$ROOT/generated_tests/spec/glsl-$v"; do
    [ -d "$d" ] && find "$d" -name '*.shader_test'
  done
done | sort > "$WORK/all"
python3 -c "import random,sys; l=open(sys.argv[1]).read().split(); random.seed(int(sys.argv[3])); \
print('\n'.join(sorted(random.sample(l, min(int(sys.argv[2]), len(l))))))" "$WORK/all" "$N" "$SEED" > "$WORK/sample"
echo "sample: $(wc -l < "$WORK/sample") of $(wc -l < "$WORK/all") files (seed $SEED)"

# piglit's shader_runner, one process per file.
t0=$(date +%s.%N)
while read -r f; do
  out=$(cd "$(dirname "$f")" && PIGLIT_PLATFORM=surfaceless_egl timeout 60 "$SR" "$f" -auto -fbo 2>&1 || true)
  v=$(printf '%s\n' "$out" | sed -n 's/^PIGLIT: {"result": "\([a-z]*\)".*/\1/p' | tail -1)
  [ -n "$v" ] || v=crash
  printf '%s %s\n' "$v" "$f"
done < "$WORK/sample" > "$WORK/piglit"
t1=$(date +%s.%N)
# Ours, all files in one isolated child.
xargs "$RUN" --timeout 20 < "$WORK/sample" > "$WORK/ours" || true
t2=$(date +%s.%N)

python3 - "$WORK/piglit" "$WORK/ours" "$t0" "$t1" "$t2" <<'PY'
import sys
piglit = {}
for line in open(sys.argv[1]):
    v, f = line.rstrip('\n').split(' ', 1)
    piglit[f] = v
ours = {}
for line in open(sys.argv[2]):
    parts = line.rstrip('\n').split(' ', 2)
    if len(parts) >= 2 and parts[0] in ('PASS', 'FAIL', 'SKIP'):
        ours[parts[1]] = (parts[0].lower(), parts[2] if len(parts) > 2 else '')
t0, t1, t2 = map(float, sys.argv[3:6])
n = len(piglit)
within = [f for f in piglit if f in ours and ours[f][0] != 'skip']
agree = [f for f in within if ours[f][0] == piglit[f]]
dis = [f for f in within if ours[f][0] != piglit[f]]
skipped = [f for f in piglit if f in ours and ours[f][0] == 'skip']
print(f"within our subset: {len(within)} files ({len(skipped)} skipped by us)")
if within:
    print(f"agreement: {len(agree)}/{len(within)} = {100.0 * len(agree) / len(within):.2f}%")
for f in dis:
    print(f"DISAGREE piglit={piglit[f]} ours={ours[f][0]} {f} :: {ours[f][1][:300]}")
print(f"shader_runner: {t1 - t0:.1f} s total, {1000 * (t1 - t0) / max(n, 1):.1f} ms/file")
print(f"piglit_run:    {t2 - t1:.1f} s total, {1000 * (t2 - t1) / max(n, 1):.1f} ms/file")
if t2 > t1:
    print(f"speedup: {(t1 - t0) / (t2 - t1):.1f}x")
PY
