// piglit_run FILE.shader_test...: runs the files in one isolated child and prints one line per
// file, "PASS|FAIL|SKIP path reason", then "N passed, N failed, N skipped".
// Options: --timeout S (per file, default 20), --time (append the seconds per file).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "piglit/piglit.h"

int main(int argc, char** argv) {
  sk::piglit::PiglitOptions opts;
  bool show_time = false;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--timeout") && i + 1 < argc) opts.timeout_seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--time")) show_time = true;
    else files.emplace_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: piglit_run [--timeout S] [--time] FILE.shader_test...\n");
    return 2;
  }
  auto results = sk::piglit::run_shader_tests(files, opts);
  int n[3] = {0, 0, 0};
  for (const auto& r : results) {
    ++n[static_cast<int>(r.verdict)];
    std::string why = r.message.substr(0, r.message.find('\n'));
    if (r.verdict == sk::piglit::Verdict::Fail && r.message.find('\n') != std::string::npos) {
      std::string rest = r.message.substr(r.message.find('\n') + 1);
      for (char& c : rest) if (c == '\n') c = ' ';
      why += " |" + rest.substr(0, 300);
    }
    if (r.line) why = "(line " + std::to_string(r.line) + ") " + why;
    std::printf("%s %s %s", sk::piglit::verdict_name(r.verdict), r.path.c_str(), why.c_str());
    if (show_time) std::printf(" [%.4fs]", r.seconds);
    std::printf("\n");
  }
  std::printf("%d passed, %d failed, %d skipped\n", n[0], n[1], n[2]);
  return n[1] ? 1 : 0;
}
