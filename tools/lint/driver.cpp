// The lint driver: parses every variant with glslang (in process, parse only; a link for
// reflection), runs the rule passes, keeps each finding once at module:line:col, applies
// levels and suppressions.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>

#include "common/source_file.h"
#include "lint/internal.h"
#include "validate/compiler_log.h"
#include "validate/glslang_check.h"

namespace sk::lint {

namespace fs = std::filesystem;

void Sink::add(const std::string& rule, const std::string& file, int line, int col, std::string msg) {
  raw_.push_back({rule, Level::Warning, file, line, col, std::move(msg)});
}

void Sink::candidate(const std::string& rule, const std::string& file, int line, int col,
                     std::string msg, bool holds) {
  auto key = std::make_tuple(rule, file, line, col);
  auto it = cands_.find(key);
  if (it == cands_.end()) cands_[key] = {{rule, Level::Warning, file, line, col, std::move(msg)}, holds};
  else it->second.second = it->second.second && holds;
}

std::vector<Finding> Sink::settled_candidates() const {
  std::vector<Finding> out;
  for (const auto& [k, v] : cands_)
    if (v.second) out.push_back(v.first);
  return out;
}

bool StageCtx::locate(const glslang::TSourceLoc& loc, std::string* file, int* line) const {
  auto l = v->map.lookup(loc.line);
  if (!l || is_prelude(l->file)) return false;
  *file = l->file;
  *line = l->line;
  return true;
}

void StageCtx::report(const std::string& rule, const glslang::TSourceLoc& loc, std::string msg) const {
  std::string file;
  int line = 0;
  if (locate(loc, &file, &line)) sink->add(rule, file, line, loc.column, std::move(msg));
}

void StageCtx::candidate(const std::string& rule, const glslang::TSourceLoc& loc, std::string msg,
                         bool holds) const {
  std::string file;
  int line = 0;
  if (locate(loc, &file, &line)) sink->candidate(rule, file, line, loc.column, std::move(msg), holds);
}

void StageCtx::report_call(const std::string& rule, const glslang::TSourceLoc& loc,
                           const std::string& fn, std::string msg) const {
  glslang::TSourceLoc at = loc;
  if (const ActiveLine* l = physical(loc.line)) {
    auto p = l->text.rfind(fn, loc.column > 0 ? static_cast<std::size_t>(loc.column - 1) : std::string::npos);
    if (p != std::string::npos) at.column = static_cast<int>(p) + 1;
  }
  report(rule, at, std::move(msg));
}

const ActiveLine* StageCtx::physical(int out_line) const {
  auto it = std::lower_bound(lines.begin(), lines.end(), out_line,
                             [](const ActiveLine& l, int n) { return l.out_line < n; });
  return it != lines.end() && it->out_line == out_line ? &*it : nullptr;
}

bool StageCtx::find_decl(const std::string& name, std::string* file, int* line, int* col) const {
  bool comment = false;
  for (const auto& l : lines)
    for (const auto& [c, id] : identifiers(l.text, &comment))
      if (id == name) {
        *file = l.file;
        *line = l.line;
        *col = c;
        return true;
      }
  return false;
}

namespace {

EShLanguage language(Stage s) { return s == Stage::Vertex ? EShLangVertex : EShLangFragment; }

const EShMessages kMessages = static_cast<EShMessages>(EShMsgDefault | EShMsgEnhanced);

// Active uniforms of the linked stages (reflection), or nullopt when they do not link.
std::optional<std::vector<std::string>> active_uniforms(
    const std::vector<std::unique_ptr<glslang::TShader>>& shaders) {
  glslang::TProgram prog;
  for (const auto& s : shaders) prog.addShader(s.get());
  if (!prog.link(kMessages) || !prog.buildReflection()) return std::nullopt;
  std::vector<std::string> names;
  for (int i = 0; i < prog.getNumUniformVariables(); ++i) names.push_back(prog.getUniform(i).name);
  for (int i = 0; i < prog.getNumUniformBlocks(); ++i) names.push_back(prog.getUniformBlock(i).name);
  return names;
}

bool uniform_used(const std::string& name, const std::vector<std::string>& active) {
  for (const auto& a : active)
    if (a == name || a.rfind(name + ".", 0) == 0 || a.rfind(name + "[", 0) == 0) return true;
  return false;
}

void lint_target(const std::vector<Variant>& stages, Sink* sink, std::vector<Finding>* legacy_cands,
                 std::set<std::pair<std::string, int>>* legacy_lines,
                 std::vector<ActiveLine>* all_lines) {
  glslang_init();
  std::vector<std::unique_ptr<glslang::TShader>> shaders;
  std::vector<StageCtx> ctxs(stages.size());
  bool all_parsed = true;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Variant& v = stages[i];
    auto sh = std::make_unique<glslang::TShader>(language(v.stage));
    const char* src = v.text_plain.c_str();
    sh->setStrings(&src, 1);
    bool ok = sh->parse(GetDefaultResources(), v.target.es ? 100 : 110, false, kMessages);
    StageCtx& c = ctxs[i];
    c.v = &v;
    c.sink = sink;
    c.legacy_candidates = legacy_cands;
    c.lines = active_lines(v);
    all_lines->insert(all_lines->end(), c.lines.begin(), c.lines.end());
    if (v.target.legacy_keywords())
      for (const auto& l : c.lines) legacy_lines->insert({l.file, l.line});
    if (!ok) {
      all_parsed = false;
      for (const auto& d : parse_glslang_log(sh->getInfoLog(), &v.map, v.map.files().size() > 1 ? v.map.files()[1] : ""))
        if (d.severity == Severity::Error && d.file.rfind("<shadekit prelude", 0) != 0)
          sink->add("compile-error", d.file, d.line, d.column,
                    "glslang rejects the " + v.target.name() + " variant: " + d.message);
    } else {
      c.ast = sh->getIntermediate();
    }
    shaders.push_back(std::move(sh));
  }
  std::set<std::string> frag_in;
  bool have_frag = false;
  for (auto& c : ctxs)
    if (c.ast && c.v->stage == Stage::Fragment) {
      frag_in = stage_inputs(c.ast);
      have_frag = true;
    }
  for (auto& c : ctxs) {
    if (c.v->stage == Stage::Vertex && have_frag) c.frag_inputs = &frag_in;
    text_rules(c);
    numeric_rules(c);
    portability_rules(c);
    es100_rules(c);
    usage_rules(c);
  }
  if (!all_parsed) return;
  auto active = active_uniforms(shaders);
  if (!active) return;
  for (auto& c : ctxs)
    for (const auto& [name, loc] : declared_uniforms(c.ast)) {
      std::string file;
      int line = 0, col = 0;
      if (c.find_decl(name, &file, &line, &col))
        sink->candidate("unused-uniform", file, line, col,
                        "uniform '" + name + "' is not read by any stage of the program",
                        !uniform_used(name, *active));
    }
}

Level level_of(const std::string& rule, const LintOptions& o) {
  auto it = o.levels.find(rule);
  if (it != o.levels.end()) return it->second;
  const RuleInfo* r = find_rule(rule);
  return r ? r->level : Level::Warning;
}

void settle(std::vector<Finding>* fs, const LintOptions& o) {
  std::vector<Finding> out;
  std::set<std::tuple<std::string, std::string, int, int>> seen;
  for (auto& f : *fs) {
    f.level = level_of(f.rule, o);
    if (f.level == Level::Off) continue;
    if (!seen.insert({f.rule, f.file, f.line, f.column}).second) continue;
    out.push_back(std::move(f));
  }
  std::sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) {
    return std::tie(a.file, a.line, a.column, a.rule) < std::tie(b.file, b.line, b.column, b.rule);
  });
  *fs = std::move(out);
}

}  // namespace

