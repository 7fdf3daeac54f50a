// shadekit render: a program (a manifest program, or user files) drawn on a mesh into a PNG,
// or a contact sheet over one or two parameters. The draws run in a forked child under a
// watchdog (render/render_job.h); the parent generates and validates the variants, builds the
// mesh and the state, and writes the PNG atomically.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/stage_input.h"
#include "common/source_file.h"
#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/obj_loader.h"
#include "render/png_writer.h"
#include "render/render_config.h"
#include "render/render_job.h"
#include "run/function_eval.h"
#include "validate/glslang_check.h"

namespace sk::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void usage(const std::string& msg) {
  throw InputError{{"", 0, 0, Severity::Error, msg, "render"}};
}

struct MeshChoice {
  Mesh mesh;
  float default_pitch = 0;
};

// sphere[:SLICESxSTACKS], torus[:SLICESxRINGS], plane[:DIVISIONS], or an OBJ file.
MeshChoice make_mesh(const std::string& spec) {
  std::string kind = spec.substr(0, spec.find(':'));
  std::string arg = spec.find(':') == std::string::npos ? "" : spec.substr(spec.find(':') + 1);
  auto two = [&](int da, int db) {
    if (arg.empty()) return std::pair<int, int>{da, db};
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(arg.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || x != 'x' || a < 3 || b < 2 || a > 1024 || b > 1024)
      usage(fmt::format("--mesh {}: expected {}:NxM with N 3..1024, M 2..1024", spec, kind));
    return std::pair<int, int>{a, b};
  };
  if (kind == "sphere") {
    auto [s, t] = two(96, 48);
    return {make_sphere(s, t), 0};
  }
  if (kind == "torus") {
    auto [s, r] = two(48, 96);
    return {make_torus(s, r), 55};
  }
  if (kind == "plane") {
    int n = 32;
    char extra = 0;
    if (!arg.empty() && (std::sscanf(arg.c_str(), "%d%c", &n, &extra) != 1 || n < 1 || n > 1024))
      usage(fmt::format("--mesh {}: expected plane:N with N 1..1024", spec));
    return {make_plane(n), -60};
  }
  Diagnostic err;
  auto m = load_obj(spec, &err);
  if (!m) throw InputError{err};
  return {std::move(*m), 0};
}

struct Program {
  Variant vertex, fragment;
  Target target;
};

Variant stage_variant(const fs::path& file, Stage stage, const Target& t, const std::vector<fs::path>& includes,
                      const Defines& defines, std::optional<Target>* complete) {
  Diagnostic err;
  auto src = read_source(file, &err);
  if (!src) throw InputError{err};
  if (auto ct = complete_shader_target(src->text)) {
    *complete = ct;
    return variant_from_complete(*src, stage, *ct);
  }
  VariantRequest rq;
  rq.source = fs::absolute(file);
  rq.stage = stage;
  rq.target = t;
  rq.include_dirs = includes;
  rq.defines = defines;
  rq.source_text = &*src;
  return generate_variant(rq);
}

}  // namespace

