// shadekit: resolve, generate, validate, (test, lint, bench, render) GLSL shader modules.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "browser/browser_jobs.h"
#include "cli/commands.h"
#include "gl/context.h"

int main(int argc, char** argv) {
  // Mesa must never write its shader cache into ~/.cache behind the user's back.
  if (!std::getenv("MESA_SHADER_CACHE_DIR") && !std::getenv("MESA_SHADER_CACHE_DISABLE"))
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);

  CLI::App app{"shadekit: a GLSL package of classic shading models and its toolchain"};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", "shadekit 0.1.0");
  sk::cli::Common common;
  app.add_option("--format", common.format, "Diagnostics and results: text or json")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, sk::cli::Format>{{"text", sk::cli::Format::Text},
                                                 {"json", sk::cli::Format::Json}},
          CLI::ignore_case));
  int exit_code = 0;
  sk::cli::add_build(app, common, &exit_code);
  sk::cli::add_preprocess(app, common, &exit_code);
  sk::cli::add_validate(app, common, &exit_code);
  sk::cli::add_bench(app, common, &exit_code);
  sk::cli::add_eval(app, common, &exit_code);
  sk::cli::add_test(app, common, &exit_code);
  sk::cli::add_lint(app, common, &exit_code);
  sk::cli::add_render(app, common, &exit_code);
  sk::cli::add_albedo(app, common, &exit_code);
  sk::cli::add_errmap(app, common, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const sk::InputError& e) {
    std::cerr << sk::format_gcc(e.diag) << "\n";
    return 2;
  }
  if (sk::gl::process_has_context()) {
    // A GL context was made in this process: Mesa 22.3.6's llvmpipe exit handler can deadlock
    // (it joins a rasterizer thread waiting at a barrier), so leave without exit handlers,
    // after ending the browser the browser backend may keep.
    sk::browser::end_browser();
    std::cout.flush();
    std::fflush(nullptr);
    _exit(exit_code);
  }
  return exit_code;
}
