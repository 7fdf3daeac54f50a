#include "reload.h"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "uber.h"

namespace engine {

namespace {

// "" when the rebuilt program's blocks are those of the compiled-in header, else what differs.
// A block's layout is compiled into the engine (uber.h's structs): an edit that changes it
// needs a rebuild of the engine, not a reload.
std::string layout_change(const shadekit::Reflection& r, const std::string& target) {
  if (target != "450") return "";  // 1.20 has no blocks
  const auto& blocks = shadekit::uber::glsl450::blocks;
  if (r.blocks.size() != blocks.size())
    return std::to_string(r.blocks.size()) + " uniform blocks, the engine was built for " + std::to_string(blocks.size());
  for (const auto& b : blocks) {
    const shadekit::Reflection::Block* rb = nullptr;
    for (const auto& x : r.blocks)
      if (x.name == b.name) rb = &x;
    if (!rb) return std::string("no block ") + b.name;
    if (static_cast<unsigned>(rb->binding) != b.binding) return std::string(b.name) + ": another binding";
    if (rb->members.size() != b.member_count) return std::string(b.name) + ": members added or removed";
    for (std::size_t i = 0; i < b.member_count; ++i) {
      bool same = false;
      for (const auto& m : rb->members) same |= m.name == b.members[i].name && static_cast<std::size_t>(m.offset) == b.members[i].offset;
      if (!same) return std::string(b.name) + ": " + b.members[i].name + " moved";
    }
  }
  return "";
}

}  // namespace

HotReload::HotReload(const std::string& manifest, const std::string& target)
    : target_(target), package_(shadekit::Package::from_manifest(manifest)) {
  if (!package_.ok()) {
    for (const auto& d : package_.diagnostics()) error_ += shadekit::format_diagnostic(d) + "\n";
    return;
  }
  shadekit::WatchOptions wo;
  wo.rebuild = false;  // the engine rebuilds uber alone, whatever else the edit touched
  watcher_ = std::make_unique<shadekit::Watcher>(package_, wo);
  if (!watcher_->ok()) error_ = watcher_->error();
}

std::size_t HotReload::watched_files() const { return watcher_ ? watcher_->watched_files().size() : 0; }

std::optional<NewSources> HotReload::poll(int timeout_ms) {
  std::optional<shadekit::WatchUpdate> u = watcher_->wait(timeout_ms);
  if (!u) return std::nullopt;
  bool uber = false;
  for (const auto& p : u->programs) uber |= p == shadekit::uber::program;
  for (const auto& f : u->changed_files) std::cerr << "engine: changed " << f << "\n";
  if (!uber) {
    std::cerr << "engine: the edit does not touch " << shadekit::uber::program << "\n";
    return std::nullopt;
  }
  auto t0 = std::chrono::steady_clock::now();
  shadekit::ProgramResult r = package_.build(std::string(shadekit::uber::program), target_);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& d : r.diagnostics) std::cerr << shadekit::format_diagnostic(d) << "\n";
  if (!r.ok) {
    std::cerr << "engine: " << shadekit::uber::program << " (" << target_ << ") has errors: keeping the program that runs\n";
    return std::nullopt;
  }
  if (std::string why = r.reflection ? layout_change(*r.reflection, target_) : ""; !why.empty()) {
    std::cerr << "engine: the edit changes a uniform block (" << why
              << "): rebuild the engine to take it; keeping the program that runs\n";
    return std::nullopt;
  }
  std::fprintf(stderr, "engine: rebuilt %s (%s) in %.1f ms\n", std::string(shadekit::uber::program).c_str(), target_.c_str(), ms);
  return NewSources{r.stages.at(0).text, r.stages.at(1).text};
}

}  // namespace engine
