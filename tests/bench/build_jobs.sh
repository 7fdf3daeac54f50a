#!/bin/bash
# shadekit build -j 1 against -j N on the bundled package: the outputs must be byte-identical,
# then hyperfine times both, with and without Mesa. Not part of ctest (the numbers depend on
# the machine and its load); run by hand from anywhere:
#
#   tests/bench/build_jobs.sh [BUILD_DIR] [N] [RUNS]   (defaults: build, the core count, 20)
#
# Prints the load first and a calibration (one CPU-bound process alone, then two at once): on
# a shared or overcommitted machine two processes may not get two cores, and then no -j N can
# halve the time. Needs hyperfine (apt-get install hyperfine).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
n=${2:-$(nproc)}
runs=${3:-20}
bin=$build/tools/cli/shadekit
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export MESA_SHADER_CACHE_DIR=$tmp/mesa-cache
cd "$root"

echo "load: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
spin() { python3 -c 'import time
t=time.perf_counter(); x=0
for i in range(3000000): x+=i
print(round((time.perf_counter()-t)*1000))'; }
echo "calibration: one process alone $(spin) ms; two at once $( (spin & spin; wait) | tr '\n' ' ')ms"

for flags in "" "--no-mesa"; do
  "$bin" build --manifest manifest.toml --out "$tmp/j1" -j 1 $flags >"$tmp/j1.out" 2>"$tmp/j1.err"
  "$bin" build --manifest manifest.toml --out "$tmp/jn" -j "$n" $flags >"$tmp/jn.out" 2>"$tmp/jn.err"
  diff -r "$tmp/j1" "$tmp/jn" >/dev/null || { echo "outputs differ between -j 1 and -j $n ($flags)"; exit 1; }
  cmp -s "$tmp/j1.err" "$tmp/jn.err" || { echo "diagnostics differ between -j 1 and -j $n ($flags)"; exit 1; }
  echo "identical outputs at -j 1 and -j $n ${flags:-(with Mesa)}: $(find "$tmp/j1" -type f | wc -l) files"
done

hyperfine -N -w 3 -r "$runs" --export-json "$tmp/h.json" \
  "$bin build --manifest manifest.toml --out $tmp/a -j 1" \
  "$bin build --manifest manifest.toml --out $tmp/b -j $n" \
  "$bin build --manifest manifest.toml --out $tmp/c -j 1 --no-mesa" \
  "$bin build --manifest manifest.toml --out $tmp/d -j $n --no-mesa" >/dev/null
python3 - "$tmp/h.json" <<'EOF'
import json, statistics, sys
r = json.load(open(sys.argv[1]))["results"]
for x in r:
    t = x["times"]
    print(f'{min(t)*1000:7.1f} ms min {statistics.median(t)*1000:7.1f} ms median  {x["command"].split("/shadekit ")[1]}')
for a, b in ((0, 1), (2, 3)):
    print(f'-j N / -j 1: min {min(r[b]["times"])/min(r[a]["times"]):.2f}, '
          f'median {statistics.median(r[b]["times"])/statistics.median(r[a]["times"]):.2f}'
          f'{" (--no-mesa)" if a else ""}')
EOF
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
