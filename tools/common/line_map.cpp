#include "common/line_map.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace sk {

int LineMap::add_file(const std::string& name) {
  auto it = std::find(files_.begin(), files_.end(), name);
  if (it != files_.end()) return static_cast<int>(it - files_.begin());
  files_.push_back(name);
  return static_cast<int>(files_.size()) - 1;
}

void LineMap::append(int file, int line) {
  ++lines_;
  if (!segments_.empty()) {
    Segment& s = segments_.back();
    if (s.file == file && s.line_first + s.count == line && s.out_first + s.count == lines_) {
      ++s.count;
      return;
    }
  }
  segments_.push_back({lines_, file, line, 1});
}

std::optional<SourceLoc> LineMap::lookup(int out_line) const {
  if (out_line < 1 || out_line > lines_) return std::nullopt;
  // Segments are sorted by out_first: find the last one starting at or before out_line.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), out_line,
                             [](int l, const Segment& s) { return l < s.out_first; });
  if (it == segments_.begin()) return std::nullopt;
  --it;
  if (out_line >= it->out_first + it->count) return std::nullopt;
  return SourceLoc{files_[static_cast<std::size_t>(it->file)],
                   it->line_first + (out_line - it->out_first)};
}

std::string LineMap::to_json(const std::string& output_name) const {
  nlohmann::ordered_json j;
  j["output"] = output_name;
  j["lines"] = lines_;
  j["files"] = files_;
  auto segs = nlohmann::ordered_json::array();
  for (const auto& s : segments_) segs.push_back({s.out_first, s.file, s.line_first, s.count});
  j["segments"] = std::move(segs);
  j["segment_format"] = {"output_line", "file_index", "source_line", "count"};
  return j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace sk
