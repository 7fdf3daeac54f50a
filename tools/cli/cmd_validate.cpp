// shadekit validate: validate stage files for targets with glslang and Mesa. One vertex and
// one fragment file are linked as a program; other files are checked stage by stage.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "build/package_build.h"
#include "cli/commands.h"
#include "cli/stage_input.h"
#include "validate/mesa_check.h"

namespace sk::cli {

namespace fs = std::filesystem;

void add_validate(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::vector<std::string> files, targets, includes, defines;
    std::string stage;
    bool no_mesa = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("validate", "Validate shader files (version-neutral or complete)");
  cmd->add_option("FILE", a->files, "Stage sources")->required();
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->add_option("--target", a->targets, "Target (repeatable; default 120 330 450 100es 300es)")->allow_extra_args(false);
  cmd->add_option("--stage", a->stage, "vert or frag (default: from each file name)");
  cmd->add_flag("--no-mesa", a->no_mesa, "Validate with glslang only");
  cmd->callback([a, &common, exit_code] {
    std::vector<Target> targets = parse_targets(
        a->targets.empty() ? std::vector<std::string>{"120", "330", "450", "100es", "300es"} : a->targets);
    Defines defines = parse_defines(a->defines);
    std::vector<fs::path> inc;
    for (const auto& i : a->includes) inc.push_back(fs::absolute(i));
    std::unique_ptr<MesaValidator> mesa;
    if (!a->no_mesa) mesa = std::make_unique<MesaValidator>();

    struct In { fs::path path; Stage stage; std::optional<SourceFile> complete; std::optional<Target> target; };
    std::vector<In> ins;
    std::vector<Diagnostic> diags;
    for (const auto& f : a->files) {
      In in{fs::absolute(f), stage_of(f, a->stage), std::nullopt, std::nullopt};
      Diagnostic err;
      auto src = read_source(in.path, &err);
      if (!src) throw InputError{err};
      in.target = complete_shader_target(src->text);
      if (in.target) in.complete = std::move(src);
      ins.push_back(std::move(in));
    }
    bool link = ins.size() == 2 && ins[0].stage != ins[1].stage;
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    auto run = [&](std::vector<const In*> group, const Target& t) {
      ProgramBuild pb;
      pb.program = fs::path(group.front()->path).filename().string();
      pb.target = t;
      std::vector<Variant> vs;
      for (const In* in : group) {
        if (in->complete) {
          vs.push_back(variant_from_complete(*in->complete, in->stage, t));
        } else {
          VariantRequest rq{in->path, in->stage, t, inc, defines};
          vs.push_back(generate_variant(rq));
        }
        diags.insert(diags.end(), vs.back().diags.begin(), vs.back().diags.end());
      }
      bool ok = true;
      for (const auto& v : vs) ok = ok && v.ok();
      std::string status = "FAIL";
      if (ok) {
        std::vector<Diagnostic> vd;
        pb.stages = std::move(vs);
        validate_program(pb, false, mesa.get(), &vd);
        ok = !has_errors(vd);
        diags.insert(diags.end(), vd.begin(), vd.end());
        status = fmt::format("glslang {}, Mesa {}{}", check_name(pb.glslang), check_name(pb.mesa),
                             pb.mesa == Check::Skipped && !pb.mesa_note.empty() ? " (" + pb.mesa_note + ")" : "");
      }
      std::string label = pb.program + (group.size() == 2 ? " + " + group[1]->path.filename().string() : "");
      // In JSON mode stdout carries one JSON document: the results go into it.
      if (common.format == Format::Json)
        results.push_back({{"target", t.name()}, {"program", label}, {"glslang", check_name(pb.glslang)},
                           {"mesa", check_name(pb.mesa)}, {"mesa_note", pb.mesa_note}});
      else
        std::cout << fmt::format("{:<8} {:<40} {}\n", t.name(), label, status);
    };
    for (const auto& t : targets) {
      auto usable = [&](const In& in) { return !in.target || *in.target == t; };
      if (link && usable(ins[0]) && usable(ins[1])) {
        run({&ins[0], &ins[1]}, t);
      } else {
        for (const auto& in : ins)
          if (usable(in)) run({&in}, t);
      }
    }
    if (common.format == Format::Json) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(format_json(diags));
      j["results"] = std::move(results);
      std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    }
    print_diagnostics(diags, common.format);
    *exit_code = exit_code_for(diags);
  });
}

}  // namespace sk::cli
