// Hot reload on top of shadekit::Package: watch every file a package's programs read and,
// after an edit, say which programs it affected and hand back their rebuilt results.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadekit/export.h"
#include "shadekit/shadekit.h"

namespace shadekit {

struct WatchOptions {
  BuildOptions build;                // how affected programs are rebuilt (and resolved)
  std::vector<std::string> targets;  // empty: each program's own targets
  bool rebuild = true;               // false: only report what was affected
  int settle_ms = 3;  // after an event, wait this long for more (one save is often several)
  int threads = 0;    // rebuilds at once (Package::build_all); 0: one per core
};

struct WatchUpdate {
  std::vector<std::string> changed_files;  // absolute paths, sorted
  std::vector<std::string> programs;       // affected, in the package's order
  std::vector<ProgramResult> results;      // program x target, when WatchOptions::rebuild
};

class SHADEKIT_EXPORT Watcher {
 public:
  // Watches a package loaded from disk; `package` must outlive the watcher.
  Watcher(Package& package, WatchOptions options = {});
  ~Watcher();
  Watcher(const Watcher&) = delete;
  Watcher& operator=(const Watcher&) = delete;

  bool ok() const;
  const std::string& error() const;

  std::vector<std::string> watched_files() const;  // absolute paths, sorted
  std::vector<std::string> affected_by(const std::string& file) const;

  // Blocks until a watched file was written, replaced or removed, or timeout_ms passed
  // (nullopt). Safe to call in a loop that also checks a stop flag.
  std::optional<WatchUpdate> wait(int timeout_ms);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadekit
