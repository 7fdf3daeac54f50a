// The include resolver over an in-memory file set: #include between files, guards,
// #pragma once, cycles, #if/#elif/#else groups, comments around directives.
//
// Input: the entry file's text, then further files, each after a line "//== NAME" (NAME a
// relative path such as "lib.glsl" or "shadekit/a.glsl"; a first line "//== NAME" names the
// entry itself, "main.frag" otherwise). Files live under a folder that does not exist on
// disk, pre-filled in a SourceCache (as the run-time API does); the entry's folder, then that
// folder and its "include" subfolder are searched. The folder lies five levels below one
// that does not exist either, and inputs with more than four ".." or an absolute #include are
// ignored, so a run never reads the machine's own files.
#include <cctype>
#include <string>
#include <vector>

#include "common/source_file.h"
#include "fuzz_support.h"
#include "resolve/resolver.h"

namespace {

struct VFile {
  std::string name, text;
};

bool good_name(const std::string& n) {
  if (n.empty() || n.size() > 64 || n[0] == '/' || n.find("..") != std::string::npos) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-'))
      return false;
  return true;
}

std::vector<VFile> split_files(std::string_view in) {
  std::vector<VFile> files{{"main.frag", {}}};
  std::size_t pos = 0;
  while (pos < in.size()) {
    std::size_t nl = in.find('\n', pos);
    std::size_t end = nl == std::string_view::npos ? in.size() : nl + 1;
    std::string_view line = in.substr(pos, end - pos);
    pos = end;
    if (line.substr(0, 4) == "//==") {
      std::string name(line.substr(4));
      while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
      while (!name.empty() && name.front() == ' ') name.erase(0, 1);
      if (good_name(name) && line.data() == in.data()) {  // the first line names the entry
        files[0].name = name;
        continue;
      }
      if (good_name(name) && files.size() < 32) {
        files.push_back({name, {}});
        continue;
      }
    }
    files.back().text.append(line);
  }
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (128u << 10)) return 0;
  std::string_view in = skfuzz::as_text(data, size);
  if (in.find("\"/") != std::string_view::npos) return 0;
  int ups = 0;
  for (std::size_t at = in.find(".."); at != std::string_view::npos; at = in.find("..", at + 2))
    if (++ups > 4) return 0;
  static const std::filesystem::path root = skfuzz::temp_dir() / "vfs/1/2/3/4/glsl";  // never created

  sk::SourceCache cache;
  std::vector<VFile> files = split_files(in);
  std::vector<std::size_t> lines_of;
  sk::SourceFile entry;
  for (std::size_t i = 0; i < files.size(); ++i) {
    sk::SourceFile f;
    f.path = (root / files[i].name).lexically_normal();
    f.display = files[i].name;
    f.text = files[i].text;
    sk::Diagnostic err;
    if (!sk::check_source_text(f.text, f.display, &err)) {
      SKFUZZ_CHECK(!err.message.empty() && err.file == f.display, "check_source_text: " + err.message);
      if (i == 0) return 0;  // read_source would have stopped here
      continue;              // as a file that cannot be read
    }
    if (i == 0) entry = f;
    else cache.add(f);
  }

  sk::ResolveOptions opts;
  opts.include_dirs = {root, root / "include"};
  opts.predefines = {{"SK_GLSL_VERSION", "450"}, {"SK_FRAGMENT", "1"}, {"SK_MAX_LIGHTS", "2"}};
  opts.cache = &cache;
  sk::ResolveResult r = sk::resolve_source(entry, opts);

  SKFUZZ_CHECK(r.files.size() == r.paths.size(), "files and paths differ in length");
  SKFUZZ_CHECK(!r.files.empty() && r.files[0] == entry.display, "file 0 is not the entry");
  for (const auto& d : r.diags) {
    SKFUZZ_CHECK(!d.message.empty(), "a diagnostic without a message");
    SKFUZZ_CHECK(d.line >= 0 && d.column >= 0, "negative location: " + sk::format_gcc(d));
  }
  for (const auto& l : r.lines) {
    SKFUZZ_CHECK(l.file >= 0 && static_cast<std::size_t>(l.file) < r.files.size(), "line names no file");
    SKFUZZ_CHECK(l.line >= 1, "line number below 1");
    SKFUZZ_CHECK(l.text.find('\n') == std::string::npos, "an output line holds a newline");
  }
  return 0;
}
