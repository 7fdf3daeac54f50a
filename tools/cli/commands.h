// The shadekit subcommands. Each registers itself on the CLI11 app and returns its exit
// code through *exit_code: 0 clean, 1 diagnostics with errors, 2 usage or input errors.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "manifest/manifest.h"
#include "gl/context.h"

namespace sk::cli {

enum class Format { Text, Json };

struct Common {
  Format format = Format::Text;
};

void add_build(CLI::App& app, Common& common, int* exit_code);
void add_preprocess(CLI::App& app, Common& common, int* exit_code);
void add_validate(CLI::App& app, Common& common, int* exit_code);
void add_bench(CLI::App& app, Common& common, int* exit_code);
void add_eval(CLI::App& app, Common& common, int* exit_code);
void add_test(CLI::App& app, Common& common, int* exit_code);
void add_lint(CLI::App& app, Common& common, int* exit_code);
void add_render(CLI::App& app, Common& common, int* exit_code);
void add_albedo(CLI::App& app, Common& common, int* exit_code);
void add_errmap(CLI::App& app, Common& common, int* exit_code);

// -I folders plus the bundled manifest's include_dirs when ./manifest.toml exists.
std::vector<std::filesystem::path> module_include_dirs(const std::vector<std::string>& includes);
// "osmesa", "egl", or (where browser_ok: test, eval) "browser" once Chromium is found.
gl::Backend parse_backend(const std::string& b, bool browser_ok = false);

// --target and -D values; throw InputError (exit 2) on a bad one.
std::vector<Target> parse_targets(const std::vector<std::string>& names);
Defines parse_defines(const std::vector<std::string>& args);

// Prints diagnostics to stderr, GCC style (text) or nothing (json: the caller embeds them).
void print_diagnostics(const std::vector<Diagnostic>& ds, Format f);
// Exit code for a finished command.
inline int exit_code_for(const std::vector<Diagnostic>& ds) { return has_errors(ds) ? 1 : 0; }

}  // namespace sk::cli
