// The line-map translation of compiler messages: validate/compiler_log.h (glslang's and
// Mesa's info logs) through common/line_map.h, and the map's own lookup and JSON.
//
// Input: optionally a map, lines "FILE LINE COUNT" (COUNT output lines from FILE, from LINE
// on), then a line "%%"; the rest is a compiler log, fed to both log parsers. Without "%%"
// the whole input is the log, against a map of a prelude and two module files.
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/line_map.h"
#include "fuzz_support.h"
#include "validate/compiler_log.h"

namespace {

struct Expected {
  std::string file;
  int line;
};

// Appends to the map and to the list of what each output line must map to.
void add(sk::LineMap* map, std::vector<Expected>* want, const std::string& file, long line, long count) {
  int f = map->add_file(file);
  for (long k = 0; k < count && want->size() < 20000; ++k) {
    map->append(f, static_cast<int>(line + k));
    want->push_back({file, static_cast<int>(line + k)});
  }
}

bool read_map(const std::string& spec, sk::LineMap* map, std::vector<Expected>* want) {
  std::istringstream in(spec);
  std::string file, line_s, count_s;
  while (in >> file >> line_s >> count_s) {
    char* e1 = nullptr;
    char* e2 = nullptr;
    long line = std::strtol(line_s.c_str(), &e1, 10), count = std::strtol(count_s.c_str(), &e2, 10);
    if (*e1 || *e2 || line < 1 || line > 1000000 || count < 0 || count > 10000) return false;
    add(map, want, file, line, count);
  }
  return true;
}

void check_diags(const std::vector<sk::Diagnostic>& ds, const std::vector<Expected>& want) {
  std::set<std::pair<std::string, int>> places;
  for (const auto& w : want) places.emplace(w.file, w.line);
  for (const auto& d : ds) {
    SKFUZZ_CHECK(d.line >= 0 && d.column >= 0, sk::format_gcc(d));
    SKFUZZ_CHECK(!d.file.empty(), "a diagnostic without a file: " + d.message);
    if (d.file == "fallback.glsl") continue;
    SKFUZZ_CHECK(places.count({d.file, d.line}) != 0, "mapped to a place the map does not hold: " + sk::format_gcc(d));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::string in(skfuzz::as_text(data, size));
  sk::LineMap map;
  std::vector<Expected> want;
  std::string log = in;
  std::size_t sep = in.rfind("%%\n", 0) == 0 ? 0 : in.find("\n%%\n");
  if (sep != std::string::npos) {
    std::size_t spec_end = sep == 0 ? 0 : sep + 1;
    if (!read_map(in.substr(0, spec_end), &map, &want)) return 0;
    log = in.substr(spec_end + 3);
  } else {
    add(&map, &want, "<prelude 450 fragment>", 1, 12);
    add(&map, &want, "glsl/shadekit/lambert.glsl", 1, 40);
    add(&map, &want, "main.frag", 3, 20);
    add(&map, &want, "glsl/shadekit/lambert.glsl", 50, 5);
  }

  SKFUZZ_CHECK(map.output_lines() == static_cast<int>(want.size()), "output_lines");
  for (int l = -1; l <= map.output_lines() + 1; ++l) {
    auto loc = map.lookup(l);
    bool inside = l >= 1 && l <= map.output_lines();
    SKFUZZ_CHECK(loc.has_value() == inside, "lookup(" + std::to_string(l) + ")");
    if (loc) {
      const Expected& w = want[static_cast<std::size_t>(l - 1)];
      SKFUZZ_CHECK(loc->file == w.file && loc->line == w.line, "lookup(" + std::to_string(l) + ") maps wrongly");
    }
  }
  nlohmann::json j = nlohmann::json::parse(map.to_json("out.frag"), nullptr, false);
  SKFUZZ_CHECK(!j.is_discarded() && j["lines"] == map.output_lines(), "to_json is not the map");

  check_diags(sk::parse_glslang_log(log, &map, "fallback.glsl"), want);
  check_diags(sk::parse_mesa_log(log, &map, "fallback.glsl"), want);
  sk::parse_glslang_log(log, nullptr, "fallback.glsl");
  return 0;
}
