// Comparing one test's GPU values with its oracle on one target: tolerances, properties,
// statistics (relative, absolute, ulp, E), the worst cases and the replay CSV of failures.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "run/function_eval.h"
#include "run/function_test.h"
#include "run/metamorphic.h"
#include "run/reference_eval.h"

namespace sk {

struct Comparison {
  const FunctionTest* test = nullptr;
  const EvalSpec* spec = nullptr;            // the inputs and the signature
  const std::vector<float>* gpu = nullptr;   // cases x result components
  const std::vector<double>* want = nullptr;  // the oracle's values, same layout
  // Reciprocity: the GPU values on L, V swapped (and those inputs), or null.
  const EvalSpec* swapped = nullptr;
  const std::vector<float>* swapped_gpu = nullptr;
  // The double reference and its S (for E), or null where there is none.
  const RefValues* exact = nullptr;
  // Metamorphic properties: one second batch each (needs exact, for S at both points).
  std::vector<MetamorphicBatch> metamorphic;
};

// Fills *r (statistics, verdict, message, worst cases); failing cases go to a CSV under
// failures_dir named after file_stem, the test and the target.
void compare(const Comparison& c, const std::filesystem::path& failures_dir,
             const std::string& file_stem, TestOutcome* r);

// The error of g in units of S against the exact value: 0 when equal (infinities included),
// infinite for a NaN or where exactly one side is infinite, 0 when S is infinite (a
// neighbouring float input is a pole or undefined: rounding alone can give anything).
double error_in_s(float g, double exact, double S);

// Max and 99th percentile of v (reordered); both 0 when empty.
void max_p99(std::vector<double>& v, double* max, double* p99);

// Offset of fn's 3-component in-parameter `name` in a case's inputs, or -1.
int vec3_offset(const FunctionSig& fn, const char* name);

// The cosine of the angle between two float 3-vectors, in double (0 for a zero vector).
double cosine(const float* a, const float* b);

// "N=(0,0,1) L=(...)" for one case.
std::string describe_inputs(const FunctionSig& fn, const float* in);

}  // namespace sk
