#include "scene/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "common/source_file.h"
#include "common/toml_input.h"

namespace sk {
namespace fs = std::filesystem;

const std::vector<ModelInfo>& diffuse_models() {
  static const std::vector<ModelInfo> t = {
      {"lambert", "SK_DIFFUSE_LAMBERT", "shadekit/lambert.glsl", {}},
      {"oren_nayar", "SK_DIFFUSE_OREN_NAYAR", "shadekit/oren_nayar.glsl", {"roughness"}},
      {"ashikhmin_shirley", "SK_DIFFUSE_ASHIKHMIN_SHIRLEY", "shadekit/ashikhmin_shirley.glsl", {"F0"}},
      {"toon", "SK_DIFFUSE_TOON", "shadekit/toon.glsl", {}},
  };
  return t;
}

const std::vector<ModelInfo>& specular_models() {
  static const std::vector<ModelInfo> t = {
      {"none", "SK_SPECULAR_NONE", "", {}},
      {"phong", "SK_SPECULAR_PHONG", "shadekit/phong.glsl", {"shininess"}},
      {"blinn_phong", "SK_SPECULAR_BLINN_PHONG", "shadekit/blinn_phong.glsl", {"shininess"}},
      {"ashikhmin_shirley", "SK_SPECULAR_ASHIKHMIN_SHIRLEY", "shadekit/ashikhmin_shirley.glsl", {"nu", "nv", "F0"}},
      {"ward", "SK_SPECULAR_WARD", "shadekit/ward.glsl", {"roughness"}},
      {"cook_torrance", "SK_SPECULAR_COOK_TORRANCE", "shadekit/cook_torrance.glsl", {"roughness", "F0"}},
  };
  return t;
}

const ModelInfo* find_model(const std::vector<ModelInfo>& table, const std::string& name) {
  for (const auto& m : table)
    if (name == m.name) return &m;
  return nullptr;
}

std::pair<double, double> documented_range(const std::string& p) {
  if (p == "nu" || p == "nv") return {0, 10000};
  if (p == "shininess") return {0, 128};
  return {0, 1};
}

std::string param_uniform(const std::string& p) {
  if (p == "roughness") return "sk_roughness";
  if (p == "F0") return "sk_F0";
  if (p == "nu") return "sk_nu";
  if (p == "nv") return "sk_nv";
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const ParamRange* SceneMaterial::param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

namespace {

class SceneLoader {
 public:
  explicit SceneLoader(Scene* s) : s_(s) {}

  [[noreturn]] void fail(const toml::source_region& at, std::string msg) {
    throw InputError{{s_->display, static_cast<int>(at.begin.line), static_cast<int>(at.begin.column),
                      Severity::Error, std::move(msg), "scene"}};
  }
  [[noreturn]] void fail(const toml::node& n, std::string msg) { fail(n.source(), std::move(msg)); }

  void only_keys(const toml::table& t, const std::vector<std::string>& keys, const char* where) {
    if (auto unknown = find_unknown_key(t, keys, where)) fail(unknown->at, std::move(unknown->message));
  }

  std::string str(const toml::table& t, const char* key, const char* where, const char* def) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (!def) fail(t, fmt::format("{} needs '{}'", where, key));
      return def;
    }
    if (!n->is_string()) fail(*n, fmt::format("'{}' in {} must be a string", key, where));
    return n->as_string()->get();
  }

  double number(const toml::node& n, const std::string& what) {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point()) return n.as_floating_point()->get();
    fail(n, fmt::format("{} must be a number", what));
  }

