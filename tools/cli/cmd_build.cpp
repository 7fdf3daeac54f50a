// shadekit build: the main job (see build/package_build.h).
#include <fmt/format.h>

#include <algorithm>

#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "build/package_build.h"
#include "build/program_outputs.h"
#include "cli/commands.h"
#include "common/toml_input.h"
#include "scene/report.h"
#include "validate/mesa_check.h"
#include "web/web_page.h"
#include "watch/build_watch.h"

namespace sk::cli {

namespace fs = std::filesystem;

namespace {

struct BuildArgs {
  std::string manifest = "manifest.toml";
  std::string out = "out";
  std::vector<std::string> targets, defines, includes;
  std::vector<std::string> programs;  // --program: only these of the manifest
  bool depfile = false, spirv = false, no_mesa = false;
  OutputOptions outputs;
  OutputOptions outputs_off;  // --no-*: off even where the manifest turns them on
  std::string scene;  // --scene: build a scene's specialized programs (tools/scene)
  std::string cost = "auto";  // --cost: how formulation costs are measured
  bool bake_constants = false;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // -j
  bool watch = false;  // --watch: rebuild what an edit affects until interrupted (watch/build_watch.h)
  bool list_outputs = false;  // --list-outputs: print the files the build would write, build nothing
  std::string web;  // --web DIR: the viewer page of the ES variants (web/web_page.h) instead of --out
};

// The manifest with only the --program ones (in its order); a name it lacks is a usage error.
Manifest load_selected(const BuildArgs& a) {
  Manifest m = load_manifest(a.manifest);
  if (a.programs.empty()) return m;
  std::string known;
  for (const auto& p : m.programs) known += (known.empty() ? "" : " ") + p.name;
  for (const auto& n : a.programs)
    if (std::none_of(m.programs.begin(), m.programs.end(), [&](const ProgramSpec& p) { return p.name == n; }))
      throw InputError{{m.display, 0, 0, Severity::Error,
                        fmt::format("no program '{}' in the manifest (its programs: {})", n, known), "cli"}};
  std::erase_if(m.programs, [&](const ProgramSpec& p) {
    return std::find(a.programs.begin(), a.programs.end(), p.name) == a.programs.end();
  });
  return m;
}

// The build's options from the command line; the --no-* ones turn the manifest's [build]
// settings off in m.
BuildOptions build_options(const BuildArgs& a, Manifest& m) {
  BuildOptions o;
  o.targets = parse_targets(a.targets);
  o.defines = parse_defines(a.defines);
  for (const auto& i : a.includes) o.include_dirs.push_back(fs::absolute(i));
  o.spirv = a.spirv || m.spirv;
  o.outputs = a.outputs;
  const OutputOptions& off = a.outputs_off;
  m.outputs.uniform_blocks = m.outputs.uniform_blocks && !off.uniform_blocks;
  m.outputs.strip = m.outputs.strip && !off.strip;
  m.outputs.reflection = m.outputs.reflection && !off.reflection;
  m.outputs.header = m.outputs.header && !off.header;
  // Vulkan SPIR-V needs blocks: loose uniforms asked here turn the manifest's Vulkan off too.
  m.outputs.vulkan = m.outputs.vulkan && !off.vulkan && !off.uniform_blocks;
  o.jobs = a.jobs;
  return o;
}

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// --list-outputs: per program a line "# program NAME SETTINGS", then the absolute path of
// every file the build would write (build/program_outputs.h), one a line. SETTINGS hashes all
// a build of that program reads besides its sources: the manifest's tables (the other
// programs' left out, comments and layout ignored: toml++ writes them again), the working
// folder and the options that change what is written or whether it is.
std::string list_outputs(const BuildArgs& a, const Manifest& m, const BuildOptions& o) {
  OutputPlan plan;
  plan.spirv = o.spirv;
  plan.outputs = merged_outputs(m.outputs, o.outputs);
  plan.depfile = a.depfile;
  if (plan.outputs.vulkan && !plan.outputs.uniform_blocks)
    throw InputError{{m.display, 0, 0, Severity::Error,
                      "Vulkan SPIR-V needs the uniform-block build: set uniform_blocks = true in [build] or pass "
                      "--uniform-blocks",
                      "build"}};
  toml::table root = read_toml_file(m.path, m.display, "manifest");
  toml::array tables = *root["program"].as_array();  // load_manifest checked the shapes
  root.erase("program");
  std::ostringstream common;
  common << toml::toml_formatter{root} << "\n";
  common << "cwd " << fs::current_path().generic_string() << "\nmanifest " << m.path.generic_string() << "\nout "
         << absolute_output(a.out).generic_string() << "\ntargets";
  for (const auto& t : o.targets) common << " " << t.name();
  common << "\ndefines";
  for (const auto& [k, v] : o.defines) common << " " << k << "=" << v;
  common << "\ninclude_dirs";
  for (const auto& i : o.include_dirs) common << " " << i.lexically_normal().generic_string();
  const OutputOptions& w = plan.outputs;
  common << fmt::format("\nspirv {} depfile {} mesa {} uniform_blocks {} strip {} reflection {} header {} vulkan {}\n",
                        plan.spirv, plan.depfile, !a.no_mesa, w.uniform_blocks, w.strip, w.reflection, w.header,
                        w.vulkan);
  std::string text;
  for (const auto& p : m.programs) {
    std::ostringstream settings;
    settings << common.str();
    for (const auto& t : tables)
      if (const toml::table* pt = t.as_table(); pt && (*pt)["name"].value_or(std::string()) == p.name)
        settings << toml::toml_formatter{*pt} << "\n";
    text += fmt::format("# program {} {:016x}\n", p.name, fnv1a64(settings.str()));
    const auto& targets = o.targets.empty() ? m.targets_of(p) : o.targets;
    for (const auto& f : planned_program_outputs(a.out, p.name, targets, plan))
      text += absolute_output(f.path).generic_string() + "\n";
  }
  return text;
}

void print_table(const PackageBuild& b, const std::vector<Target>& targets, bool mesa) {
  std::size_t w = 8;
  for (const auto& p : b.programs) w = std::max(w, p.program.size() + 2);
  std::string head = fmt::format("{:<{}}", "program", w);
  for (const auto& t : targets) head += fmt::format("{:<{}}", t.name(), mesa ? 14 : 8);
  std::cout << head << "time\n";
  std::string current;
  std::string row;
  double ms = 0;
  auto flush = [&] {
    if (!current.empty()) std::cout << row << fmt::format("{:.1f} ms\n", ms);
  };
  for (const auto& p : b.programs) {
    if (p.program != current) {
      flush();
      current = p.program;
      row = fmt::format("{:<{}}", p.program, w);
      ms = 0;
    }
    std::string cell = check_name(p.glslang);
    if (mesa) cell += fmt::format("/{}", check_name(p.mesa));
    row += fmt::format("{:<{}}", cell, mesa ? 14 : 8);
    ms += p.milliseconds;
  }
  flush();
  if (mesa) std::cout << "(cells: glslang/Mesa)\n";
}

void print_sizes(const PackageBuild& b) {
  std::cout << "stripped: program target stage  full lines/bytes -> stripped lines/bytes\n";
  for (const auto& z : stage_sizes(b))
    std::cout << fmt::format("  {:<32} {:<6} {:<4}  {:>4} / {:>6} -> {:>4} / {:>6}  ({:.0f} %)\n", z.program,
                             z.target, z.stage, z.full_lines, z.full_bytes, z.lines, z.bytes,
                             100.0 * static_cast<double>(z.bytes) / static_cast<double>(std::max<std::size_t>(z.full_bytes, 1)));
}

}  // namespace

void add_build(CLI::App& app, Common& common, int* exit_code) {
  auto args = std::make_shared<BuildArgs>();
  CLI::App* cmd = app.add_subcommand("build", "Resolve, generate every variant, validate, write DIR/<target>/<program>.<stage>");
  cmd->add_option("--manifest", args->manifest, "Package manifest")->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--target", args->targets, "Target (repeatable); default: the manifest's")->allow_extra_args(false);
  cmd->add_option("--program", args->programs, "Build only this program of the manifest (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("-D", args->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->add_option("-I", args->includes, "Extra include folder (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--depfile", args->depfile, "Write a Makefile-style .d file beside each output");
  cmd->add_flag("--spirv", args->spirv, "Also write SPIR-V (.spv) for targets >= 330");
  cmd->add_flag("--no-mesa", args->no_mesa, "Validate with glslang only");
  CLI::Option* ub = cmd->add_flag("--uniform-blocks", args->outputs.uniform_blocks,
                "std140 uniform blocks for the mirrored state and the package's uniforms (core 1.40+, ES 3.00+)");
  CLI::Option* st = cmd->add_flag("--strip", args->outputs.strip, "Write each stage with only what main() reaches (validated again)");
  CLI::Option* rf = cmd->add_flag("--reflect", args->outputs.reflection, "Write <target>/<program>.reflect.json (docs/reflection.md)");
  CLI::Option* hd = cmd->add_flag("--header", args->outputs.header, "Write include/<program>.h, a C++17 header (docs/engine-outputs.md)");
  CLI::Option* vk = cmd->add_flag("--vulkan", args->outputs.vulkan,
                "Also write <program>.<stage>.vk.spv, SPIR-V for Vulkan 1.0, for core targets >= 420 (needs uniform blocks)");
  cmd->add_flag("--no-uniform-blocks", args->outputs_off.uniform_blocks, "Loose uniforms even if the manifest asks for blocks (and so no Vulkan SPIR-V)")->excludes(ub);
  cmd->add_flag("--no-strip", args->outputs_off.strip, "Full stages even if the manifest asks for stripped ones")->excludes(st);
  cmd->add_flag("--no-reflect", args->outputs_off.reflection, "No reflection JSON even if the manifest asks for it")->excludes(rf);
  cmd->add_flag("--no-header", args->outputs_off.header, "No C++ header even if the manifest asks for it")->excludes(hd);
  cmd->add_flag("--no-vulkan", args->outputs_off.vulkan, "No Vulkan SPIR-V even if the manifest asks for it")->excludes(vk);
  CLI::Option* wa = cmd->add_flag("--watch", args->watch,
                "After building, rebuild the programs an edit affects, until SIGINT/SIGTERM (docs/api.md)");
  cmd->add_option("-j,--jobs", args->jobs, "Programs validated at once (default: the core count; 1: one at a time)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::Option* sc = cmd->add_option("--scene", args->scene, "Build the specialized programs of a scene.toml (docs/scenes.md)");
  cmd->add_flag("--bake-constants", args->bake_constants, "With --scene: fold fixed parameter values in as constants");
  cmd->add_option("--cost", args->cost,
                  "With --scene: formulation cost by callgrind instructions (deterministic), wall-clock ns, or auto "
                  "(callgrind when valgrind is here)")
      ->check(CLI::IsMember({"auto", "callgrind", "wall"}))
      ->capture_default_str();
  cmd->add_flag("--list-outputs", args->list_outputs,
                "Build and validate nothing (only the manifest is read): print the files this build would write, "
                "per program a line '# program NAME SETTINGS' then one absolute path a line (.d files with "
                "--depfile). SETTINGS, 16 hex digits, changes with the manifest's tables (the other programs' "
                "aside), the working folder and the options (docs/cmake.md)")
      ->excludes(sc)
      ->excludes(wa);
  CLI::Option* web = cmd->add_option("--web", args->web,
                                     "Write the viewer page of the 100es and 300es variants into this folder instead "
                                     "of the build outputs (docs/web-viewer.md)");
  web->excludes(sc)->excludes(wa)->excludes("--list-outputs")->excludes("--target")->excludes(st)->excludes(ub)
      ->excludes(hd)->excludes(vk)->excludes(rf)->excludes("--depfile")->excludes("--spirv");
  cmd->callback([args, &common, exit_code] {
    if (!args->scene.empty()) {
      SceneBuildOptions so;
      so.root = fs::exists(args->manifest) ? fs::absolute(args->manifest).parent_path() : fs::current_path();
      so.out = args->out;
      so.bake_constants = args->bake_constants;
      so.shadekit = fs::read_symlink("/proc/self/exe");  // run under valgrind for callgrind costs
      so.cost = args->cost == "callgrind" ? CostMeasure::Callgrind
                : args->cost == "wall"    ? CostMeasure::Wall
                                          : CostMeasure::Auto;
      std::unique_ptr<MesaValidator> mesa;
      MesaOptions mo;
      mo.count_nir = true;  // the report's NIR instruction counts
      if (!args->no_mesa) so.mesa = (mesa = std::make_unique<MesaValidator>(mo)).get();
      SceneBuild sb = build_scene(args->scene, so);
      std::string err;
      bool wrote = sb.ok() && write_scene(sb, args->out, &err);
      if (sb.ok() && !wrote) sb.diags.push_back({"", 0, 0, Severity::Error, err, "output"});
      if (common.format == Format::Json) {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(format_json(sb.diags));
        j["written"] = wrote;
        j["figures_cached"] = sb.cache_hits;
        j["figures_measured"] = sb.cache_misses;
        std::cout << j.dump(2) << "\n";
      } else {
        print_diagnostics(sb.diags, common.format);
        if (sb.ok()) std::cout << report_table(sb);
        std::cout << (wrote ? fmt::format("wrote {}/ (figures: {} cached, {} measured)\n", args->out, sb.cache_hits,
                                          sb.cache_misses)
                            : std::string("nothing written (errors above)\n"));
      }
      // A broken scene file (syntax, unknown model, range, budget) is an input error: 2.
      bool input_error = std::any_of(sb.diags.begin(), sb.diags.end(), [](const Diagnostic& d) {
        return d.severity == Severity::Error && d.origin == "scene";
      });
      *exit_code = input_error ? 2 : wrote ? exit_code_for(sb.diags) : 1;
      return;
    }
    if (!args->web.empty()) {
      // The page's variants: loose uniforms (WebGL 1 has no blocks), the full stages, nothing else.
      args->targets = {"100es", "300es"};
      args->outputs_off.uniform_blocks = args->outputs_off.strip = args->outputs_off.reflection = true;
      args->outputs_off.header = args->outputs_off.vulkan = true;
    }
    Manifest m = load_selected(*args);
    BuildOptions o = build_options(*args, m);
    if (args->list_outputs) {
      std::cout << list_outputs(*args, m, o) << std::flush;
      return;
    }
    std::unique_ptr<MesaValidator> mesa;
    if (!args->no_mesa) {
      mesa = std::make_unique<MesaValidator>();
      o.mesa = mesa.get();
    }
    if (args->watch) install_stop_signals();  // before anything is written
    PackageBuild b = build_package(m, o);
    std::string err;
    bool wrote = false;
    if (!args->web.empty()) {
      OutputFiles files;
      // Each uber-program's diffuse x specular pairs as specialized programs, for the page's toggle.
      PackageBuild sp;
      if (b.ok()) {
        sp = build_package(web_specializations(b, m), o);
        b.diags.insert(b.diags.end(), sp.diags.begin(), sp.diags.end());
      }
      wrote = b.ok() && web_viewer_files(b, m, &sp, &files, &err);
      for (auto& f : files) f.first = fs::path(args->web) / f.first;
      wrote = wrote && write_output_folder(args->web, files, 1, &err);
    } else {
      wrote = b.ok() && write_package(b, args->out, args->depfile, &err);
    }
    const std::string written = args->web.empty() ? args->out : args->web;
    if (b.ok() && !wrote) b.diags.push_back({"", 0, 0, Severity::Error, err, "output"});
    const auto& targets = o.targets.empty() ? m.targets : o.targets;
    if (common.format == Format::Json) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(format_json(b.diags));
      auto res = nlohmann::ordered_json::array();
      for (const auto& p : b.programs)
        res.push_back({{"program", p.program}, {"target", p.target.name()},
                       {"glslang", check_name(p.glslang)}, {"mesa", check_name(p.mesa)},
                       {"mesa_note", p.mesa_note}, {"ms", p.milliseconds}});
      j["results"] = std::move(res);
      if (b.outputs.strip) {
        auto sizes = nlohmann::ordered_json::array();
        for (const auto& z : stage_sizes(b))
          sizes.push_back({{"program", z.program}, {"target", z.target}, {"stage", z.stage},
                           {"full_bytes", z.full_bytes}, {"full_lines", z.full_lines},
                           {"bytes", z.bytes}, {"lines", z.lines}});
        j["sizes"] = std::move(sizes);
      }
      j["written"] = wrote;
      std::cout << j.dump(2) << "\n";
    } else {
      print_diagnostics(b.diags, common.format);
      print_table(b, targets, mesa != nullptr);
      if (b.ok() && b.outputs.strip) print_sizes(b);
      if (mesa && !b.mesa_renderer.empty()) std::cout << "Mesa: " << b.mesa_renderer << "\n";
      std::cout << (wrote ? fmt::format("wrote {}/{}\n", written, args->web.empty() ? "" : "index.html")
                          : std::string("nothing written (errors above)\n"));
    }
    *exit_code = wrote ? exit_code_for(b.diags) : 1;
    if (args->watch)
      *exit_code = run_build_watch(m, o, {args->manifest, args->out, args->depfile, common.format == Format::Json});
  });
}

}  // namespace sk::cli
