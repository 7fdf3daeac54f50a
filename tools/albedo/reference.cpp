#include "albedo/reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace sk::albedo {

Rule finer_rule(int nodes) { return make_rule(8 * nodes, 8 * kPhiPerT * nodes); }

bool make_integrand(const Request& req, RefIntegrand* out, std::string* error) {
  out->fn = ref::find_reference(req.fn.name);
  if (!out->fn) {
    *error = fmt::format("--reference: no double reference named {} (tools/reference/registry.cpp)", req.fn.name);
    return false;
  }
  out->param_index.clear();
  for (const auto& p : out->fn->params) {
    if (p.name == "N" || p.name == "L" || p.name == "V") {
      out->param_index.push_back(-1);
      continue;
    }
    auto it = std::find(req.param_names.begin(), req.param_names.end(), p.name);
    if (p.components != 1 || it == req.param_names.end()) {
      *error = fmt::format("--reference: the reference of {} has a parameter {} that the GLSL function lacks",
                           req.fn.name, p.name);
      return false;
    }
    out->param_index.push_back(static_cast<int>(it - req.param_names.begin()));
  }
  return true;
}

double reference_albedo(const RefIntegrand& f, const std::vector<double>& values, double theta_v_deg,
                        const Rule& rule) {
  const double tv = theta_v_deg * ref::kPi / 180.0;
  const dvec3 V(std::sin(tv), 0.0, std::cos(tv));
  std::vector<double> args(static_cast<std::size_t>(ref::arg_count(*f.fn)));
  // Fixed arguments once; L is written per node.
  std::size_t l_at = 0, k = 0;
  for (std::size_t i = 0; i < f.fn->params.size(); ++i) {
    const auto& p = f.fn->params[i];
    if (p.name == "N") args[k] = 0.0, args[k + 1] = 0.0, args[k + 2] = 1.0;
    else if (p.name == "V") args[k] = V.x, args[k + 1] = V.y, args[k + 2] = V.z;
    else if (p.name == "L") l_at = k;
    else args[k] = static_cast<float>(values[static_cast<std::size_t>(f.param_index[i])]);  // as the GPU
    k += static_cast<std::size_t>(p.components);
  }
  return integrate(rule, tv, [&](const dvec3& L) {
    args[l_at] = L.x, args[l_at + 1] = L.y, args[l_at + 2] = L.z;
    double r = 0.0;
    f.fn->eval(args.data(), &r);
    return r;
  });
}

void reference_columns(const Request& req, const RefIntegrand& f, std::vector<double>* same_rule,
                       std::vector<double>* finer_rule_out) {
  const auto combos = combinations(req);
  const std::size_t n = combos.size() * req.theta_v.size();
  same_rule->assign(n, 0.0);
  finer_rule_out->assign(n, 0.0);
  const Rule same = fine_rule(req.nodes), finer = finer_rule(req.nodes);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      const auto& values = combos[i / req.theta_v.size()];
      const double tv = req.theta_v[i % req.theta_v.size()];
      (*same_rule)[i] = reference_albedo(f, values, tv, same);
      (*finer_rule_out)[i] = reference_albedo(f, values, tv, finer);
    }
  };
  const unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 64u));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace sk::albedo
