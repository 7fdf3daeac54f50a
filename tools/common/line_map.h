// Line map: output line -> (file, line) of the source it came from. Written as JSON beside
// every generated file, and used to translate every compiler message back to module:line.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace sk {

struct SourceLoc {
  std::string file;
  int line = 0;
};

class LineMap {
 public:
  // Registers a file name (display path, or "<prelude 450 fragment>" for generated text);
  // returns its index. The same name returns the same index.
  int add_file(const std::string& name);
  // The next output line comes from file:line.
  void append(int file, int line);
  int output_lines() const { return lines_; }
  // out_line is 1-based. nullopt past the end.
  std::optional<SourceLoc> lookup(int out_line) const;
  const std::vector<std::string>& files() const { return files_; }
  // {"output": ..., "files": [...], "segments": [[out_first, file, line_first, count], ...]}
  std::string to_json(const std::string& output_name) const;

 private:
  struct Segment {
    int out_first, file, line_first, count;
  };
  std::vector<std::string> files_;
  std::vector<Segment> segments_;
  int lines_ = 0;
};

}  // namespace sk
