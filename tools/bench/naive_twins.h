// Naive twins (tests/bench/naive/sk_naive/twins.glsl): a plain transcription of each default
// model's formula, benched beside it on the same inputs and against the same reference, so the
// bench pages show what the guards and accurate forms cost (ns/eval, callgrind Ir) and what they
// buy (E, well-conditioned relative error, NaN / Inf / negative values on the hard cases).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "bench/model_bench.h"

namespace sk {

// Folder added to the include path for the twins ("sk_naive/twins.glsl" inside it).
inline const char* kNaiveDir = "tests/bench/naive";

// One implementation per naive_X of the twins module whose sk_X is among `ours`: sk_X's
// inputs, tests and reference, family "naive". Twins without a shadekit sibling are reported.
std::vector<BenchImpl> make_naive_impls(const std::vector<BenchImpl>& ours, const ModelBenchOptions& o,
                                        std::vector<Diagnostic>* diags);

// "sk_phong" for the twin "naive_phong"; "" for a name that is not a twin's.
std::string twin_sibling(const std::string& naive_name);

// The markdown section comparing every default function with its twin: cost ratios and errors.
std::string naive_markdown(const ModelBenchRun& run, double cost_goal);

// The guard ledger's ablations (tests/bench/guards/sk_guards/ablations.glsl, `bench models
// --guards`): ablate_X__G is sk_X with the one guard G taken out, benched with sk_X's inputs,
// tests and reference (family "guard"), so that the bench gives what G costs;
// tests/bench/guards/ledger.py runs sk_X's function tests on it for what G buys.
inline const char* kGuardsDir = "tests/bench/guards";
std::vector<BenchImpl> make_guard_impls(const std::vector<BenchImpl>& ours, const ModelBenchOptions& o,
                                        std::vector<Diagnostic>* diags);

// "sk_ward" and "scaled_exp" for "ablate_ward__scaled_exp"; "" for a name that is not an ablation's.
std::string ablation_sibling(const std::string& name);
std::string ablation_guard(const std::string& name);

// The markdown section of what each guard costs: Ir and ns per evaluation with and without it.
std::string guards_markdown(const ModelBenchRun& run);

}  // namespace sk
