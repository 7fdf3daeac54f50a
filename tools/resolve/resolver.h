// The include resolver: #include "path" between modules, flattened into one source with the
// origin of every line kept, so the generator can write #line directives and a line map.
#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostic.h"
#include "common/source_file.h"

namespace sk {

// Files read once per process and shared by every target and stage. Thread-safe: the run-time
// API's build_all shares one between its threads (a returned file stays valid and unchanged).
class SourceCache {
 public:
  // Returns the file or null with *err set. Failures are cached too.
  const SourceFile* get(const std::filesystem::path& absolute, Diagnostic* err);
  // Pre-fills the cache with a file that need not exist on disk (the run-time API's
  // in-memory sources): get() returns it and the include search finds it.
  void add(SourceFile file);
  // Whether the cache holds a readable file at this path (pre-filled or read before).
  bool contains(const std::filesystem::path& absolute) const;

 private:
  mutable std::mutex mu_;
  std::map<std::filesystem::path, std::pair<std::unique_ptr<SourceFile>, Diagnostic>> files_;
};

struct ResolveOptions {
  std::vector<std::filesystem::path> include_dirs;  // after the including file's folder
  // Macros visible to #if while resolving (target macros, -D, manifest defines), in order.
  std::vector<std::pair<std::string, std::string>> predefines;
  SourceCache* cache = nullptr;  // optional; a private cache is used when null
  // GL_ names (reserved to the implementation, GLSL 4.60 section 3.4) that the target's
  // compiler is known not to define. A condition on any other GL_ name that is not predefined
  // (GL_FRAGMENT_PRECISION_HIGH in ES 1.00, extension macros such as
  // GL_OES_standard_derivatives) is the driver's to decide: its whole #if group is kept, every
  // branch with its text, and the compiler chooses.
  std::vector<std::string> absent_gl_macros;
};

struct ResolvedLine {
  int file;  // index into ResolveResult::files
  int line;  // 1-based line in that file
  std::string text;
  bool extension = false;  // a live top-level #extension: the generator moves it up front
};

struct ResolveResult {
  std::vector<std::string> files;             // display paths; 0 is the entry file
  std::vector<std::filesystem::path> paths;   // absolute paths, same order (the dependencies)
  std::vector<ResolvedLine> lines;
  std::vector<std::pair<std::string, std::string>> macros;  // object-like macros at the end
  std::vector<Diagnostic> diags;
  bool ok() const { return !has_errors(diags); }
};

// Resolves entry (a file path). Errors (missing or cyclic include, angle brackets, a
// #version in a module, unbalanced #if, unreadable files) land in diags with file:line:col.
ResolveResult resolve_file(const std::filesystem::path& entry, const ResolveOptions& opts);
// The same for an entry already in memory (generated test shaders): includes are searched
// beside entry.path, and entry.display names it in messages.
ResolveResult resolve_source(const SourceFile& entry, const ResolveOptions& opts);

}  // namespace sk
