#!/usr/bin/env bash
# Makes BUILD/campaign, a folder that runs the fuzz campaign on another machine with no
# network and no packages beyond a base system (docs/fuzzing.md):
#   bin/fuzz_*     the libFuzzer binaries of the fuzz tree BUILD (-DSHADEKIT_FUZZ=ON)
#   lib/           the shared libraries they load, but glibc's own
#   corpus/ dict/  tests/fuzz/prepare.sh's output (with PIGLIT_FILES piglit files, default 300)
#   campaign.sh    tests/fuzz/campaign.sh
#   tests/fuzz/package.sh BUILD [PIGLIT_FILES]
set -euo pipefail
BUILD=${1:?usage: package.sh BUILD [PIGLIT_FILES]}
HERE=$(cd "$(dirname "$0")" && pwd)
OUT="$BUILD/campaign"
bins=("$BUILD"/tests/fuzz/fuzz_*)
[ -x "${bins[0]}" ] || { echo "package.sh: no fuzz binaries in $BUILD/tests/fuzz" >&2; exit 2; }

rm -rf "$OUT"
mkdir -p "$OUT/bin" "$OUT/lib"
cp "${bins[@]}" "$OUT/bin/"
# glibc (libc, libm, the loader, ...) stays the machine's; everything else travels.
ldd "${bins[@]}" | awk '$2 == "=>" && $3 ~ /^\// { print $3 }' | sort -u |
  grep -vE '/(libc|libm|libdl|libpthread|librt|libresolv|ld-linux[^/]*)\.so' |
  while read -r lib; do cp -L "$lib" "$OUT/lib/"; done
"$HERE/prepare.sh" "$OUT" "${2:-300}" > /dev/null
cp "$HERE/campaign.sh" "$OUT/"
size=$(du -sm "$OUT" | cut -f1)
echo "package.sh: $OUT, ${size} MB ($(ls "$OUT/bin" | wc -l) targets, $(ls "$OUT/lib" | wc -l) libraries)"
[ "$size" -lt 50 ] || echo "package.sh: warning: the folder is over 50 MB" >&2