LintReport lint_programs(const std::vector<ProgramVariants>& programs, const LintOptions& opts) {
  LintReport rep;
  Sink sink;
  std::vector<Finding> legacy_cands;
  std::set<std::pair<std::string, int>> legacy_lines;
  std::vector<ActiveLine> lines;
  for (const auto& p : programs)
    for (const auto& stages : p.by_target) {
      bool ok = true;
      for (const auto& v : stages)
        if (!v.ok()) {
          ok = false;
          rep.input_errors.insert(rep.input_errors.end(), v.diags.begin(), v.diags.end());
        }
      if (ok) lint_target(stages, &sink, &legacy_cands, &legacy_lines, &lines);
    }
  std::vector<Finding> fs = sink.raw();
  auto c = sink.settled_candidates();
  fs.insert(fs.end(), c.begin(), c.end());
  for (const auto& f : legacy_cands)
    if (legacy_lines.count({f.file, f.line})) fs.push_back(f);
  // In-source suppressions, each line once.
  std::vector<ActiveLine> uniq;
  std::set<std::pair<std::string, int>> seen;
  for (const auto& l : lines)
    if (seen.insert({l.file, l.line}).second) uniq.push_back(l);
  std::vector<Finding> bad;
  std::vector<Suppression> sups = source_suppressions(uniq, &bad);
  fs.insert(fs.end(), bad.begin(), bad.end());
  sups.insert(sups.end(), opts.suppressions.begin(), opts.suppressions.end());
  settle(&fs, opts);  // levels first: a suppression of a rule turned off is not "unused"
  apply_suppressions(&fs, sups);
  settle(&fs, opts);
  rep.findings = std::move(fs);
  std::sort(rep.input_errors.begin(), rep.input_errors.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.file, a.line, a.column, a.message) < std::tie(b.file, b.line, b.column, b.message);
  });
  rep.input_errors.erase(std::unique(rep.input_errors.begin(), rep.input_errors.end(),
                                     [](const Diagnostic& a, const Diagnostic& b) {
                                       return a.file == b.file && a.line == b.line && a.message == b.message;
                                     }),
                         rep.input_errors.end());
  return rep;
}

