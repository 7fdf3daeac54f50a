# Sourced by protocol_test.sh and real_chromium_test.sh: the script's arguments, a temporary
# folder ($tmp, removed at exit, with $tmp/t as the TMPDIR shadekit runs under), Mesa's shader
# cache in it, the PASS/FAIL counters and their verdict line.
#
#   . "$(dirname "$0")/test_lib.sh" NAME "$@"     (NAME: the temporary folder's prefix)
set -uo pipefail
shadekit=${2:?usage: $(basename "$0") SHADEKIT}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadekit-$1.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
export MESA_SHADER_CACHE_DIR=$tmp/mesa-cache
mkdir -p "$tmp/t"
passed=0 failed=0

# verdict NAME WHY [LOG]: PASS when WHY is empty, else FAIL with WHY (and LOG indented).
verdict() {
  if [ -z "$2" ]; then
    echo "PASS $1"
    passed=$((passed + 1))
  else
    echo "FAIL $1: $2"
    [ -n "${3:-}" ] && sed 's/^/    /' "$3"
    failed=$((failed + 1))
  fi
}

# Whether pid runs (a zombie does not: one whose parent was killed waits for init to reap it).
alive() { [ -r "/proc/$1/stat" ] && [ "$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)" != Z ]; }
