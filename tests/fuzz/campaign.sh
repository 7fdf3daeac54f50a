#!/usr/bin/env bash
# Runs every fuzz target for SECONDS, all at once (one libFuzzer process per target, -jobs=1,
# each on its own copy of its corpus), and writes OUTDIR/summary.txt: per target the
# executions per second, edges covered (cov), features (ft), corpus size, total time and
# findings. Runs from the folder tests/fuzz/package.sh makes (build-fuzz/campaign: bin/, lib/,
# corpus/, dict/ and this script), on any x86-64 Linux with glibc: nothing else is needed.
#   campaign.sh SECONDS OUTDIR
# Environment: TARGETS="a b" runs only those; PARALLEL=N runs at most N at a time (default:
# all); KEEP_GOING=1 goes on after a finding (libFuzzer's -fork=1 -ignore_crashes=1 and the
# like, instead of -jobs=1, which stops a target at its first); EXTRA="-flag=..." is added to
# every libFuzzer command line; CORPUS_FROM=DIR starts each target from DIR/TARGET/corpus too.
# Exit status: 0 when no target found anything, 1 otherwise.
set -uo pipefail
SECONDS_EACH=${1:?usage: campaign.sh SECONDS OUTDIR}
OUTDIR=${2:?usage: campaign.sh SECONDS OUTDIR}
HERE=$(cd "$(dirname "$0")" && pwd)
for d in bin corpus dict; do
  [ -d "$HERE/$d" ] || { echo "campaign.sh: $HERE/$d is missing (run tests/fuzz/package.sh)" >&2; exit 2; }
done
export LD_LIBRARY_PATH="$HERE/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# Leaks are findings too; UBSan stops at the first report (the binaries are built so).
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
TARGETS=${TARGETS:-$(cd "$HERE/bin" && ls fuzz_* | sed 's/^fuzz_//')}
PARALLEL=${PARALLEL:-0}

max_len() {  # the input bound per target: a little above the largest real file of that kind
  case $1 in
    shader_test | obj) echo 65536 ;;
    resolve) echo 32768 ;;
    if_expr | render_config) echo 4096 ;;
    *) echo 16384 ;;
  esac
}

mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
run_target() {
  local t=$1 w="$OUTDIR/$1"
  rm -rf "$w"
  mkdir -p "$w/corpus" "$w/artifacts" "$w/tmp"
  cp "$HERE/corpus/$t"/* "$w/corpus/" 2>/dev/null
  # CORPUS_FROM=DIR: go on from an earlier run's corpus (DIR/TARGET/corpus), e.g. a campaign
  # split over two calls of a machine that limits one command's time.
  [ -n "${CORPUS_FROM:-}" ] && cp "$CORPUS_FROM/$t/corpus"/* "$w/corpus/" 2>/dev/null
  local start end
  start=$(date +%s)
  # The harnesses' files go to memory where the machine has it (fewer system-call costs).
  local tmp="$w/tmp"
  [ -d /dev/shm ] && [ -w /dev/shm ] && tmp=$(mktemp -d /dev/shm/skfuzz-"$t"-XXXXXX)
  # -jobs=1: one child, its output in $w/fuzz-0.log; -max_total_time ends it.
  local mode=(-jobs=1)
  [ "${KEEP_GOING:-0}" = 1 ] && mode=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  (cd "$w" && TMPDIR="$tmp" "$HERE/bin/fuzz_$t" "${mode[@]}" -max_total_time="$SECONDS_EACH" \
      -print_final_stats=1 -max_len="$(max_len "$t")" -timeout=25 -rss_limit_mb=2048 \
      -dict="$HERE/dict/$t.dict" -artifact_prefix="$w/artifacts/" ${EXTRA:-} corpus \
      > "$w/parent.log" 2>&1)
  end=$(date +%s)
  echo $((end - start)) > "$w/seconds"
  rm -rf "$w/tmp" "$tmp"
}

running=0
for t in $TARGETS; do
  [ -x "$HERE/bin/fuzz_$t" ] || { echo "campaign.sh: no target $t" >&2; exit 2; }
  run_target "$t" &
  running=$((running + 1))
  if [ "$PARALLEL" -gt 0 ] && [ "$running" -ge "$PARALLEL" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

stat_of() {  # log, stat name
  sed -n "s/^stat::$2: *//p" "$1" | tail -1
}
summary="$OUTDIR/summary.txt"
findings_total=0
{
  echo "# fuzz campaign: $SECONDS_EACH s per target, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, $(uname -m)"
  printf '%-14s %7s %11s %8s %7s %7s %7s %9s  %s\n' target time_s execs exec/s edges features corpus rss_mb findings
  for t in $TARGETS; do
    w="$OUTDIR/$t"
    log="$w/fuzz-0.log"
    [ -f "$log" ] || log="$w/parent.log"  # -fork=1 (KEEP_GOING): the parent's own lines
    last=$(grep -E '^#[0-9]+' "$log" | grep -E ' cov: ' | tail -1)
    cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
    execs=$(stat_of "$log" number_of_executed_units)
    eps=$(stat_of "$log" average_exec_per_sec)
    rss=$(stat_of "$log" peak_rss_mb)
    if [ -z "$execs" ]; then  # fork mode: "#N: cov: .. exec/s E .. time: Ts"
      execs=$(echo "$last" | sed -n 's/^#\([0-9]*\).*/\1/p')
      eps=$(echo "$last" | sed -n 's/.* exec\/s:\{0,1\} \([0-9]*\).*/\1/p')
    fi
    corpus=$(ls "$w/corpus" | wc -l)
    findings=$(ls "$w/artifacts" | grep -cE '^(crash|leak|timeout|oom)-')
    findings_total=$((findings_total + findings))
    what=$findings
    [ "$findings" -gt 0 ] && what="$findings: $(ls "$w/artifacts" | grep -E '^(crash|leak|timeout|oom)-' | tr '\n' ' ')"
    printf '%-14s %7s %11s %8s %7s %7s %7s %9s  %s\n' "$t" "$(cat "$w/seconds")" "${execs:-?}" "${eps:-?}" \
      "${cov:-?}" "${ft:-?}" "$corpus" "${rss:-?}" "$what"
  done
  echo "findings: $findings_total (inputs under OUTDIR/TARGET/artifacts; logs OUTDIR/TARGET/fuzz-0.log)"
} > "$summary"
cat "$summary"
[ "$findings_total" -eq 0 ]
