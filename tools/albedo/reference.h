// The double reference (tools/reference) integrated by the same rule as the GPU and by a rule
// 4x finer in every direction: the check of `shadekit albedo --reference` (docs/albedo.md).
#pragma once
#include <string>
#include <vector>

#include "albedo/albedo.h"
#include "albedo/quadrature.h"
#include "reference/registry.h"

namespace sk::albedo {

// The integrand: the reference function of that name at N = (0, 0, 1), V = (sin theta_v, 0,
// cos theta_v), with the named parameters (others of the reference: error).
struct RefIntegrand {
  const ref::RefFunction* fn = nullptr;
  std::vector<int> param_index;  // per reference parameter: -1 (N, L, V) or index into values
};

// nullptr-free on success; false with *error when there is no reference of that name or its
// parameters differ from the request's.
bool make_integrand(const Request& req, RefIntegrand* out, std::string* error);

double reference_albedo(const RefIntegrand& f, const std::vector<double>& values, double theta_v_deg,
                        const Rule& rule);

// Both columns for every case (curve-major), on all cores.
void reference_columns(const Request& req, const RefIntegrand& f, std::vector<double>* same_rule,
                       std::vector<double>* finer_rule);

// The rule 4x finer than the fine rule of --nodes N in each direction: (8N, 32N).
Rule finer_rule(int nodes);

}  // namespace sk::albedo
