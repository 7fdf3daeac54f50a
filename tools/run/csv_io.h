// CSV for `shadekit eval`: a header naming the function's parameters (scalar `name`, vector
// `name.x,name.y,...` in any column order), one row per evaluation, `#` comment lines.
#pragma once
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "run/signature.h"

namespace sk {

// Reads text into cases x fn.input_components() floats in signature order. Errors name
// display:LINE (a header that does not match, a short row, a non-number).
bool read_eval_csv(const std::string& text, const std::string& display, const FunctionSig& fn,
                   std::vector<float>* inputs, int* cases, Diagnostic* err);

// result or result.x,... per row; 9 significant digits, nan, inf, -inf.
std::string write_eval_csv(const FunctionSig& fn, const std::vector<float>& results, int cases);

// One float as CSV writes it.
std::string format_float(float v);

}  // namespace sk
