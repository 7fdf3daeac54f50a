// Shared by the lint rule files: the per-variant context and the finding sink.
#pragma once
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "lint/lint.h"

#include <glslang/Include/Common.h>

namespace glslang {
class TIntermediate;
}  // namespace glslang

namespace sk::lint {

// One line of user code (not the prelude) that the preprocessor keeps for this variant.
struct ActiveLine {
  int out_line;      // physical line in Variant::text_plain (1-based)
  std::string file;  // module display path
  int line;          // line in that module
  std::string text;
};

// Collects findings. "Candidates" are findings that hold only when they hold in every
// variant that sees the location (unused-*): the driver keeps those seen unused everywhere.
class Sink {
 public:
  void add(const std::string& rule, const std::string& file, int line, int col, std::string msg);
  void candidate(const std::string& rule, const std::string& file, int line, int col,
                 std::string msg, bool holds);
  const std::vector<Finding>& raw() const { return raw_; }
  std::vector<Finding> settled_candidates() const;

 private:
  std::vector<Finding> raw_;
  std::map<std::tuple<std::string, std::string, int, int>, std::pair<Finding, bool>> cands_;
};

struct StageCtx {
  const Variant* v = nullptr;
  glslang::TIntermediate* ast = nullptr;  // null when glslang rejects the variant
  std::vector<ActiveLine> lines;          // active user lines, in order
  std::set<std::pair<std::string, int>>* legacy_lines = nullptr;  // active in 120 / 100es
  std::vector<Finding>* legacy_candidates = nullptr;  // need a legacy variant to hold
  Sink* sink = nullptr;
  const std::set<std::string>* frag_inputs = nullptr;  // vertex stage: the fragment's inputs
  bool is_prelude(const std::string& file) const { return file.rfind("<shadekit prelude", 0) == 0; }
  // Maps a glslang location; false for the prelude or an unknown line.
  bool locate(const glslang::TSourceLoc& loc, std::string* file, int* line) const;
  void report(const std::string& rule, const glslang::TSourceLoc& loc, std::string msg) const;
  void candidate(const std::string& rule, const glslang::TSourceLoc& loc, std::string msg,
                 bool holds) const;
  // glslang puts a call at its ')': report at the function name instead.
  void report_call(const std::string& rule, const glslang::TSourceLoc& loc, const std::string& fn,
                   std::string msg) const;
  const ActiveLine* physical(int out_line) const;
  // Linker objects carry no location: the first active user line naming `name`.
  bool find_decl(const std::string& name, std::string* file, int* line, int* col) const;
};

// source_scan.cpp: the active user lines (evaluating #if with the variant's macros).
std::vector<ActiveLine> active_lines(const Variant& v);
// Identifier tokens of one line outside comments and strings: (column 1-based, name).
std::vector<std::pair<int, std::string>> identifiers(const std::string& line, bool* in_comment);

// Rule passes.
void numeric_rules(const StageCtx& c);       // ast_numeric.cpp
void portability_rules(const StageCtx& c);   // ast_portability.cpp
void es100_rules(const StageCtx& c);         // ast_es100.cpp (GLSL ES 1.00 Appendix A)
void usage_rules(const StageCtx& c);         // ast_usage.cpp (uninitialized, unused)
void text_rules(const StageCtx& c);          // rules_text.cpp (deprecated, precision, hygiene)
std::set<std::string> stage_inputs(glslang::TIntermediate* ast);
std::vector<std::pair<std::string, glslang::TSourceLoc>> declared_uniforms(glslang::TIntermediate* ast);

// suppress.cpp: in-source suppressions of the files seen, then filtering.
std::vector<Suppression> source_suppressions(const std::vector<ActiveLine>& lines,
                                             std::vector<Finding>* bad);
void apply_suppressions(std::vector<Finding>* findings, const std::vector<Suppression>& sups);

}  // namespace sk::lint
