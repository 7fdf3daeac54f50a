#!/usr/bin/env bash
# Builds the bundled package stripped, with every engine output, into a fresh folder, then
# runs the header, schema and SPIR-V checks on it.
#   stripped_outputs.sh SHADEKIT SOURCE_DIR SCHEMA
set -uo pipefail
shadekit=$1; src=$2; schema=$3
here=$(dirname "$0")
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$out/mesa-cache}
if ! "$shadekit" build --manifest "$src/manifest.toml" --out "$out/pkg" --strip --uniform-blocks --reflect \
    --header --vulkan --spirv --depfile > "$out/build.log" 2>&1; then
  cat "$out/build.log"; echo "0 passed, 1 failed"; exit 1
fi
status=0
"$here/compile_headers.sh" "$out/pkg/include" g++ clang++ || status=1
/usr/bin/python3 "$here/check_schema.py" "$schema" "$out/pkg" || status=1
"$here/spirv_val.sh" "$out/pkg" || status=1
exit $status
