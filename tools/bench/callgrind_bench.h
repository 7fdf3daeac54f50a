// --callgrind: a deterministic cost figure on llvmpipe. The bench re-executes itself under
// `valgrind --tool=callgrind --instr-atstart=no` with LP_NUM_THREADS=0, once for the function
// shader and once for its empty shader; the child draws warm-up frames, then one draw between
// CALLGRIND_START_INSTRUMENTATION / STOP. Ir per evaluation = (Ir(fn) - Ir(empty)) / (K px).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "bench/model_bench.h"

namespace sk {

// Total Ir of a callgrind output file ("summary:" or "totals:" line); < 0 when absent.
double parse_callgrind_total(const std::filesystem::path& file);

// Parent side: runs `self child_args... --callgrind-child fn|empty` under valgrind, in `cwd`
// when given.
bool callgrind_run(const std::string& self, const std::vector<std::string>& child_args, bool empty,
                   const std::filesystem::path& out_file, double* ir, std::string* error,
                   const std::filesystem::path& cwd = {});

// Child side (already under valgrind): one instrumented warm draw, in process. Exit code.
int callgrind_child(const BenchImpl& impl, const Target& t, const ModelBenchOptions& o, bool empty);

}  // namespace sk
