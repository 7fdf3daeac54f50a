#include "render/render_config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/diagnostic.h"
#include "common/source_file.h"
#include "common/toml_input.h"

namespace sk {

namespace {

[[noreturn]] void cli_fail(const std::string& option, const std::string& msg) {
  throw InputError{{"", 0, 0, Severity::Error, fmt::format("{}: {}", option, msg), "render"}};
}

class ConfigReader {
 public:
  explicit ConfigReader(std::string display) : display_(std::move(display)) {}

  [[noreturn]] void fail(const toml::source_region& at, std::string msg) const {
    throw InputError{{display_, static_cast<int>(at.begin.line), static_cast<int>(at.begin.column),
                      Severity::Error, std::move(msg), "render"}};
  }
  std::string where(const toml::node& n) const {
    return fmt::format("{}:{}:{}", display_, n.source().begin.line, n.source().begin.column);
  }

  void only_keys(const toml::table& t, std::initializer_list<const char*> keys, const char* in) const {
    if (auto unknown = find_unknown_key(t, keys, in)) fail(unknown->at, std::move(unknown->message));
  }

  double number(const toml::node& n, const std::string& key) const {
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    if (auto f = n.as_floating_point()) {
      if (!std::isfinite(f->get())) fail(n.source(), fmt::format("'{}' must be finite", key));
      return f->get();
    }
    fail(n.source(), fmt::format("'{}' must be a number", key));
  }

  std::vector<double> numbers(const toml::node& n, const std::string& key) const {
    std::vector<double> out;
    if (auto a = n.as_array()) {
      for (const auto& e : *a) out.push_back(number(e, key));
    } else {
      out.push_back(number(n, key));
    }
    return out;
  }

  glm::vec4 vec(const toml::node& n, const std::string& key, bool position) const {
    std::vector<double> v = numbers(n, key);
    if (position ? v.size() != 4 : (v.size() != 3 && v.size() != 4))
      fail(n.source(), fmt::format("'{}' needs {} numbers, got {}", key, position ? "4 (x, y, z, w)" : "3 or 4", v.size()));
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
  }

