#include "manifest/manifest.h"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "common/source_file.h"
#include "common/toml_input.h"

namespace sk {
namespace fs = std::filesystem;

bool parse_define(const std::string& arg, std::pair<std::string, std::string>* out) {
  auto eq = arg.find('=');
  std::string name = arg.substr(0, eq);
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  *out = {name, eq == std::string::npos ? std::string() : arg.substr(eq + 1)};
  return true;
}

namespace {

class Loader {
 public:
  explicit Loader(Manifest* m) : m_(m) {}

  [[noreturn]] void fail(const toml::source_region& at, std::string msg) {
    throw InputError{{m_->display, static_cast<int>(at.begin.line),
                      static_cast<int>(at.begin.column), Severity::Error, std::move(msg),
                      "manifest"}};
  }
  [[noreturn]] void fail(const toml::node& n, std::string msg) { fail(n.source(), std::move(msg)); }

  void only_keys(const toml::table& t, std::initializer_list<const char*> keys, const char* where) {
    if (auto unknown = find_unknown_key(t, keys, where)) fail(unknown->at, std::move(unknown->message));
  }

  std::string string_at(const toml::table& t, const char* key, const char* where, bool required) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) fail(t, fmt::format("{} needs '{}'", where, key));
      return {};
    }
    if (!n->is_string()) fail(*n, fmt::format("'{}' in {} must be a string", key, where));
    return n->as_string()->get();
  }

  fs::path existing_file(const toml::node& n, const std::string& rel, const char* what) {
    fs::path p = (m_->root / rel).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) fail(n, fmt::format("{} '{}' does not exist", what, rel));
    return p;
  }

  std::vector<Target> targets(const toml::node& n, const char* where) {
    const toml::array* a = n.as_array();
    if (!a) fail(n, fmt::format("'targets' in {} must be an array of strings", where));
    if (a->empty()) fail(n, fmt::format("'targets' in {} is empty", where));
    std::vector<Target> out;
    for (const auto& e : *a) {
      if (!e.is_string()) fail(e, "a target must be a string such as \"450\" or \"300es\"");
      const std::string& s = e.as_string()->get();
      auto t = parse_target(s);
      if (!t) {
        std::string known;
        for (const auto& k : known_target_names()) known += (known.empty() ? "" : " ") + k;
        fail(e, fmt::format("unknown target '{}' (known: {})", s, known));
      }
      out.push_back(*t);
    }
    return out;
  }

  Defines defines(const toml::node& n, const char* where) {
    const toml::table* t = n.as_table();
    if (!t) fail(n, fmt::format("'defines' in {} must be a table", where));
    Defines out;
    for (auto&& [k, v] : *t) {
      std::pair<std::string, std::string> d;
      if (!parse_define(std::string(k.str()), &d)) fail(v, fmt::format("'{}' is not a macro name", k.str()));
      if (v.is_string()) d.second = v.as_string()->get();
      else if (v.is_integer()) d.second = std::to_string(v.as_integer()->get());
      else if (v.is_floating_point()) d.second = fmt::format("{}", v.as_floating_point()->get());
      else if (v.is_boolean()) d.second = std::to_string(v.as_boolean()->get() ? 1 : 0);
      else fail(v, fmt::format("define '{}' must be a string, number or boolean", k.str()));
      out.push_back(d);
    }
    return out;
  }

  void load(const toml::table& root) {
    only_keys(root, {"package", "build", "defines", "program", "lint"}, "the manifest");
    const toml::node* pkg = root.get("package");
    if (!pkg) fail(root, "the manifest needs a [package] table");
    if (!pkg->is_table()) fail(*pkg, "'package' must be a table");
    const toml::table& p = *pkg->as_table();
    only_keys(p, {"name", "version", "license", "description"}, "[package]");
    m_->name = string_at(p, "name", "[package]", true);
    m_->version = string_at(p, "version", "[package]", true);
    m_->license = string_at(p, "license", "[package]", false);
    m_->description = string_at(p, "description", "[package]", false);

    m_->targets = {*parse_target("120"), *parse_target("330"), *parse_target("450"),
                   *parse_target("100es"), *parse_target("300es")};
    if (const toml::node* b = root.get("build")) {
      if (!b->is_table()) fail(*b, "'build' must be a table");
      const toml::table& bt = *b->as_table();
      only_keys(bt, {"include_dirs", "targets", "spirv", "vulkan", "uniform_blocks", "strip", "reflection", "header"},
                "[build]");
      if (const toml::node* inc = bt.get("include_dirs")) {
        const toml::array* a = inc->as_array();
        if (!a) fail(*inc, "'include_dirs' must be an array of strings");
        for (const auto& e : *a) {
          if (!e.is_string()) fail(e, "an include dir must be a string");
          fs::path d = (m_->root / e.as_string()->get()).lexically_normal();
          std::error_code ec;
          if (!fs::is_directory(d, ec))
            fail(e, fmt::format("include dir '{}' does not exist", e.as_string()->get()));
          m_->include_dirs.push_back(d);
        }
      }
      if (const toml::node* t = bt.get("targets")) m_->targets = targets(*t, "[build]");
      auto flag = [&](const char* key, bool* out) {
        if (const toml::node* s = bt.get(key)) {
          if (!s->is_boolean()) fail(*s, fmt::format("'{}' must be true or false", key));
          *out = s->as_boolean()->get();
        }
      };
      flag("spirv", &m_->spirv);
      flag("vulkan", &m_->outputs.vulkan);
      flag("uniform_blocks", &m_->outputs.uniform_blocks);
      flag("strip", &m_->outputs.strip);
      flag("reflection", &m_->outputs.reflection);
      flag("header", &m_->outputs.header);
    }
    if (const toml::node* d = root.get("defines")) m_->defines = defines(*d, "[defines]");
    if (const toml::node* l = root.get("lint")) lint(*l);

    const toml::node* progs = root.get("program");
    if (!progs) fail(root, "the manifest lists no [[program]]");
    const toml::array* pa = progs->as_array();
    if (!pa || !pa->is_array_of_tables()) fail(*progs, "'program' must be an array of tables: [[program]]");
    std::set<std::string> names;
    for (const auto& e : *pa) {
      const toml::table& t = *e.as_table();
      only_keys(t, {"name", "vertex", "fragment", "defines", "targets"}, "[[program]]");
      ProgramSpec ps;
      ps.line = static_cast<int>(t.source().begin.line);
      ps.name = string_at(t, "name", "[[program]]", true);
      if (ps.name.empty() || ps.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
        fail(*t.get("name"), fmt::format("program name '{}' must use a-z, 0-9, '_' and '-'", ps.name));
      if (!names.insert(ps.name).second) fail(*t.get("name"), fmt::format("program '{}' is listed twice", ps.name));
      std::string v = string_at(t, "vertex", "[[program]]", true);
      std::string f = string_at(t, "fragment", "[[program]]", true);
      ps.vertex = existing_file(*t.get("vertex"), v, "vertex source");
      ps.fragment = existing_file(*t.get("fragment"), f, "fragment source");
      if (const toml::node* d = t.get("defines")) ps.defines = defines(*d, "[[program]]");
      if (const toml::node* tg = t.get("targets")) ps.targets = targets(*tg, "[[program]]");
      m_->programs.push_back(std::move(ps));
    }
  }

  void lint(const toml::node& n) {
    if (!n.is_table()) fail(n, "'lint' must be a table");
    const toml::table& lt = *n.as_table();
    only_keys(lt, {"suppress", "rules"}, "[lint]");
    if (const toml::node* s = lt.get("suppress")) {
      const toml::array* a = s->as_array();
      if (!a) fail(*s, "'suppress' in [lint] must be an array of tables");
      for (const auto& e : *a) {
        if (!e.is_table()) fail(e, "a suppression must be a table { rule, file, reason }");
        const toml::table& t = *e.as_table();
        only_keys(t, {"rule", "file", "reason"}, "a [lint] suppression");
        LintSuppressSpec sp{string_at(t, "rule", "a [lint] suppression", true),
                            string_at(t, "file", "a [lint] suppression", true),
                            string_at(t, "reason", "a [lint] suppression", true),
                            static_cast<int>(e.source().begin.line)};
        if (sp.reason.empty()) fail(e, "a [lint] suppression needs a non-empty 'reason'");
        m_->lint_suppress.push_back(std::move(sp));
      }
    }
    if (const toml::node* r = lt.get("rules")) {
      if (!r->is_table()) fail(*r, "'rules' in [lint] must be a table of rule = \"off|warn|error\"");
      for (auto&& [k, v] : *r->as_table()) {
        std::string lv = v.is_string() ? v.as_string()->get() : std::string();
        if (lv != "off" && lv != "warn" && lv != "warning" && lv != "error")
          fail(v, fmt::format("lint rule '{}' must be \"off\", \"warn\" or \"error\"", k.str()));
        m_->lint_rules.emplace_back(std::string(k.str()), lv);
      }
    }
  }

 private:
  Manifest* m_;
};

}  // namespace

Manifest load_manifest(const fs::path& path) {
  Manifest m;
  std::error_code ec;
  m.path = fs::absolute(path, ec).lexically_normal();
  m.root = m.path.parent_path();
  m.display = display_path(m.path);
  Loader(&m).load(read_toml_file(m.path, m.display, "manifest"));
  return m;
}

}  // namespace sk
