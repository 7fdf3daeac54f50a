#include "run/test_file.h"

#include <fmt/format.h>

#include <algorithm>

#include <toml++/toml.h>

#include "common/diagnostic.h"
#include "common/source_file.h"
#include "common/toml_input.h"
#include "run/metamorphic.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

constexpr double kMaxCases = 16 << 20;  // counts, grid steps and angle steps (run/inputs.cpp's limit)

class Loader {
 public:
  explicit Loader(TestFile* f) : f_(f) {}
  [[noreturn]] void fail(const toml::node& n, std::string msg) {
    throw InputError{{f_->display, static_cast<int>(n.source().begin.line),
                      static_cast<int>(n.source().begin.column), Severity::Error, std::move(msg), "test"}};
  }
  void only(const toml::table& t, std::initializer_list<const char*> keys, const char* where) {
    for (auto&& [k, v] : t) {
      bool ok = false;
      for (const char* key : keys) ok = ok || k.str() == key;
      if (!ok) fail(v, fmt::format("unknown key '{}' in {}", k.str(), where));
    }
  }
  double number(const toml::node& n) {
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    if (auto d = n.as_floating_point()) return d->get();
    fail(n, "expected a number");
  }
  std::vector<double> numbers(const toml::node& n) {
    std::vector<double> out;
    if (auto a = n.as_array()) {
      for (const auto& e : *a) out.push_back(number(e));
    } else {
      out.push_back(number(n));
    }
    return out;
  }
  std::vector<Target> targets(const toml::node& n) {
    auto* a = n.as_array();
    if (!a) fail(n, "'targets' must be an array of strings");
    std::vector<Target> out;
    for (const auto& e : *a) {
      auto s = e.value<std::string>();
      auto t = s ? parse_target(*s) : std::nullopt;
      if (!t) fail(e, fmt::format("unknown target '{}'", s.value_or("?")));
      out.push_back(*t);
    }
    return out;
  }
  void axis(const toml::node& n, InputGen* g) {
    if (auto s = n.value<std::string>()) g->around_param = *s;
    else g->around = numbers(n);
    if (g->around_param.empty() && g->around.size() != 3) fail(n, "the axis must be [x, y, z] or a parameter name");
  }
  InputGen input(const toml::node& n) {
    auto* t = n.as_table();
    if (!t) fail(n, "an input is a table such as { uniform = [0, 1] }");
    only(*t, {"value", "uniform", "values", "grid", "sphere", "hemisphere", "angles", "around"}, "an input");
    InputGen g;
    if (auto* v = t->get("value")) { g.kind = InputGen::Value; g.value = numbers(*v); }
    else if (auto* u = t->get("uniform")) {
      auto r = numbers(*u);
      if (r.size() != 2) fail(*u, "uniform = [lo, hi]");
      g.kind = InputGen::Uniform; g.lo = r[0]; g.hi = r[1];
    } else if (auto* vs = t->get("values")) { g.kind = InputGen::Values; g.value = numbers(*vs); if (g.value.empty()) fail(*vs, "values is empty"); }
    else if (auto* gr = t->get("grid")) {
      auto r = numbers(*gr);
      if (r.size() != 3 || !(r[2] >= 1 && r[2] <= kMaxCases)) fail(*gr, "grid = [lo, hi, steps], steps 1 .. 16777216");
      g.kind = InputGen::Grid; g.lo = r[0]; g.hi = r[1]; g.n = static_cast<int>(r[2]);
    } else if (t->get("sphere")) { g.kind = InputGen::Sphere; }
    else if (auto* h = t->get("hemisphere")) { g.kind = InputGen::Hemisphere; axis(*h, &g); }
    else if (auto* a = t->get("angles")) {
      auto* at = a->as_table();
      if (!at) fail(*a, "angles = { theta = [lo, hi, n], phi = [lo, hi, n] } (degrees)");
      only(*at, {"theta", "phi"}, "angles");
      g.kind = InputGen::Angles;
      if (auto* th = at->get("theta")) { auto r = numbers(*th); if (r.size() != 3 || !(r[2] >= 1 && r[2] <= kMaxCases)) fail(*th, "theta = [lo, hi, n], n 1 .. 16777216"); g.theta_lo = r[0]; g.theta_hi = r[1]; g.theta_n = static_cast<int>(r[2]); }
      if (auto* ph = at->get("phi")) { auto r = numbers(*ph); if (r.size() != 3 || !(r[2] >= 1 && r[2] <= kMaxCases)) fail(*ph, "phi = [lo, hi, n], n 1 .. 16777216"); g.phi_lo = r[0]; g.phi_hi = r[1]; g.phi_n = static_cast<int>(r[2]); }
      g.around = {0, 0, 1};
      if (auto* ar = t->get("around")) axis(*ar, &g);
    } else fail(n, "an input needs one of value, uniform, values, grid, sphere, hemisphere, angles");
    return g;
  }
  void load(const toml::table& root) {
    only(root, {"module", "targets", "test"}, "the test file");
    auto m = root["module"].value<std::string>();
    if (!m) fail(root, "a test file needs module = \"path/to/module.glsl\"");
    f_->module = *m;
    f_->targets = {*parse_target("120"), *parse_target("450")};
    if (auto* t = root.get("targets")) f_->targets = targets(*t);
    auto* tests = root.get("test");
    if (!tests || !tests->is_array_of_tables()) fail(root, "a test file needs [[test]] tables");
    for (const auto& e : *tests->as_array()) {
      const toml::table& t = *e.as_table();
      only(t, {"name", "function", "oracle", "targets", "count", "seed", "tolerance", "properties",
               "bounds", "hard_cases", "inputs", "case"}, "[[test]]");
      FunctionTest ft;
      ft.line = static_cast<int>(t.source().begin.line);
      auto name = t["name"].value<std::string>();
      auto fn = t["function"].value<std::string>();
      if (!name || !fn) fail(t, "[[test]] needs name and function");
      ft.name = *name;
      ft.function = *fn;
      if (auto o = t["oracle"].value<std::string>()) ft.oracle = *o;
      if (ft.oracle != "reference" && ft.oracle != "expected" && ft.oracle.rfind("glsl:", 0) != 0)
        fail(*t.get("oracle"), "oracle must be \"reference\", \"expected\" or \"glsl:FUNCTION\"");
      if (auto* tg = t.get("targets")) ft.targets = targets(*tg);
      if (auto* c = t.get("count")) {
        double n = number(*c);  // checked before the conversion: 1e30 or nan would not fit an int
        if (!(n >= 0 && n <= kMaxCases)) fail(*c, "count must be 0 .. 16777216");
        ft.count = static_cast<int>(n);
      }
      if (auto* s = t.get("seed")) {
        double n = number(*s);
        if (!(n >= 0 && n < 18446744073709551616.0)) fail(*s, "seed must be 0 .. 2^64 - 1");
        ft.seed = static_cast<std::uint64_t>(n);
      }
      if (auto* tol = t.get("tolerance")) {
        auto* tt = tol->as_table();
        if (!tt) fail(*tol, "tolerance = { abs = .., rel = .., ulp = .., E = .. }");
        only(*tt, {"abs", "rel", "ulp", "E"}, "tolerance");
        if (auto* x = tt->get("abs")) ft.tol.abs = number(*x);
        if (auto* x = tt->get("rel")) ft.tol.rel = number(*x);
        if (auto* x = tt->get("ulp")) ft.tol.ulp = number(*x);
        if (auto* x = tt->get("E")) {
          ft.tol.E = number(*x);
          ft.tol.has_E = true;
          if (!(ft.tol.E >= 0)) fail(*x, "tolerance E must be >= 0");
        }
      }
      if (auto* p = t.get("properties")) {
        auto* pa = p->as_array();
        if (!pa) fail(*p, "properties must be an array of strings");
        for (const auto& x : *pa) {
          auto s = x.value<std::string>();
          if (!s) fail(x, "properties must be an array of strings");
          bool known = *s == "non_negative" || *s == "finite" || *s == "reciprocity" || *s == "reciprocity_brdf" ||
                       *s == "bounds" || is_metamorphic(*s);
          if (!known) {
            std::string all = "non_negative, finite, reciprocity, reciprocity_brdf, bounds";
            for (const auto& m : metamorphic_properties()) all += ", " + m;
            fail(x, fmt::format("unknown property '{}' (known: {})", *s, all));
          }
          if (std::find(ft.properties.begin(), ft.properties.end(), *s) != ft.properties.end())
            fail(x, fmt::format("property '{}' is listed twice", *s));
          ft.properties.push_back(*s);
        }
      }
      if (auto* b = t.get("bounds")) {
        auto r = numbers(*b);
        if (r.size() != 2) fail(*b, "bounds = [lo, hi]");
        ft.bounds = std::make_pair(r[0], r[1]);
      }
      if (auto* h = t.get("hard_cases")) {
        auto s = h->value<std::string>();
        if (!s || *s != "directions") fail(*h, "hard_cases: the known set is \"directions\"");
        ft.hard_cases = *s;
      }
      if (auto* in = t.get("inputs")) {
        auto* it = in->as_table();
        if (!it) fail(*in, "[test.inputs] must be a table");
        for (auto&& [k, v] : *it) ft.inputs[std::string(k.str())] = input(v);
      }
      if (auto* cs = t.get("case")) {
        if (!cs->is_array_of_tables()) fail(*cs, "cases are [[test.case]] tables");
        for (const auto& c : *cs->as_array()) {
          std::map<std::string, std::vector<double>> row;
          for (auto&& [k, v] : *c.as_table()) row[std::string(k.str())] = numbers(v);
          ft.cases.push_back(std::move(row));
        }
      }
      f_->tests.push_back(std::move(ft));
    }
  }

 private:
  TestFile* f_;
};

}  // namespace

TestFile load_test_file(const fs::path& path) {
  TestFile f;
  f.path = fs::absolute(path).lexically_normal();
  f.display = display_path(f.path);
  Loader(&f).load(read_toml_file(f.path, f.display, "test"));
  return f;
}

}  // namespace sk
