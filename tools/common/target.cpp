#include "common/target.h"

#include <fmt/format.h>

#include <algorithm>

namespace sk {

const char* stage_extension(Stage s) { return s == Stage::Vertex ? "vert" : "frag"; }
const char* stage_name(Stage s) { return s == Stage::Vertex ? "vertex" : "fragment"; }

std::string Target::name() const {
  if (es) return fmt::format("{}es", version);
  return compat ? fmt::format("{}compat", version) : fmt::format("{}", version);
}

std::string Target::version_line() const {
  if (es) return version == 100 ? "#version 100" : fmt::format("#version {} es", version);
  if (version < 150) return fmt::format("#version {}", version);
  return fmt::format("#version {} {}", version, compat ? "compatibility" : "core");
}

const std::vector<std::string>& known_target_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"120"};
    for (int v : {150, 330, 400, 410, 420, 430, 440, 450, 460}) {
      n.push_back(fmt::format("{}", v));
      n.push_back(fmt::format("{}compat", v));
    }
    for (int v : {100, 300, 310, 320}) n.push_back(fmt::format("{}es", v));
    return n;
  }();
  return names;
}

std::optional<Target> parse_target(std::string_view name) {
  const auto& known = known_target_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) return std::nullopt;
  Target t;
  t.es = name.ends_with("es");
  t.compat = name.ends_with("compat");
  std::string digits(name.substr(0, 3));
  t.version = std::stoi(digits);
  return t;
}

}  // namespace sk
