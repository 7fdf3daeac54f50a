// shadekit lint: numeric-hazard, portability and hygiene rules (see docs/lint.md).
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.h"
#include "lint/lint.h"

namespace sk::cli {

namespace fs = std::filesystem;

void add_lint(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string manifest, format;
    std::vector<std::string> files, includes, targets, rules;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("lint", "Numeric-hazard, portability and hygiene rules over every variant");
  cmd->add_option("FILE", a->files, "Stage sources (default: every program of the manifest)");
  cmd->add_option("--manifest", a->manifest, "Package manifest (default ./manifest.toml)");
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("--target", a->targets, "Target (repeatable; default: the manifest's)")->allow_extra_args(false);
  cmd->add_option("--format", a->format, "text, json or sarif")
      ->check(CLI::IsMember({"text", "json", "sarif"}, CLI::ignore_case));
  cmd->add_option("--rule", a->rules, "ID=off|warn|error (repeatable)")->allow_extra_args(false);
  cmd->callback([a, &common, exit_code] {
    if (!a->files.empty() && !a->manifest.empty())
      throw InputError{{"", 0, 0, Severity::Error, "lint: give --manifest or FILEs, not both", "cli"}};
    std::vector<Target> targets = parse_targets(a->targets);
    std::vector<fs::path> inc;
    for (const auto& i : a->includes) inc.push_back(fs::absolute(i));
    lint::LintOptions opts;
    auto set_level = [&](const std::string& id, const std::string& lv, const std::string& where) {
      lint::Level l;
      if (!lint::find_rule(id))
        throw InputError{{where, 0, 0, Severity::Error, fmt::format("lint: unknown rule '{}'", id), "cli"}};
      if (!lint::parse_level(lv, &l))
        throw InputError{{where, 0, 0, Severity::Error,
                          fmt::format("lint: level of '{}' must be off, warn or error", id), "cli"}};
      opts.levels[id] = l;
    };
    lint::LintReport rep;
    if (a->files.empty()) {
      Manifest m = load_manifest(a->manifest.empty() ? "manifest.toml" : a->manifest);
      for (const auto& [id, lv] : m.lint_rules) set_level(id, lv, m.display);
      for (const auto& r : a->rules) {
        auto eq = r.find('=');
        set_level(r.substr(0, eq), eq == std::string::npos ? "" : r.substr(eq + 1), "");
      }
      for (const auto& s : m.lint_suppress)
        if (!lint::find_rule(s.rule))
          throw InputError{{m.display, s.line, 0, Severity::Error,
                            fmt::format("lint: suppression of unknown rule '{}'", s.rule), "manifest"}};
      rep = lint::lint_manifest(m, targets, inc, opts);
    } else {
      for (const auto& r : a->rules) {
        auto eq = r.find('=');
        set_level(r.substr(0, eq), eq == std::string::npos ? "" : r.substr(eq + 1), "");
      }
      std::vector<fs::path> files(a->files.begin(), a->files.end());
      std::vector<fs::path> dirs = module_include_dirs(a->includes);
      rep = lint::lint_files(files,
                             targets.empty() ? parse_targets({"120", "330", "450", "100es", "300es"}) : targets,
                             dirs, opts);
    }
    std::string format = a->format.empty() ? (common.format == Format::Json ? "json" : "text") : a->format;
    for (auto& ch : format) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (format == "sarif") std::cout << lint::format_sarif(rep);
    else if (format == "json") std::cout << lint::format_json(rep);
    else {
      std::cout << lint::format_text(rep);
      std::cerr << fmt::format("{} error(s), {} warning(s)\n", rep.errors(), rep.warnings());
    }
    *exit_code = !rep.input_errors.empty() ? 2 : rep.errors() > 0 ? 1 : 0;
  });
}

}  // namespace sk::cli
