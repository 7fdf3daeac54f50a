// Rules on the active source lines of a variant: deprecated built-ins in core variants,
// ES default precision, include guards, the SK_ macro prefix, and conflicting macros.
#include <map>
#include <set>

#include "lint/internal.h"
#include "resolve/macros.h"

namespace sk::lint {

namespace {

const std::set<std::string> kLegacyKeywordNames = {
    "gl_FragColor", "gl_FragData", "texture2D", "texture2DProj", "texture2DLod", "textureCube",
    "textureCubeLod", "texture1D", "texture3D", "shadow2D", "varying", "attribute"};
const std::set<std::string> kLegacyStateNames = {
    "gl_LightSource", "gl_FrontMaterial", "gl_BackMaterial", "gl_LightModel", "gl_ModelViewMatrix",
    "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix", "gl_NormalMatrix", "gl_Vertex",
    "gl_Normal", "gl_Color", "gl_MultiTexCoord0", "gl_TexCoord", "gl_FrontColor", "ftransform",
    "gl_TextureMatrix", "gl_SecondaryColor", "gl_FogCoord", "gl_Fog"};

bool in_package_dir(const std::string& file) {
  return file.find("glsl/shadekit/") != std::string::npos || file.rfind("shadekit/", 0) == 0;
}

std::string trim(std::string_view s) {
  auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::string code_of(const std::string& s) {
  auto p = s.find("//");
  return trim(p == std::string::npos ? s : s.substr(0, p));
}

std::string squash(const std::string& s) {
  std::string o;
  for (char ch : s)
    if (ch != ' ' && ch != '\t') o += ch;
  return o;
}

void deprecated(const StageCtx& c) {
  const Target& t = c.v->target;
  bool keywords = !t.legacy_keywords(), state = !t.legacy_builtins();
  if (!keywords && !state) return;
  bool comment = false;
  for (const auto& l : c.lines)
    for (const auto& [col, id] : identifiers(l.text, &comment))
      if ((keywords && kLegacyKeywordNames.count(id)) || (state && kLegacyStateNames.count(id)))
        c.sink->add("deprecated-builtin", l.file, l.line, col,
                    "'" + id + "' is deprecated or removed in " + t.name() +
                        ": use the SK_ macro (docs/variants.md)");
}

void precision(const StageCtx& c) {
  const Variant& v = *c.v;
  if (!v.target.es || v.stage != Stage::Fragment) return;
  if (!v.map.files().empty() && v.map.files()[0].rfind("<shadekit prelude", 0) == 0)
    return;  // the generated prelude declares the default precision
  const ActiveLine* first = nullptr;
  bool comment = false;
  for (const auto& l : c.lines) {
    std::string code = code_of(l.text);
    auto ids = identifiers(l.text, &comment);
    if (!ids.empty() && ids[0].second == "precision" && l.text.find("float") != std::string::npos) return;
    if (!first && !ids.empty() && code[0] != '#') first = &l;
  }
  if (first)
    c.sink->add("missing-precision", first->file, first->line, 1,
                "GLSL ES fragment shader without a default float precision ('precision mediump float;')");
}

void hygiene(const StageCtx& c, std::map<std::string, std::pair<std::string, std::string>>* macros) {
  const auto& files = c.v->map.files();
  const std::string entry = files.empty() ? std::string()
                            : files[0].rfind("<shadekit prelude", 0) == 0 && files.size() > 1 ? files[1] : files[0];
  std::map<std::string, std::vector<const ActiveLine*>> by_file;
  for (const auto& l : c.lines) by_file[l.file].push_back(&l);
  for (const auto& [file, ls] : by_file) {
    // Include guard: after comments, blank lines and #includes, "#ifndef X" then "#define X".
    if (file != entry) {
      std::vector<std::string> codes;
      bool comment = false;
      for (const auto* l : ls) {
        std::string code = code_of(l->text);
        bool was = comment;
        identifiers(l->text, &comment);  // track /* */
        if (code.empty() || was || code.rfind("/*", 0) == 0) continue;
        std::string_view name, rest;
        if (split_directive(code, &name, &rest) && name == "include" && codes.empty()) continue;
        codes.push_back(code);
        if (codes.size() == 2) break;
      }
      std::string_view n1, r1, n2, r2;
      bool guarded = codes.size() == 2 && split_directive(codes[0], &n1, &r1) && n1 == "ifndef" &&
                     split_directive(codes[1], &n2, &r2) && n2 == "define" &&
                     trim(r2).substr(0, trim(r1).size()) == trim(r1);
      if (!guarded && !codes.empty())
        c.sink->add("missing-include-guard", file, 1, 1,
                    "module without an include guard (#ifndef NAME / #define NAME / #endif)");
    }
    for (const auto* l : ls) {
      std::string_view name, rest;
      std::string code = code_of(l->text);
      if (!split_directive(code, &name, &rest) || name != "define") continue;
      std::size_t i = 0;
      while (i < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[i])) || rest[i] == '_')) ++i;
      std::string macro(rest.substr(0, i));
      if (macro.empty()) continue;
      int col = static_cast<int>(l->text.find(macro)) + 1;
      if (in_package_dir(file) && macro.rfind("SK_", 0) != 0)
        c.sink->add("missing-prefix", file, l->line, col, "public macro '" + macro + "' lacks the SK_ prefix");
      std::string value = squash(std::string(rest.substr(i)));
      auto it = macros->find(macro);
      if (it == macros->end()) (*macros)[macro] = {value, file};
      else if (it->second.second != file && it->second.first != value)
        c.sink->add("macro-redefined", file, l->line, col,
                    "macro '" + macro + "' is defined differently in " + it->second.second);
    }
  }
}

}  // namespace

void text_rules(const StageCtx& c) {
  deprecated(c);
  precision(c);
  std::map<std::string, std::pair<std::string, std::string>> macros;
  hygiene(c, &macros);
}

}  // namespace sk::lint