void add_render(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string program, vertex, fragment, manifest = "manifest.toml", target, mesh, out, config, sheet, label;
    std::string size, background, samples_text, rotate, backend = "osmesa";
    std::string light_position, light_ambient, light_diffuse, light_specular;
    std::string material_ambient, material_diffuse, material_specular, material_emission, shininess;
    std::vector<std::string> includes, defines, uniforms;
    int device = -1;
    double timeout = 60;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "Render a program on a mesh into a PNG (or a contact sheet)");
  cmd->add_option("--program", a->program, "Program of the manifest, by name");
  cmd->add_option("--vertex", a->vertex, "Vertex stage file (version-neutral or complete)");
  cmd->add_option("--fragment", a->fragment, "Fragment stage file (version-neutral or complete)");
  cmd->add_option("--manifest", a->manifest, "Manifest for --program")->capture_default_str();
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->add_option("--target", a->target, "Variant to render (default 450)");
  cmd->add_option("--mesh", a->mesh, "sphere[:SxT], torus[:SxR], plane[:N] or FILE.obj (default sphere)");
  cmd->add_option("-o,--out", a->out, "Output PNG")->required();
  cmd->add_option("--config", a->config, "TOML file with light, material, uniforms, mesh, size ...");
  cmd->add_option("--size", a->size, "WxH (default 256x256; per cell for --sheet)");
  cmd->add_option("--background", a->background, "r,g,b (default 0.1,0.1,0.12)");
  cmd->add_option("--samples", a->samples_text, "Multisampling samples, 0 = off (default 4)");
  cmd->add_option("--rotate", a->rotate, "yaw,pitch in degrees (default 0,0; torus 0,55; plane 0,-60)");
  cmd->add_option("--light-position", a->light_position, "x,y,z,w in eye space (w 0: directional)");
  cmd->add_option("--light-ambient", a->light_ambient, "r,g,b[,a]");
  cmd->add_option("--light-diffuse", a->light_diffuse, "r,g,b[,a]");
  cmd->add_option("--light-specular", a->light_specular, "r,g,b[,a]");
  cmd->add_option("--material-ambient", a->material_ambient, "r,g,b[,a]");
  cmd->add_option("--material-diffuse", a->material_diffuse, "r,g,b[,a]");
  cmd->add_option("--material-specular", a->material_specular, "r,g,b[,a]");
  cmd->add_option("--material-emission", a->material_emission, "r,g,b[,a]");
  cmd->add_option("--shininess", a->shininess, "Material shininess");
  cmd->add_option("--uniform", a->uniforms, "NAME=V[,V...] (repeatable; sk_ may be left out)")->allow_extra_args(false);
  cmd->add_option("--sheet", a->sheet, "PARAM=FROM:TO:STEPS[:log][,PARAM2=...]: a contact sheet");
  cmd->add_option("--label", a->label, "Caption under a single render");
  cmd->add_option("--backend", a->backend, "osmesa or egl")->capture_default_str();
  cmd->add_option("--device", a->device, "EGL device index (-1: Mesa surfaceless)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds per image before the draw is killed")->capture_default_str();
  cmd->callback([a, &common, exit_code] {
    std::vector<Diagnostic> diags;
    auto fail = [&](int code, Diagnostic d) {
      diags.push_back(std::move(d));
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = code;
    };
    // Settings: defaults < --config < command line.
    RenderSettings s;
    if (!a->config.empty()) s = load_render_config(a->config);
    RenderSettings c;
    if (!a->light_position.empty()) c.light_position = parse_position_arg("--light-position", a->light_position);
    if (!a->light_ambient.empty()) c.light_ambient = parse_color_arg("--light-ambient", a->light_ambient);
    if (!a->light_diffuse.empty()) c.light_diffuse = parse_color_arg("--light-diffuse", a->light_diffuse);
    if (!a->light_specular.empty()) c.light_specular = parse_color_arg("--light-specular", a->light_specular);
    if (!a->material_ambient.empty()) c.material_ambient = parse_color_arg("--material-ambient", a->material_ambient);
    if (!a->material_diffuse.empty()) c.material_diffuse = parse_color_arg("--material-diffuse", a->material_diffuse);
    if (!a->material_specular.empty()) c.material_specular = parse_color_arg("--material-specular", a->material_specular);
    if (!a->material_emission.empty()) c.material_emission = parse_color_arg("--material-emission", a->material_emission);
    std::vector<double> nums;
    if (!a->shininess.empty()) {
      if (!parse_numbers(a->shininess, &nums) || nums.size() != 1 || nums[0] < 0)
        usage(fmt::format("--shininess {}: expected a number >= 0", a->shininess));
      c.shininess = static_cast<float>(nums[0]);
    }
    if (!a->size.empty()) c.size = parse_size_arg("--size", a->size);
    if (!a->background.empty()) c.background = glm::vec3(parse_color_arg("--background", a->background));
    if (!a->samples_text.empty()) {
      int n = -1;
      char extra = 0;
      if (std::sscanf(a->samples_text.c_str(), "%d%c", &n, &extra) != 1 || n < 0 || n > 32)
        usage(fmt::format("--samples {}: expected an integer 0..32", a->samples_text));
      c.samples = n;
    }
    if (!a->mesh.empty()) c.mesh = a->mesh;
    if (!a->target.empty()) c.target = a->target;
    for (const auto& u : a->uniforms) c.uniforms.push_back(parse_uniform_arg(u));
    merge_settings(s, c);

    // The program's two stages for the target.
    if (a->program.empty() == (a->vertex.empty() && a->fragment.empty()))
      usage("give either --program NAME or --vertex FILE --fragment FILE");
    if (a->program.empty() && (a->vertex.empty() || a->fragment.empty()))
      usage("--vertex and --fragment go together");
    Target t = parse_targets({s.target.value_or("450")}).front();
    std::vector<fs::path> includes;
    Defines defines;
    fs::path vfile = a->vertex, ffile = a->fragment;
    if (!a->program.empty()) {
      Manifest m = load_manifest(a->manifest);
      const ProgramSpec* p = nullptr;
      std::string known;
      for (const auto& q : m.programs) {
        if (q.name == a->program) p = &q;
        known += (known.empty() ? "" : ", ") + q.name;
      }
      if (!p) usage(fmt::format("--program {}: no such program in {} (known: {})", a->program, m.display, known));
      for (const auto& i : a->includes) includes.push_back(fs::absolute(i));
      includes.insert(includes.end(), m.include_dirs.begin(), m.include_dirs.end());
      defines = m.defines;
      defines.insert(defines.end(), p->defines.begin(), p->defines.end());
      vfile = p->vertex;
      ffile = p->fragment;
    } else {
      includes = module_include_dirs(a->includes);
    }
    Defines cli_defines = parse_defines(a->defines);
    defines.insert(defines.end(), cli_defines.begin(), cli_defines.end());
    std::optional<Target> vc, fc;
    Variant vv = stage_variant(vfile, Stage::Vertex, t, includes, defines, &vc);
    Variant fv = stage_variant(ffile, Stage::Fragment, t, includes, defines, &fc);
    if (vc || fc) {
      if (!vc || !fc || vc->name() != fc->name())
        usage("--vertex and --fragment: complete shaders must both start with the same #version");
      t = *vc;
    }
    diags.insert(diags.end(), vv.diags.begin(), vv.diags.end());
    diags.insert(diags.end(), fv.diags.begin(), fv.diags.end());
    if (has_errors(diags)) {
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = 1;
      return;
    }
    // glslang first: its messages go through the line maps to the modules' own lines.
    glslang_init();
    GlslangOutcome go = glslang_validate(t, {{Stage::Vertex, &vv.text_plain, &vv.map, vfile.string()},
                                             {Stage::Fragment, &fv.text_plain, &fv.map, ffile.string()}}, false);
    diags.insert(diags.end(), go.diags.begin(), go.diags.end());
    if (!go.ok || has_errors(diags)) {
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = 1;
      return;
    }

    // Mesh, camera, frames.
    MeshChoice mc = make_mesh(s.mesh.value_or("sphere"));
    Camera cam;
    cam.pitch_degrees = mc.default_pitch;
    if (!a->rotate.empty()) {
      if (!parse_numbers(a->rotate, &nums) || nums.size() != 2) usage(fmt::format("--rotate {}: expected yaw,pitch", a->rotate));
      cam.yaw_degrees = static_cast<float>(nums[0]);
      cam.pitch_degrees = static_cast<float>(nums[1]);
    }
    RenderJob job;
    job.vertex = vv.text_plain;
    job.fragment = fv.text_plain;
    job.legacy_builtins = t.legacy_builtins();
    auto [w, h] = s.size.value_or(std::pair<int, int>{256, 256});
    job.target.width = w;
    job.target.height = h;
    job.target.samples = s.samples.value_or(4);
    glm::vec3 bg = s.background.value_or(glm::vec3(0.1f, 0.1f, 0.12f));
    job.target.background = glm::vec4(bg, 1.0f);
    RenderFrame base;
    apply_settings(s, base.state);
    set_camera(base.state, cam, fit_model(mc.mesh), static_cast<float>(w) / static_cast<float>(h));
    base.uniforms = s.uniforms;
    job.mesh = std::move(mc.mesh);
    job.context = context_for(t, parse_backend(a->backend), a->device);
    job.timeout_seconds = a->timeout;

    std::vector<SheetAxis> axes;
    std::vector<std::string> labels;
    if (!a->sheet.empty()) {
      std::string why;
      if (!parse_sheet_spec(a->sheet, &axes, &why)) usage("--sheet " + why);
      std::vector<double> cols = axes[0].values(), rows = axes.size() > 1 ? axes[1].values() : std::vector<double>{0};
      for (double rv : rows)
        for (double cv : cols) {
          RenderFrame f = base;
          std::string label;
          for (std::size_t k = 0; k < axes.size(); ++k) {
            double v = k == 0 ? cv : rv;
            if (axes[k].name == "shininess") f.state.material.shininess = static_cast<float>(v);
            else f.uniforms.push_back({axes[k].name, {v}, "--sheet"});
            label += (label.empty() ? "" : " ") + axes[k].name + " " + format_value(v);
          }
          labels.push_back(label);
          job.frames.push_back(std::move(f));
        }
    } else {
      job.frames.push_back(base);
    }

    RenderResult rr = run_render(job);
    switch (rr.status) {
      case RenderStatus::Ok: break;
      case RenderStatus::NoContext:
      case RenderStatus::BadUniform: return fail(2, {"", 0, 0, Severity::Error, rr.message, "render"});
      case RenderStatus::Failed:
      case RenderStatus::TimedOut: return fail(1, {"", 0, 0, Severity::Error, rr.message, "render"});
    }
    for (std::size_t i = 0; i < rr.images.size(); ++i) {
      std::string nan = describe_nan(rr.images[i]);
      if (!nan.empty())
        return fail(1, {"", 0, 0, Severity::Error,
                        fmt::format("{}{}: the image is not finite: {}", a->program.empty() ? ffile.string() : a->program,
                                    labels.empty() ? "" : " (" + labels[i] + ")", nan), "render"});
    }
    Image out;
    if (!axes.empty()) {
      std::string title = fmt::format("{} {}", a->program.empty() ? ffile.filename().string() : a->program, t.name());
      if (!a->label.empty()) title = a->label;
      out = compose_sheet(rr.images, axes[0].steps, axes.size() > 1 ? axes[1].steps : 1, labels, title, bg);
    } else {
      out = a->label.empty() ? rr.images[0] : add_caption(rr.images[0], a->label, bg);
    }
    std::string why;
    if (!write_png(a->out, out, &why)) return fail(2, {a->out, 0, 0, Severity::Error, why, "render"});
    if (common.format == Format::Json)
      std::cout << fmt::format("{{\"output\":\"{}\",\"width\":{},\"height\":{},\"renderer\":\"{}\"}}\n", a->out,
                               out.width, out.height, rr.renderer);
    *exit_code = 0;
  });
}

}  // namespace sk::cli
