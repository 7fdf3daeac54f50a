// shadekit lint: numeric-hazard, portability and package-hygiene rules over every generated
// variant of a program, reported once at the original module:line:col.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "generate/variant.h"
#include "manifest/manifest.h"

namespace sk::lint {

enum class Level { Off, Warning, Error };
const char* level_name(Level l);  // "off", "warning", "error"

struct RuleInfo {
  const char* id;
  Level level;         // default
  const char* group;   // numeric, portability, hygiene, lint
  const char* summary; // one line: what it finds
  const char* hint;    // how to fix it
};

const std::vector<RuleInfo>& rules();
const RuleInfo* find_rule(const std::string& id);

struct Finding {
  std::string rule;
  Level level = Level::Warning;  // after overrides
  std::string file;              // display path of the module
  int line = 0, column = 0;
  std::string message;
};

struct Suppression {
  std::string rule;
  std::string file;    // display path (manifest: relative to its folder, matched against file)
  std::string reason;
  std::string where_file;  // where the suppression itself is written
  int where_line = 0;
  bool from_manifest = false;
};

struct LintOptions {
  std::map<std::string, Level> levels;  // rule id -> level (manifest, then --rule)
  std::vector<Suppression> suppressions;  // manifest suppressions
};

// One program (vertex + fragment, or one stage alone) in every target it is built for.
struct ProgramVariants {
  std::string name;
  std::vector<std::vector<Variant>> by_target;  // per target: its stages
};

struct LintReport {
  std::vector<Finding> findings;  // sorted by file, line, column, rule; each once
  std::vector<Diagnostic> input_errors;  // variants that do not resolve
  int errors() const;
  int warnings() const;
};

LintReport lint_programs(const std::vector<ProgramVariants>& programs, const LintOptions& opts);

// Every program of the manifest x its targets (or `targets` when not empty).
LintReport lint_manifest(const Manifest& m, const std::vector<Target>& targets,
                         const std::vector<std::filesystem::path>& extra_includes,
                         LintOptions opts);

// Files as single stages (stage from the name, else fragment), for each target.
LintReport lint_files(const std::vector<std::filesystem::path>& files,
                      const std::vector<Target>& targets,
                      const std::vector<std::filesystem::path>& includes, const LintOptions& opts);

// Parses "off", "warn", "warning", "error"; false for anything else.
bool parse_level(const std::string& s, Level* out);

std::string format_text(const LintReport& r);
std::string format_json(const LintReport& r);
std::string format_sarif(const LintReport& r);

}  // namespace sk::lint