  RenderSettings read(const toml::table& root) const {
    RenderSettings s;
    only_keys(root, {"mesh", "size", "background", "samples", "target", "light", "material", "uniforms"}, "the file");
    if (auto n = root.get("mesh")) {
      if (!n->is_string()) fail(n->source(), "'mesh' must be a string");
      s.mesh = n->as_string()->get();
    }
    if (auto n = root.get("target")) {
      if (!n->is_string()) fail(n->source(), "'target' must be a string");
      s.target = n->as_string()->get();
    }
    if (auto n = root.get("size")) {
      if (auto str = n->as_string()) {
        try {
          s.size = parse_size_arg("size", str->get());
        } catch (const InputError& e) {
          fail(n->source(), e.diag.message);
        }
      } else {
        std::vector<double> v = numbers(*n, "size");
        if (v.size() != 2 || v[0] < 1 || v[1] < 1 || v[0] > 8192 || v[1] > 8192 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
          fail(n->source(), "'size' must be \"WxH\" or [W, H] with whole numbers 1..8192");
        s.size = {static_cast<int>(v[0]), static_cast<int>(v[1])};
      }
    }
    if (auto n = root.get("background")) {
      glm::vec4 b = vec(*n, "background", false);
      s.background = glm::vec3(b);
    }
    if (auto n = root.get("samples")) {
      auto i = n->as_integer();
      if (!i || i->get() < 0 || i->get() > 32) fail(n->source(), "'samples' must be an integer 0..32");
      s.samples = static_cast<int>(i->get());
    }
    if (auto n = root.get("light")) {
      auto t = n->as_table();
      if (!t) fail(n->source(), "'light' must be a table");
      only_keys(*t, {"position", "ambient", "diffuse", "specular"}, "[light]");
      if (auto p = t->get("position")) s.light_position = vec(*p, "position", true);
      if (auto p = t->get("ambient")) s.light_ambient = vec(*p, "ambient", false);
      if (auto p = t->get("diffuse")) s.light_diffuse = vec(*p, "diffuse", false);
      if (auto p = t->get("specular")) s.light_specular = vec(*p, "specular", false);
    }
    if (auto n = root.get("material")) {
      auto t = n->as_table();
      if (!t) fail(n->source(), "'material' must be a table");
      only_keys(*t, {"ambient", "diffuse", "specular", "emission", "shininess"}, "[material]");
      if (auto p = t->get("ambient")) s.material_ambient = vec(*p, "ambient", false);
      if (auto p = t->get("diffuse")) s.material_diffuse = vec(*p, "diffuse", false);
      if (auto p = t->get("specular")) s.material_specular = vec(*p, "specular", false);
      if (auto p = t->get("emission")) s.material_emission = vec(*p, "emission", false);
      if (auto p = t->get("shininess")) {
        double v = number(*p, "shininess");
        if (v < 0) fail(p->source(), "'shininess' must be >= 0");
        s.shininess = static_cast<float>(v);
      }
    }
    if (auto n = root.get("uniforms")) {
      auto t = n->as_table();
      if (!t) fail(n->source(), "'uniforms' must be a table");
      for (auto&& [k, v] : *t) {
        std::string name(k.str());
        if (v.is_boolean()) {
          s.uniforms.push_back({name, {v.as_boolean()->get() ? 1.0 : 0.0}, where(v)});
          continue;
        }
        std::vector<double> vals = numbers(v, name);
        if (vals.empty()) fail(v.source(), fmt::format("uniform '{}' has no values", name));
        s.uniforms.push_back({name, vals, where(v)});
      }
    }
    return s;
  }

 private:
  std::string display_;
};

}  // namespace

RenderSettings load_render_config(const std::filesystem::path& path) {
  std::error_code ec;
  std::string display = display_path(std::filesystem::absolute(path, ec).lexically_normal());  // as read_source
  return ConfigReader(display).read(read_toml_file(path, display, "render"));
}

void merge_settings(RenderSettings& b, const RenderSettings& o) {
  auto take = [](auto& dst, const auto& src) {
    if (src) dst = src;
  };
  take(b.light_position, o.light_position);
  take(b.light_ambient, o.light_ambient);
  take(b.light_diffuse, o.light_diffuse);
  take(b.light_specular, o.light_specular);
  take(b.material_ambient, o.material_ambient);
  take(b.material_diffuse, o.material_diffuse);
  take(b.material_specular, o.material_specular);
  take(b.material_emission, o.material_emission);
  take(b.shininess, o.shininess);
  take(b.mesh, o.mesh);
  take(b.target, o.target);
  take(b.size, o.size);
  take(b.background, o.background);
  take(b.samples, o.samples);
  b.uniforms.insert(b.uniforms.end(), o.uniforms.begin(), o.uniforms.end());
}

bool parse_numbers(const std::string& text, std::vector<double>* out) {
  out->clear();
  std::size_t b = 0;
  while (true) {
    std::size_t e = text.find(',', b);
    std::string piece = text.substr(b, e == std::string::npos ? std::string::npos : e - b);
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(piece.c_str(), &end);
    if (piece.empty() || !end || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
    out->push_back(v);
    if (e == std::string::npos) return true;
    b = e + 1;
  }
}

glm::vec4 parse_color_arg(const std::string& option, const std::string& text) {
  std::vector<double> v;
  if (!parse_numbers(text, &v) || (v.size() != 3 && v.size() != 4))
    cli_fail(option, fmt::format("'{}': expected r,g,b or r,g,b,a", text));
  return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
}

glm::vec4 parse_position_arg(const std::string& option, const std::string& text) {
  std::vector<double> v;
  if (!parse_numbers(text, &v) || v.size() != 4)
    cli_fail(option, fmt::format("'{}': expected x,y,z,w (w = 0: directional)", text));
  return {v[0], v[1], v[2], v[3]};
}

std::pair<int, int> parse_size_arg(const std::string& option, const std::string& text) {
  // strtol, not sscanf's %d: its overflow is undefined, and glibc read 4294967297x8 as 1x8.
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  long w = std::strtol(s, &end, 10), h = 0;
  bool ok = end != s && *end == 'x' && errno != ERANGE;
  if (ok) {
    s = end + 1;
    h = std::strtol(s, &end, 10);
    ok = end != s && end == text.c_str() + text.size() && errno != ERANGE;  // a NUL ends nothing
  }
  if (!ok || w < 1 || h < 1 || w > 8192 || h > 8192)
    cli_fail(option, fmt::format("'{}': expected WxH, each 1..8192", text));
  return {static_cast<int>(w), static_cast<int>(h)};
}

UniformArg parse_uniform_arg(const std::string& text) {
  std::size_t eq = text.find('=');
  UniformArg u;
  u.where = "--uniform";
  if (eq == std::string::npos || eq == 0) cli_fail("--uniform", fmt::format("'{}': expected NAME=V[,V...]", text));
  u.name = text.substr(0, eq);
  std::string vals = text.substr(eq + 1);
  if (vals == "true" || vals == "false") {
    u.values = {vals == "true" ? 1.0 : 0.0};
  } else if (!parse_numbers(vals, &u.values)) {
    cli_fail("--uniform", fmt::format("uniform '{}': '{}' is not a comma-separated list of numbers", u.name, vals));
  }
  return u;
}

void apply_settings(const RenderSettings& s, ShadingState& st) {
  LightState l;
  l.ambient = {0.05f, 0.05f, 0.05f, 1};
  l.diffuse = {1, 1, 1, 1};
  l.specular = {1, 1, 1, 1};
  l.position = {0.5f, 0.7f, 1.0f, 0.0f};
  if (s.light_position) l.position = *s.light_position;
  if (s.light_ambient) l.ambient = *s.light_ambient;
  if (s.light_diffuse) l.diffuse = *s.light_diffuse;
  if (s.light_specular) l.specular = *s.light_specular;
  st.lights = {l};
  MaterialState& m = st.material;
  m.ambient = {0.2f, 0.2f, 0.2f, 1};
  m.diffuse = {0.8f, 0.45f, 0.3f, 1};
  m.specular = {0.6f, 0.6f, 0.6f, 1};
  m.emission = {0, 0, 0, 1};
  m.shininess = 32;
  if (s.material_ambient) m.ambient = *s.material_ambient;
  if (s.material_diffuse) m.diffuse = *s.material_diffuse;
  if (s.material_specular) m.specular = *s.material_specular;
  if (s.material_emission) m.emission = *s.material_emission;
  if (s.shininess) m.shininess = *s.shininess;
  st.light_model_ambient = {0.1f, 0.1f, 0.1f, 1};
}

}  // namespace sk
