#include "strip/strip.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "generate/line_writer.h"
#include "strip/ast_reach.h"
#include "strip/text_items.h"

namespace sk {

namespace {

using strip::AstFacts;
using strip::Directive;
using strip::Item;
using strip::ItemKind;
using strip::TextModel;

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    std::size_t nl = s.find('\n', pos);
    if (nl == std::string::npos) nl = s.size();
    out.push_back(s.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return out;
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool intersects(const std::vector<std::string>& names, const std::set<std::string>& set) {
  for (const auto& n : names)
    if (set.count(n)) return true;
  return false;
}

// What stays: items and directives of the text model, decided from the AST's call graph
// and references, then grown to a fixpoint over the identifiers of what is kept (macros,
// folded constants, struct types and global initializers leave no AST reference).
class Selection {
 public:
  Selection(const TextModel& m, const AstFacts& ast, const std::vector<int>& line_file)
      : m_(m), ast_(ast), item_kept_(m.items.size(), false), dir_kept_(m.directives.size(), false),
        fn_kept_(ast.functions.size(), false) {
    for (std::size_t i = 0; i < ast.functions.size(); ++i) {
      by_mangled_[ast.functions[i].mangled].push_back(i);
      by_name_[ast.functions[i].name].push_back(i);
    }
    for (std::size_t d = 0; d < m.directives.size(); ++d) {
      const Directive& dir = m.directives[d];
      bool from_prelude = line_file[static_cast<std::size_t>(dir.first_line - 1)] == 0;
      // The resolver already chose the live branch of every #if in the modules; the
      // prelude's (GL_FRAGMENT_PRECISION_HIGH) are for the compiler to decide.
      if (strip::is_conditional(dir.name)) dir_kept_[d] = from_prelude;
      else dir_kept_[d] = dir.name != "define" && dir.name != "undef";
    }
  }

  // Fills in the selection; false with *why when an AST function has no place in the text.
  bool run(std::string* why) {
    std::vector<int> fn_item(ast_.functions.size(), -1);
    std::vector<bool> item_has_fn(m_.items.size(), false);
    for (std::size_t f = 0; f < ast_.functions.size(); ++f) {
      const auto& af = ast_.functions[f];
      for (std::size_t i = 0; i < m_.items.size() && fn_item[f] < 0; ++i) {
        const Item& it = m_.items[i];
        if (it.kind == ItemKind::Function && it.first_line <= af.line && af.line <= it.last_line && it.name == af.name)
          fn_item[f] = static_cast<int>(i);
      }
      if (fn_item[f] < 0) {
        *why = fmt::format("the definition of '{}' (line {} of the stage) is not where glslang saw it", af.name, af.line);
        return false;
      }
      item_has_fn[static_cast<std::size_t>(fn_item[f])] = true;
    }
    for (const auto& [name, fs] : by_name_)
      if (name == "main") add_roots(fs);
    for (std::size_t i = 0; i < m_.items.size(); ++i) {
      const Item& it = m_.items[i];
      // A function-like item glslang did not report, and anything unrecognised: kept.
      if (it.kind == ItemKind::Precision || (it.kind == ItemKind::Function && !item_has_fn[i]) ||
          (it.kind == ItemKind::Statement && it.declared.empty() && !is_prototype(it)))
        item_kept_[i] = true;
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t f = 0; f < fn_item.size(); ++f)
        if (fn_kept_[f]) item_kept_[static_cast<std::size_t>(fn_item[f])] = true;
      std::set<std::string> refs, all_ids, decl_ids, init_ids;
      for (std::size_t f = 0; f < fn_kept_.size(); ++f)
        if (fn_kept_[f]) refs.insert(ast_.functions[f].names.begin(), ast_.functions[f].names.end());
      for (std::size_t i = 0; i < m_.items.size(); ++i) {
        if (!item_kept_[i]) continue;
        const Item& it = m_.items[i];
        all_ids.insert(it.identifiers.begin(), it.identifiers.end());
        if (it.kind != ItemKind::Function || !item_has_fn[i]) {
          decl_ids.insert(it.identifiers.begin(), it.identifiers.end());
          init_ids.insert(it.identifiers.begin(), it.identifiers.end());
        }
      }
      for (std::size_t d = 0; d < m_.directives.size(); ++d)
        if (dir_kept_[d]) {
          all_ids.insert(m_.directives[d].identifiers.begin(), m_.directives[d].identifiers.end());
          decl_ids.insert(m_.directives[d].identifiers.begin(), m_.directives[d].identifiers.end());
        }
      for (std::size_t i = 0; i < m_.items.size(); ++i) {
        if (item_kept_[i]) continue;
        const Item& it = m_.items[i];
        bool keep = false;
        switch (it.kind) {
          case ItemKind::Statement:
            keep = !is_prototype(it) &&
                   (intersects(it.declared, refs) || intersects(it.declared, ast_.outputs) ||
                    intersects(it.declared, decl_ids) || (it.is_const && intersects(it.declared, all_ids)));
            break;
          case ItemKind::Block:
            keep = refs.count(it.name) || ast_.outputs.count(it.name) || decl_ids.count(it.name) ||
                   intersects(it.declared, refs) || intersects(it.declared, ast_.outputs) ||
                   intersects(it.declared, decl_ids);
            break;
          case ItemKind::Struct:
            keep = refs.count(it.name) || all_ids.count(it.name) || intersects(it.declared, refs) ||
                   intersects(it.declared, decl_ids);
            break;
          case ItemKind::Function:
            // Called from a global initializer (desktop GLSL allows that), which is outside
            // every function of the call graph.
            if (init_ids.count(it.name) && by_name_.count(it.name)) changed = add_roots(by_name_.at(it.name)) || changed;
            break;
          case ItemKind::Precision: break;
        }
        if (keep) item_kept_[i] = changed = true;
      }
      for (std::size_t d = 0; d < m_.directives.size(); ++d)
        if (!dir_kept_[d] && !m_.directives[d].macro.empty() && all_ids.count(m_.directives[d].macro))
          dir_kept_[d] = changed = true;
    }
    // Prototypes go with their functions (any overload of the name kept keeps them).
    std::set<std::string> kept_names;
    for (std::size_t f = 0; f < fn_kept_.size(); ++f)
      if (fn_kept_[f]) kept_names.insert(ast_.functions[f].name);
    for (std::size_t i = 0; i < m_.items.size(); ++i)
      if (is_prototype(m_.items[i])) item_kept_[i] = kept_names.count(m_.items[i].name) > 0;
    return true;
  }

  bool item_kept(std::size_t i) const { return item_kept_[i]; }
  bool directive_kept(std::size_t d) const { return dir_kept_[d]; }

 private:
  bool is_prototype(const Item& it) const {
    return it.kind == ItemKind::Statement && it.declared.empty() && !it.name.empty() && by_name_.count(it.name);
  }

  // Marks functions and everything they call; true when something new was marked.
  bool add_roots(const std::vector<std::size_t>& roots) {
    bool added = false;
    std::deque<std::size_t> q(roots.begin(), roots.end());
    while (!q.empty()) {
      std::size_t f = q.front();
      q.pop_front();
      if (fn_kept_[f]) continue;
      fn_kept_[f] = added = true;
      for (const auto& c : ast_.functions[f].calls)
        if (auto it = by_mangled_.find(c); it != by_mangled_.end()) q.insert(q.end(), it->second.begin(), it->second.end());
    }
    return added;
  }

  const TextModel& m_;
  const AstFacts& ast_;
  std::vector<bool> item_kept_, dir_kept_, fn_kept_;
  std::map<std::string, std::vector<std::size_t>> by_mangled_, by_name_;
};

// Per line of the text: what stays of it (empty: the line goes).
std::vector<std::string> kept_text(const TextModel& m, const Selection& sel, const std::vector<int>& line_file) {
  std::vector<char> mask(m.code.size(), 0);
  for (std::size_t i = 0; i < m.items.size(); ++i)
    if (sel.item_kept(i))
      for (std::size_t c = m.items[i].begin; c < m.items[i].end; ++c) mask[c] = 1;
  std::vector<std::string> out(m.lines.size());
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    const std::string& l = m.lines[i];
    if (int d = m.directive_of[i]; d >= 0) {
      if (sel.directive_kept(static_cast<std::size_t>(d))) out[i] = trim(l);
      continue;
    }
    std::string s = l;
    for (std::size_t c = 0; c < s.size(); ++c)
      if (!mask[m.line_start[i] + c]) s[c] = ' ';
    std::string body = trim(s);
    if (!body.empty()) out[i] = l.substr(0, l.find_first_not_of(" \t")) + body;
  }
  // A prelude #if group left with nothing inside goes too.
  struct Group {
    std::vector<std::size_t> lines;
    int content = 0;
  };
  std::vector<Group> open;
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    if (out[i].empty()) continue;
    int d = m.directive_of[i];
    const std::string* name = d >= 0 ? &m.directives[static_cast<std::size_t>(d)].name : nullptr;
    if (!name || !strip::is_conditional(*name) || line_file[i] != 0) {
      if (!open.empty()) ++open.back().content;
      continue;
    }
    if (*name == "if" || *name == "ifdef" || *name == "ifndef") open.push_back({{i}, 0});
    else if (!open.empty()) open.back().lines.push_back(i);
    if (*name != "endif" || open.empty()) continue;
    Group g = open.back();
    open.pop_back();
    if (g.content == 0) for (std::size_t l : g.lines) out[l].clear();
    else if (!open.empty()) open.back().content += g.content;
  }
  return out;
}

}  // namespace

