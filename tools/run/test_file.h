// Function test files (TOML, docs/function-tests.md): which module and function, targets,
// how inputs are made, the oracle, tolerances and properties.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/target.h"

namespace sk {

// How one input parameter's values are made.
struct InputGen {
  enum Kind { Value, Uniform, Values, Grid, Sphere, Hemisphere, Angles } kind = Value;
  std::vector<double> value;        // Value: 1 or 3..4 numbers; Values: the list
  double lo = 0, hi = 1;            // Uniform, Grid
  int n = 1;                        // Grid steps
  std::vector<double> around;       // Hemisphere/Angles: fixed axis, or empty with
  std::string around_param;         // ... the name of another vector parameter
  double theta_lo = 0, theta_hi = 90, phi_lo = 0, phi_hi = 360;  // Angles, degrees
  int theta_n = 1, phi_n = 1;
};

struct Tolerance {
  double abs = 0, rel = 0, ulp = 0;  // a value passes when any one of them holds
  // E: |GPU - reference| in units of S, the change the rounding of the inputs alone forces
  // (docs/function-tests.md); one more alternative of the same "any one holds", off unless set.
  double E = 0;
  bool has_E = false;
};

struct FunctionTest {
  std::string name;
  std::string function;
  std::string oracle = "reference";  // "reference", "expected", "glsl:NAME"
  std::vector<Target> targets;       // empty: the file's
  int count = 0;                     // cases; 0: the grid's size
  std::uint64_t seed = 1;
  Tolerance tol;
  std::vector<std::string> properties;  // non_negative, finite, reciprocity, reciprocity_brdf, bounds,
                                        // and the metamorphic ones (run/metamorphic.h)
  std::optional<std::pair<double, double>> bounds;
  std::string hard_cases;            // named set: "directions"
  std::map<std::string, InputGen> inputs;
  // Explicit cases: parameter -> values, plus "expected".
  std::vector<std::map<std::string, std::vector<double>>> cases;
  int line = 0;
};

struct TestFile {
  std::filesystem::path path;
  std::string display;
  std::string module;
  std::vector<Target> targets;
  std::vector<FunctionTest> tests;
};

// Throws InputError naming FILE:LINE:COL.
TestFile load_test_file(const std::filesystem::path& path);

}  // namespace sk
