// shadekit preprocess: print the flattened source of one stage for one target.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/stage_input.h"

namespace sk::cli {

namespace fs = std::filesystem;

void add_preprocess(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string file, target = "450", stage;
    std::vector<std::string> includes, defines;
    bool line_map = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("preprocess", "Print the flattened source of FILE for one target");
  cmd->add_option("FILE", a->file, "Version-neutral stage source")->required();
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->add_option("--target", a->target, "Target")->capture_default_str();
  cmd->add_option("--stage", a->stage, "vert or frag (default: from the file name)");
  cmd->add_flag("--line-map", a->line_map, "Print the line map (JSON) instead of the source");
  cmd->callback([a, &common, exit_code] {
    VariantRequest rq;
    rq.source = a->file;
    rq.stage = stage_of(a->file, a->stage);
    rq.target = parse_targets({a->target}).front();
    for (const auto& i : a->includes) rq.include_dirs.push_back(fs::absolute(i));
    rq.defines = parse_defines(a->defines);
    Variant v = generate_variant(rq);
    if (!v.ok()) {
      if (common.format == Format::Json) std::cout << format_json(v.diags) << "\n";
      print_diagnostics(v.diags, common.format);
      *exit_code = 1;
      return;
    }
    print_diagnostics(v.diags, common.format);
    std::cout << (a->line_map ? v.map.to_json(fs::path(a->file).filename().string()) : v.text);
    *exit_code = 0;
  });
}

}  // namespace sk::cli
