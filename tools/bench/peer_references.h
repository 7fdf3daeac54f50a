// Double-precision references of the formulas the peer implementations ACTUALLY compute
// (derived from their sources: stackgl glsl-* modules and lygia), with the arguments in the
// order of our model of the same name (the adapters' order). See peers.cpp for the adapters.
#pragma once
#include <string>

#include "bench/model_bench.h"

namespace sk {

// nullptr for an unknown name. Names: "stackgl_lambert", "stackgl_oren_nayar",
// "stackgl_phong", "stackgl_blinn_phong", "stackgl_beckmann", "stackgl_cook_torrance",
// "lygia_lambert", "lygia_oren_nayar", "lygia_phong", "lygia_blinn_phong", "lygia_beckmann",
// "lygia_ward", "lygia_cook_torrance".
RefEval peer_reference(const std::string& name);

}  // namespace sk
