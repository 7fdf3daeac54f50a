// Making a function test's inputs: explicit cases, grids over values and angles, seeded
// random unit vectors and parameters, and the named hard-case set of the spec.
#pragma once
#include <string>
#include <vector>

#include "run/signature.h"
#include "run/test_file.h"

namespace sk {

// cases x fn.input_components() floats in signature order. Deterministic for a seed.
bool make_inputs(const FunctionTest& t, const FunctionSig& fn, std::vector<float>* out,
                 int* cases, std::string* error);

}  // namespace sk
