#!/usr/bin/env bash
# Assembles what a fuzz run needs besides the binaries (docs/fuzzing.md), in OUT:
#   OUT/corpus/TARGET/   the committed seeds (tests/fuzz/seeds), the kept findings
#                        (tests/fuzz/regressions) and the repository's own files of that kind
#   OUT/dict/TARGET.dict the target's dictionary (tests/fuzz/dict, concatenated)
# and, for shader_test, PIGLIT_FILES of Debian's piglit .shader_test files (default 300; 0 for
# none), every Nth of the sorted list of those up to 16 KiB, so the choice is the same on
# every run. They are copied
# here, at fuzz time, and never committed.
#   tests/fuzz/prepare.sh OUT [PIGLIT_FILES]
set -euo pipefail
OUT=${1:?usage: prepare.sh OUT [PIGLIT_FILES]}
PIGLIT_FILES=${2:-300}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
TARGETS=$(sed -n 's/^X(\([a-z_]*\)).*/\1/p' "$HERE/targets.def")

rm -rf "$OUT/corpus" "$OUT/dict"
for t in $TARGETS; do
  mkdir -p "$OUT/corpus/$t"
  for kind in seeds regressions; do
    [ -d "$HERE/$kind/$t" ] || continue
    for f in "$HERE/$kind/$t"/*; do cp "$f" "$OUT/corpus/$t/$kind-$(basename "$f")"; done
  done
done
mkdir -p "$OUT/dict"

add() {  # target, files...: repository files as seeds, named after their paths
  local t=$1; shift
  local f
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$OUT/corpus/$t/repo-$(realpath --relative-to="$ROOT" "$f" | tr / _)"
  done
}

# resolve: each program and module of glsl/ with every file it includes, in the target's
# "//== NAME" form (names relative to glsl/, the folder the harness searches).
bundle() {  # entry (relative to glsl/) -> stdout
  local queue=("$1") seen=" " f inc dir cand
  while ((${#queue[@]})); do
    f=${queue[0]}
    queue=("${queue[@]:1}")
    case "$seen" in *" $f "*) continue ;; esac
    seen+="$f "
    printf '//== %s\n' "$f"
    cat "$ROOT/glsl/$f"
    dir=$(dirname "$f")
    while read -r inc; do
      for cand in "$dir/$inc" "$inc" "include/$inc"; do
        cand=$(realpath -m --relative-to="$ROOT/glsl" "$ROOT/glsl/$cand")
        if [ -f "$ROOT/glsl/$cand" ]; then queue+=("$cand"); break; fi
      done
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$ROOT/glsl/$f")
  done
}
(cd "$ROOT/glsl" && find . -type f \( -name '*.glsl' -o -name '*.vert' -o -name '*.frag' \) | sort) |
  while read -r f; do
    f=${f#./}
    bundle "$f" > "$OUT/corpus/resolve/repo-glsl-$(echo "$f" | tr / _)"
  done
for fixture in diamond deep; do
  d=$ROOT/tests/foundation/fixtures/$fixture
  [ -d "$d" ] || continue
  entry=$(cd "$d" && ls | grep -E '\.(frag|vert)$' | head -1)
  {
    printf '//== %s\n' "$entry"; cat "$d/$entry"
    for f in $(cd "$d" && ls | grep -v -x "$entry"); do printf '//== %s\n' "$f"; cat "$d/$f"; done
  } > "$OUT/corpus/resolve/repo-fixture-$fixture"
done

# if_expr: every #if, #elif and #define of glsl/, in file order.
grep -rhE '^[[:space:]]*#[[:space:]]*(if|elif|define|undef)' "$ROOT/glsl" > "$OUT/corpus/if_expr/repo-glsl-directives" || true

add manifest "$ROOT/manifest.toml"
sed 's|@GLSL@|glsl|g' "$ROOT/tests/cmake_package/fixture/manifest.toml" > "$OUT/corpus/manifest/repo-fixture-manifest.toml"
add scene "$ROOT"/docs/examples/*.toml
add function_test "$ROOT"/tests/functions/*.toml "$ROOT"/tests/runner/*.toml
add render_config "$ROOT"/tests/render/data/*config*.toml
add eval_csv "$ROOT"/tests/runner/*.csv "$ROOT"/docs/albedo/sk_lambert.csv "$ROOT"/docs/albedo/sk_ward.csv
add shader_test "$ROOT"/tests/piglit/fixtures/*.shader_test
add obj "$ROOT"/tests/render/data/*.obj

if [ "$PIGLIT_FILES" -gt 0 ]; then
  # Files of at most 16 KiB (a few generated ones are megabytes; -max_len cuts inputs anyway).
  if list=$(dpkg -L piglit 2>/dev/null | grep '\.shader_test$' | sort | xargs -r -d '\n' stat -c '%s %n' |
            awk '$1 <= 16384 { print $2 }') && [ -n "$list" ]; then
    total=$(printf '%s\n' "$list" | wc -l)
    step=$(( total / PIGLIT_FILES )); [ "$step" -ge 1 ] || step=1
    printf '%s\n' "$list" | awk -v s="$step" -v n="$PIGLIT_FILES" 'NR % s == 0 && c < n { print; c++ }' |
      while read -r f; do
        # One file a name: the path below piglit's folder, '/' as '_'.
        cp "$f" "$OUT/corpus/shader_test/piglit-$(echo "${f#*/piglit/}" | tr / _)"
      done
  else
    echo "prepare.sh: piglit is not installed: shader_test gets the repository's seeds only" >&2
  fi
fi

dict() {  # target, dictionaries...
  local t=$1; shift
  local d
  for d in "$@"; do cat "$HERE/dict/$d.dict"; done > "$OUT/dict/$t.dict"
}
dict resolve glsl
dict if_expr glsl
dict manifest toml
dict scene toml
dict function_test toml
dict render_config toml
dict eval_csv csv
dict shader_test shader_test glsl
dict obj obj
dict line_map log

for t in $TARGETS; do
  printf '%-14s %4d seeds\n' "$t" "$(ls "$OUT/corpus/$t" | wc -l)"
done
