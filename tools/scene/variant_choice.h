// Error budget -> formulation: for each model of a material that has several formulations
// (Oren-Nayar: exact, trigonometry-free, qualitative; Ward: exact, fast), the cheapest one
// whose MEASURED max relative error against the exact model's double reference, over a seeded
// sweep of unit vectors and the material's parameter range, meets max_rel_error. Error and
// cost (ns per evaluation and pixel, tools/bench's empty-shader-subtracted timing) are measured
// on the GPU backend through tools/run and cached in a figures file keyed by function, target,
// parameter range, seed, cases and a hash of the module source.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "scene/scene.h"

namespace sk {

struct Figures {
  double max_rel = 0, p99_rel = 0, ns = 0;  // ns: per evaluation and pixel (wall clock)
  double ir = -1;  // callgrind instructions per evaluation on llvmpipe; < 0: not measured
};

// figures.json: { "KEY": { "max_rel": .., "p99_rel": .., "ns": .., "ir": .. }, ... } (sorted keys).
class FiguresCache {
 public:
  bool load(const std::filesystem::path& file, std::string* error);  // a missing file is empty
  const Figures* find(const std::string& key) const;
  void put(const std::string& key, const Figures& f) { map_[key] = f; }
  std::string to_json() const;
  std::size_t hits = 0, misses = 0;

 private:
  std::map<std::string, Figures> map_;
};

struct Candidate {
  std::string form;      // "exact", "fast", "qualitative"
  std::string macro;     // SK_FORM_EXACT, ...
  std::string function;  // sk_oren_nayar_fast
  Figures fig;
  bool meets = false;
};

struct FormChoice {
  std::string model;   // "oren_nayar", "ward", "fresnel"
  std::string define;  // SK_OREN_NAYAR_FORM
  std::vector<Candidate> candidates;  // empty without a budget (the exact form)
  std::size_t pick = 0;
  std::string form() const { return candidates.empty() ? "exact" : candidates[pick].form; }
  std::string macro() const { return candidates.empty() ? "SK_FORM_EXACT" : candidates[pick].macro; }
  std::string why;     // one line: candidates with error and cost, the pick
};

// How the cost of a formulation is measured: callgrind's instruction count of one llvmpipe draw
// (deterministic: the same on every run) or the wall clock (noisy; the cache keeps reruns
// byte-identical). Auto: callgrind when this build has it and valgrind is on PATH.
enum class CostMeasure { Auto, Callgrind, Wall };

struct ChoiceOptions {
  std::filesystem::path root;  // the package root: glsl/, tests/functions/
  Target target;               // where figures are measured (default 450)
  std::uint64_t seed = 7;
  int size = 128;              // size x size cases and pixels
  FiguresCache* cache = nullptr;
  double timeout_seconds = 300;
  CostMeasure cost = CostMeasure::Auto;
  int callgrind_size = 64;     // pixels a side of the instrumented draw
  std::filesystem::path shadekit;  // the CLI run under valgrind; empty: no callgrind (Auto: wall)
};

// Whether callgrind can measure here (this build has valgrind/callgrind.h, valgrind runs).
bool callgrind_usable();

// The models (or model parts: the Fresnel factor) with several formulations, and theirs
// (exact first), the parameter their error is swept over and the module they live in.
struct FormFamily {
  std::string model, define, exact_function;
  std::vector<std::pair<std::string, std::string>> forms;  // form name -> function
  std::string param;                  // "roughness", "F0"
  std::string module;                 // under glsl/shadekit/
  std::vector<std::string> used_by;   // scene models that call it
};
const std::vector<FormFamily>& form_families();

// Index of the cheapest candidate that meets the budget (ties: the earlier); -1 when none.
// Cheapest by Ir when every candidate has it, else by ns.
int pick_cheapest(std::vector<Candidate>& candidates, double budget);

// The formulations of one material: with a budget, measured (or cached) and chosen; without,
// the exact ones. False with a diagnostic naming the budget's line when no candidate meets it.
bool choose_forms(const Scene& scene, const SceneMaterial& m, const ChoiceOptions& o,
                  std::vector<FormChoice>* out, std::vector<Diagnostic>* diags);

}  // namespace sk
