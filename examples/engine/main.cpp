// A small engine on top of an installed shadekit: the uber program's sources and uniform
// block structs come from the header that shadekit_add_shaders generated at build time
// (uber.h); --watch reloads shader edits through the run-time API. README.md shows the flags.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include "context.h"
#include "image.h"
#include "options.h"
#include "reload.h"
#include "renderer.h"
#include "uber.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }

int fail(int code, const std::string& message) {
  std::cerr << "engine: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace engine;
  const Options o = parse_options(argc, argv);
  const bool legacy = o.target == "120";
  const auto target = legacy ? shadekit::uber::Target::glsl120 : shadekit::uber::Target::glsl450;

  std::string error;
  auto profile = legacy ? Profile::Compatibility : Profile::Core;
  std::unique_ptr<Context> ctx = o.window ? make_window_context(profile, o.width, o.height, &error)
                                          : make_egl_context(profile, o.device, &error);
  if (!ctx) return fail(2, "no GL context: " + error);
  std::cerr << "engine: " << ctx->renderer() << ", uber " << o.target << ", " << o.diffuse << " + " << o.specular << "\n";

  Renderer renderer(o);
  if (!renderer.ok()) return fail(1, renderer.error());
  std::string log;
  if (!renderer.load_program(shadekit::uber::source(target, shadekit::uber::Stage::vertex),
                             shadekit::uber::source(target, shadekit::uber::Stage::fragment), &log))
    return fail(1, "the driver rejects uber (" + o.target + "):\n" + log);

  // A window's frames are shown; the PNG is written for the first frame, after each reload
  // and, in a window, for the last frame.
  auto frame = [&](bool write) -> bool {
    if (!renderer.draw(&error)) return false;
    if (write && !o.out.empty() && !write_png(o.out, renderer.read_image(), &error)) return false;
    if (o.window) renderer.show_in_window(o.width, o.height);
    return true;
  };
  if (!frame(true)) return fail(1, error);
  if (!o.watch && !o.window) return 0;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::unique_ptr<HotReload> reload;
  if (o.watch) {
    reload = std::make_unique<HotReload>(o.manifest, o.target);
    if (!reload->ok()) return fail(2, "cannot watch " + o.manifest + ": " + reload->error());
    std::cerr << "engine: watching " << reload->watched_files() << " files of " << o.manifest << " (Ctrl-C stops)\n";
  }
  int reloads = 0, frames = 1;
  while (!g_stop) {
    if (o.window) {
      if (!ctx->present() || (o.frames && frames >= o.frames)) break;
    }
    if (reload) {
      // A window redraws at its own pace; without one, block until a save.
      if (auto s = reload->poll(o.window ? 0 : 250)) {
        if (!renderer.load_program(s->vertex, s->fragment, &log)) {
          std::cerr << "engine: the driver rejects the new uber (" << o.target << "), keeping the old one:\n" << log;
        } else {
          ++reloads;
          std::cerr << "engine: reloaded uber (" << o.target << ")" << (o.out.empty() ? "" : ", wrote " + o.out) << "\n";
          if (!frame(true)) return fail(1, error);
          if (o.reloads && reloads >= o.reloads) break;
        }
      }
    }
    if (o.window) {
      if (!frame(false)) return fail(1, error);
      ++frames;
    }
  }
  if (o.window && !o.out.empty() && !write_png(o.out, renderer.read_image(), &error)) return fail(1, error);
  return 0;
}
