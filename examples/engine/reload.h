// Hot reload through shadekit's run-time API (include/shadekit/watch.h): the manifest's files
// are watched, and after a save that touches the uber program it is rebuilt for the engine's
// target and handed back, if it still fits the engine (its uniform blocks have the layout the
// compiled-in header describes).
#pragma once
#include <memory>
#include <optional>
#include <string>

#include <shadekit/shadekit.h>
#include <shadekit/watch.h>

namespace engine {

struct NewSources {
  std::string vertex, fragment;
};

class HotReload {
 public:
  HotReload(const std::string& manifest, const std::string& target);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t watched_files() const;

  // Waits up to timeout_ms for a save. Returns the rebuilt stages when uber was affected and
  // rebuilt cleanly; otherwise nullopt. What happened (files, diagnostics, timings) is
  // printed on stderr.
  std::optional<NewSources> poll(int timeout_ms);

 private:
  std::string target_, error_;
  shadekit::Package package_;
  std::unique_ptr<shadekit::Watcher> watcher_;
};

}  // namespace engine
