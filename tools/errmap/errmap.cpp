#include "errmap/errmap.h"

#include <fmt/format.h>

#include "run/compare.h"

namespace sk::errmap {

bool check_signature(Request* req, std::string* error) {
  return check_nlv_signature(req->fn, "errmap", &req->param_names, error);
}

std::vector<std::vector<double>> combinations(const Request& req) { return value_combinations(req.param_values); }

bool prepare(const Request& req, Prepared* p, std::string* error) {
  if (!bind_reference(req.reference, req.fn, &p->binding, error)) return false;
  p->cells = make_grid(req.size, req.phi_d, req.phi_h);
  p->inside.clear();
  for (std::size_t i = 0; i < p->cells.size(); ++i)
    if (p->cells[i].inside) p->inside.push_back(i);
  p->combos = combinations(req);
  EvalSpec& s = p->spec;
  s.module = req.module;
  s.fn = req.fn;
  s.target = req.target;
  s.include_dirs = req.include_dirs;
  s.defines = req.defines;
  s.cases = static_cast<int>(p->combos.size() * p->inside.size());
  s.inputs.clear();
  s.inputs.reserve(static_cast<std::size_t>(s.cases) * static_cast<std::size_t>(req.fn.input_components()));
  for (const auto& combo : p->combos)
    for (std::size_t i : p->inside) {
      const Cell& c = p->cells[i];
      std::size_t k = 0;  // the next float parameter (signature order = param_names order)
      for (const auto& prm : req.fn.params) {
        if (prm.name == "N") s.inputs.insert(s.inputs.end(), {0.0f, 0.0f, 1.0f});
        else if (prm.name == "L") s.inputs.insert(s.inputs.end(), c.L.begin(), c.L.end());
        else if (prm.name == "V") s.inputs.insert(s.inputs.end(), c.V.begin(), c.V.end());
        else s.inputs.push_back(static_cast<float>(combo[k++]));
      }
    }
  return true;
}

bool make_jobs(const Prepared& p, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags) {
  if (p.spec.cases == 0) return true;  // every cell outside: nothing to draw
  return make_eval_jobs(p.spec, jobs, diags);
}

bool collect(const Prepared& p, const std::vector<GpuJob>& jobs, std::vector<Map>* maps, std::string* error) {
  std::vector<float> gpu;
  if (p.spec.cases > 0 && !collect_eval_results(p.spec, jobs, 0, &gpu, error)) return false;
  RefValues ref;
  eval_reference(p.binding, p.spec.fn, p.spec.inputs, p.spec.cases, true, &ref);
  maps->clear();
  const std::size_t n = p.cells.size();
  for (std::size_t m = 0; m < p.combos.size(); ++m) {
    Map map;
    map.params = p.combos[m];
    map.gpu.assign(n, 0.0f);
    map.exact.assign(n, 0.0);
    map.S.assign(n, 0.0);
    map.E.assign(n, 0.0);
    for (std::size_t k = 0; k < p.inside.size(); ++k) {
      const std::size_t c = m * p.inside.size() + k, i = p.inside[k];
      map.gpu[i] = gpu[c];
      map.exact[i] = ref.exact[c];
      map.S[i] = ref.S[c];
      map.E[i] = error_in_s(gpu[c], ref.exact[c], ref.S[c]);  // docs/function-tests.md, "E"
    }
    maps->push_back(std::move(map));
  }
  return true;
}

}  // namespace sk::errmap