StripOutcome strip_variant(const Variant& full) {
  StripOutcome out;
  out.variant = full;
  const std::string label = full.map.files().size() > 1 ? full.map.files()[1] : "<stage>";
  auto fail = [&](std::string msg) {
    out.diags.push_back({label, 0, 0, Severity::Error, "cannot strip the " + full.target.name() + " " +
                         stage_name(full.stage) + " stage: " + std::move(msg), "strip"});
    return out;
  };
  if (!full.ok()) return fail("the variant has errors");
  const std::vector<std::string> text = split_lines(full.text), plain = split_lines(full.text_plain);
  if (text.size() != plain.size() || static_cast<int>(plain.size()) != full.map.output_lines())
    return fail("text, text_plain and the line map disagree on the number of lines");

  // Each line's origin as map indices; the generated text is file 0, as the generator has it.
  std::map<std::string, int> file_index;
  for (std::size_t i = 0; i < full.map.files().size(); ++i) file_index.emplace(full.map.files()[i], static_cast<int>(i));
  std::vector<int> line_file, line_no;
  std::size_t first_directive = plain.size();
  for (std::size_t i = 0; i < plain.size(); ++i) {
    std::optional<SourceLoc> loc = full.map.lookup(static_cast<int>(i) + 1);
    if (!loc) return fail(fmt::format("the line map has no origin for line {}", i + 1));
    line_file.push_back(file_index.at(loc->file));
    line_no.push_back(loc->line);
    if (first_directive == plain.size() && line_file.back() == 0 && plain[i].empty() && text[i].starts_with("#line "))
      first_directive = i;
  }

  AstFacts ast = strip::ast_facts(full.target, full.stage, full.text_plain, full.map, label);
  if (!ast.parsed) {
    out.diags = ast.diags;
    return fail("glslang rejects the full stage");
  }
  TextModel model = strip::parse_text(plain);
  Selection sel(model, ast, line_file);
  std::string why;
  if (!sel.run(&why)) return fail(why);
  std::vector<std::string> kept = kept_text(model, sel, line_file);

  Variant v = full;
  v.text.clear();
  v.text_plain.clear();
  v.map = LineMap();
  for (const auto& f : full.map.files()) v.map.add_file(f);
  LineWriter w(&v, 0);
  // The prelude's declarations that stay (precision, struct types, uniforms, blocks,
  // outputs) have no source lines to keep apart: each is written on one line, a struct or a
  // block with its members, so a stage's own code is most of what it reads.
  std::string run;
  int depth = 0;
  auto flush = [&] {
    if (!run.empty()) w.generated(run);
    run.clear();
    depth = 0;
  };
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (kept[i].empty()) continue;
    if (line_file[i] == 0 && model.directive_of[i] < 0) {
      const std::string t = trim(kept[i]);
      run += (run.empty() ? "" : " ") + t;
      depth += static_cast<int>(std::count(t.begin(), t.end(), '{') - std::count(t.begin(), t.end(), '}'));
      if (depth <= 0 && !t.empty() && t.back() == ';') flush();
      continue;
    }
    flush();
    if (line_file[i] == 0) w.generated(kept[i]);
    else if (i < first_directive) w.source(line_file[i], line_no[i], kept[i]);  // hoisted #extension
    else w.numbered(line_file[i], line_no[i], kept[i]);
  }
  flush();

  // The stripped stage must still compile; if it does not, that is a bug here, and the
  // full stage is handed back with the reason.
  AstFacts check = strip::ast_facts(v.target, v.stage, v.text_plain, v.map, label);
  if (!check.parsed) {
    out.diags = check.diags;
    for (auto& d : out.diags) d.message = "stripped: " + d.message;
    return fail("the stripped stage does not compile");
  }
  out.variant = std::move(v);
  return out;
}

}  // namespace sk
