#!/usr/bin/env bash
# spirv-val (SPIRV-Tools' command-line validator) on every SPIR-V module of a build:
# <stage>.vk.spv for --target-env vulkan1.0, <stage>.spv for opengl4.5.
#   spirv_val.sh OUT_DIR
set -uo pipefail
passed=0; failed=0
shopt -s nullglob
vk=("$1"/*/*.vk.spv)
for f in "$1"/*/*.spv; do
  case "$f" in *.vk.spv) env=vulkan1.0 ;; *) env=opengl4.5 ;; esac
  if out=$(spirv-val --target-env "$env" "$f" 2>&1); then
    echo "pass $env $f"; passed=$((passed + 1))
  else
    echo "FAIL $env $f"; echo "$out" | sed 's/^/    /'; failed=$((failed + 1))
  fi
done
if ((${#vk[@]} == 0)); then echo "FAIL no .vk.spv under $1"; failed=$((failed + 1)); fi
echo "$passed passed, $failed failed"
((failed == 0))