LintReport lint_manifest(const Manifest& m, const std::vector<Target>& targets,
                         const std::vector<fs::path>& extra_includes, LintOptions opts) {
  SourceCache cache;
  std::vector<ProgramVariants> progs;
  std::vector<fs::path> inc = m.include_dirs;
  inc.insert(inc.end(), extra_includes.begin(), extra_includes.end());
  for (const auto& p : m.programs) {
    ProgramVariants pv;
    pv.name = p.name;
    Defines defs = m.defines;
    defs.insert(defs.end(), p.defines.begin(), p.defines.end());
    for (const auto& t : targets.empty() ? m.targets_of(p) : targets) {
      std::vector<Variant> stages;
      for (auto [path, stage] : {std::pair{p.vertex, Stage::Vertex}, std::pair{p.fragment, Stage::Fragment}}) {
        VariantRequest rq{path, stage, t, inc, defs};
        rq.cache = &cache;
        stages.push_back(generate_variant(rq));
      }
      pv.by_target.push_back(std::move(stages));
    }
    progs.push_back(std::move(pv));
  }
  for (const auto& s : m.lint_suppress)
    opts.suppressions.push_back({s.rule, display_path((m.root / s.file).lexically_normal()), s.reason,
                                 m.display, s.line, true});
  return lint_programs(progs, opts);
}

LintReport lint_files(const std::vector<fs::path>& files, const std::vector<Target>& targets,
                      const std::vector<fs::path>& includes, const LintOptions& opts) {
  SourceCache cache;
  std::vector<ProgramVariants> progs;
  for (const auto& f : files) {
    ProgramVariants pv;
    pv.name = f.filename().string();
    fs::path abs = fs::absolute(f).lexically_normal();
    std::string ext = abs.extension().string();
    std::string name = abs.filename().string();
    Stage stage = (ext == ".vert" || ext == ".vs" || name.find(".vert.") != std::string::npos)
                      ? Stage::Vertex : Stage::Fragment;
    Diagnostic err;
    const SourceFile* src = cache.get(abs, &err);
    if (!src) throw InputError{err};
    int ver = 0;
    char prof[16] = "";
    bool complete = std::sscanf(src->text.c_str(), " #version %d %15s", &ver, prof) >= 1;
    bool es = ver == 100 || std::string(prof) == "es";
    for (const auto& t : targets) {
      Variant v;
      if (complete) {
        // A complete shader is linted once, as the target its #version names.
        if (&t != &targets.front()) continue;
        v.target = Target{ver, es, std::string(prof) == "compatibility"};
        v.stage = stage;
        v.text = v.text_plain = src->text;
        int id = v.map.add_file(src->display);
        int lines = static_cast<int>(std::count(src->text.begin(), src->text.end(), '\n')) + 1;
        for (int i = 1; i <= lines; ++i) v.map.append(id, i);
      } else {
        VariantRequest rq{abs, stage, t, includes, {}};
        rq.cache = &cache;
        v = generate_variant(rq);
      }
      pv.by_target.push_back({std::move(v)});
    }
    progs.push_back(std::move(pv));
  }
  return lint_programs(progs, opts);
}

}  // namespace sk::lint
