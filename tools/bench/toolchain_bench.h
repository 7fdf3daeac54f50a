// shadekit bench toolchain: the cost of building and validating the whole package in
// process, against validating the same variants with one glslangValidator process each.
#pragma once
#include <filesystem>
#include <string>

#include "build/package_build.h"

namespace sk {

struct ToolchainBenchOptions {
  int repeat = 10;                        // timed repetitions of each measurement
  std::string validator = "glslangValidator";
  std::filesystem::path work_dir;         // where variants are written for the processes
};

struct ToolchainBenchResult {
  int variants = 0;               // program x target
  double inproc_first_ms = 0;     // first in-process build (glslang cold)
  double inproc_median_ms = 0;    // median of the warm in-process builds, glslang only
  double inproc_mesa_median_ms = 0;  // the same with Mesa as second validator
  double process_median_ms = 0;   // median over runs of (one process per variant), summed
  bool process_ran = false;
  std::string process_note;       // why the process side did not run
  std::string report() const;     // human table with the ratio
};

ToolchainBenchResult bench_toolchain(const Manifest& m, const ToolchainBenchOptions& o);

}  // namespace sk
