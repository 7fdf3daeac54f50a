// Uber-program against specialized programs: for every diffuse x specular pair of
// glsl/programs/include/models.glsl, ns per covered pixel of a lit unit sphere filling the
// frame (identity transforms, one directional light, depth test) drawn with the uber program
// (selectors by uniform) and with the program specialized by -D SK_DIFFUSE/SK_SPECULAR, in
// the same child and state; plus the size of each flattened fragment source.
#pragma once
#include <string>
#include <vector>

#include "bench/model_bench.h"

namespace sk {

struct UberRow {
  Target target;
  std::string diffuse, specular;  // "LAMBERT", "COOK_TORRANCE", ...
  bool ok = false;
  std::string error;
  Spread uber_ns, special_ns;     // per covered pixel
  long long covered = 0;
  std::size_t uber_bytes = 0, uber_lines = 0, special_bytes = 0, special_lines = 0;
};

const std::vector<std::string>& uber_diffuse_models();   // LAMBERT, OREN_NAYAR, ASHIKHMIN_SHIRLEY, TOON
const std::vector<std::string>& uber_specular_models();  // NONE, PHONG, BLINN_PHONG, ASHIKHMIN_SHIRLEY, WARD, COOK_TORRANCE

// program_dir: glsl/programs. size: framebuffer side.
std::vector<UberRow> run_uber_bench(const ModelBenchOptions& o, const std::string& program_dir,
                                    std::vector<Diagnostic>* diags, std::string* renderer);

}  // namespace sk