  std::array<float, 3> vec3(const toml::node& n, const std::string& what) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(n, fmt::format("{} must be an array of 3 numbers", what));
    std::array<float, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) v[i] = static_cast<float>(number(*a->get(i), what));
    return v;
  }

  void scene_table(const toml::node& n) {
    if (!n.is_table()) fail(n, "'scene' must be a table");
    const toml::table& t = *n.as_table();
    only_keys(t, {"shading", "targets"}, "[scene]");
    std::string sh = str(t, "shading", "[scene]", "per_pixel");
    if (sh != "per_pixel" && sh != "per_vertex")
      fail(*t.get("shading"), fmt::format("shading '{}' must be \"per_pixel\" or \"per_vertex\"", sh));
    s_->per_vertex = sh == "per_vertex";
    if (const toml::node* tg = t.get("targets")) {
      const toml::array* a = tg->as_array();
      if (!a || a->empty()) fail(*tg, "'targets' in [scene] must be a non-empty array of strings");
      for (const auto& e : *a) {
        if (!e.is_string()) fail(e, "a target must be a string such as \"450\" or \"300es\"");
        auto tt = parse_target(e.as_string()->get());
        if (!tt) {
          std::string known;
          for (const auto& k : known_target_names()) known += (known.empty() ? "" : " ") + k;
          fail(e, fmt::format("unknown target '{}' (known: {})", e.as_string()->get(), known));
        }
        s_->targets.push_back(*tt);
      }
    }
  }

  void light(const toml::table& t) {
    only_keys(t, {"type", "position", "direction", "color"}, "[[light]]");
    SceneLight l;
    l.line = static_cast<int>(t.source().begin.line);
    std::string type = str(t, "type", "[[light]]", "directional");
    if (type != "directional" && type != "point")
      fail(*t.get("type"), fmt::format("light type '{}' must be \"directional\" or \"point\"", type));
    l.point = type == "point";
    const char* key = l.point ? "position" : "direction";
    const char* other = l.point ? "direction" : "position";
    if (const toml::node* o = t.get(other))
      fail(*o, fmt::format("a {} light has '{}', not '{}'", type, key, other));
    if (const toml::node* p = t.get(key)) l.position = vec3(*p, fmt::format("'{}'", key));
    if (const toml::node* c = t.get("color")) l.color = vec3(*c, "'color'");
    s_->lights.push_back(l);
  }

  ParamRange param(const toml::node& n, const std::string& name) {
    ParamRange p;
    p.name = name;
    p.given = true;
    p.line = static_cast<int>(n.source().begin.line);
    p.col = static_cast<int>(n.source().begin.column);
    if (const toml::array* a = n.as_array()) {
      if (a->size() != 2) fail(n, fmt::format("'{}' must be a number or a range [lo, hi]", name));
      p.lo = number(*a->get(0), fmt::format("'{}'", name));
      p.hi = number(*a->get(1), fmt::format("'{}'", name));
      if (p.lo > p.hi) fail(n, fmt::format("'{}' range [{}, {}] is empty (lo > hi)", name, p.lo, p.hi));
    } else {
      p.lo = p.hi = number(n, fmt::format("'{}' (a number or a range [lo, hi])", name));
    }
    auto [lo, hi] = documented_range(name);
    if (!(p.lo >= lo && p.hi <= hi))  // NaN too
      fail(n, fmt::format("'{}' = {} is outside its documented range [{}, {}]", name,
                          p.fixed() ? fmt::format("{}", p.lo) : fmt::format("[{}, {}]", p.lo, p.hi), lo, hi));
    return p;
  }

  void material(const toml::table& t, std::set<std::string>* names) {
    std::vector<std::string> keys = {"name", "diffuse", "specular", "max_rel_error"};
    for (const char* p : {"roughness", "F0", "nu", "nv", "shininess"}) keys.push_back(p);
    only_keys(t, keys, "[[material]]");
    SceneMaterial m;
    m.line = static_cast<int>(t.source().begin.line);
    m.name = str(t, "name", "[[material]]", nullptr);
    if (m.name.empty() || m.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      fail(*t.get("name"), fmt::format("material name '{}' must use a-z, 0-9 and '_'", m.name));
    if (!names->insert(m.name).second) fail(*t.get("name"), fmt::format("material '{}' is listed twice", m.name));
    m.diffuse = str(t, "diffuse", "[[material]]", "lambert");
    m.specular = str(t, "specular", "[[material]]", "none");
    const ModelInfo* d = find_model(diffuse_models(), m.diffuse);
    const ModelInfo* s = find_model(specular_models(), m.specular);
    auto names_of = [](const std::vector<ModelInfo>& tb) {
      std::string l;
      for (const auto& x : tb) l += (l.empty() ? "" : ", ") + std::string(x.name);
      return l;
    };
    if (!d) fail(*t.get("diffuse"), fmt::format("unknown diffuse model '{}' (known: {})", m.diffuse, names_of(diffuse_models())));
    if (!s) fail(*t.get("specular"), fmt::format("unknown specular model '{}' (known: {})", m.specular, names_of(specular_models())));
    std::vector<std::string> used;
    for (const auto* info : {d, s})
      for (const char* p : info->params)
        if (std::find(used.begin(), used.end(), p) == used.end()) used.push_back(p);
    for (const char* p : {"roughness", "F0", "nu", "nv", "shininess"}) {
      const toml::node* n = t.get(p);
      bool wanted = std::find(used.begin(), used.end(), p) != used.end();
      if (n && !wanted)
        fail(*n, fmt::format("'{}' is not a parameter of {} + {}", p, m.diffuse, m.specular));
      if (!wanted) continue;
      if (n) {
        m.params.push_back(param(*n, p));
      } else {
        ParamRange r;
        r.name = p;
        std::tie(r.lo, r.hi) = documented_range(p);
        if (std::string(p) == "shininess") r.lo = r.hi = 32;  // the default exponent
        m.params.push_back(r);
      }
    }
    if (const toml::node* b = t.get("max_rel_error")) {
      double v = number(*b, "'max_rel_error'");
      if (!(v > 0)) fail(*b, "'max_rel_error' must be > 0");
      m.max_rel_error = v;
      m.budget_line = static_cast<int>(b->source().begin.line);
      m.budget_col = static_cast<int>(b->source().begin.column);
    }
    s_->materials.push_back(std::move(m));
  }

  void load(const toml::table& root) {
    only_keys(root, {"scene", "light", "material"}, "the scene");
    if (const toml::node* sc = root.get("scene")) scene_table(*sc);
    if (s_->targets.empty()) s_->targets = {*parse_target("120"), *parse_target("330"), *parse_target("450"),
                                            *parse_target("100es"), *parse_target("300es")};
    auto tables = [&](const char* key, const char* what) -> const toml::array* {
      const toml::node* n = root.get(key);
      if (!n) fail(root, fmt::format("the scene lists no [[{}]]", key));
      const toml::array* a = n->as_array();
      if (!a || !a->is_array_of_tables()) fail(*n, fmt::format("'{}' must be an array of tables: [[{}]]", key, what));
      return a;
    };
    for (const auto& e : *tables("light", "light")) light(*e.as_table());
    if (s_->lights.size() > 8) fail(*root.get("light"), "at most 8 lights (SK_MAX_LIGHTS)");
    std::set<std::string> names;
    for (const auto& e : *tables("material", "material")) material(*e.as_table(), &names);
  }

 private:
  Scene* s_;
};

}  // namespace

Scene load_scene(const fs::path& path) {
  Scene s;
  std::error_code ec;
  s.path = fs::absolute(path, ec).lexically_normal();
  s.display = display_path(s.path);
  SceneLoader(&s).load(read_toml_file(s.path, s.display, "scene"));
  return s;
}

}  // namespace sk
