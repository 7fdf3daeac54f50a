#!/usr/bin/env bash
# Compiles every generated header alone, with each compiler given, at
# -std=c++17 -Wall -Wextra -Wpedantic -Werror (twice in one translation unit, to prove the
# include guard and that every definition is inline). The static_asserts inside check the
# struct layouts against the reflected offsets.
#   compile_headers.sh HEADER_DIR COMPILER...
set -uo pipefail
dir=$1; shift
passed=0; failed=0
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
shopt -s nullglob
headers=("$dir"/*.h)
if ((${#headers[@]} == 0)); then echo "no headers in $dir"; echo "0 passed, 1 failed"; exit 1; fi
for cxx in "$@"; do
  if ! command -v "$cxx" >/dev/null; then
    echo "FAIL $cxx: not installed (./setup.sh test installs clang)"; failed=$((failed + 1)); continue
  fi
  for h in "${headers[@]}"; do
    name=$(basename "$h")
    printf '#include "%s"\n#include "%s"\nint main() { return 0; }\n' "$name" "$name" > "$work/tu.cpp"
    if "$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Werror -I "$dir" -c "$work/tu.cpp" -o "$work/tu.o" 2> "$work/log"; then
      echo "pass $cxx $name"; passed=$((passed + 1))
    else
      echo "FAIL $cxx $name"; sed 's/^/    /' "$work/log" | head -30; failed=$((failed + 1))
    fi
  done
done
echo "$passed passed, $failed failed"
((failed == 0))
