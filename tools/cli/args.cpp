// Argument parsing shared by the subcommands.
#include <fmt/format.h>

#include "cli/commands.h"

namespace sk::cli {

std::vector<Target> parse_targets(const std::vector<std::string>& names) {
  std::vector<Target> out;
  for (const auto& n : names) {
    auto t = parse_target(n);
    if (!t) {
      std::string known;
      for (const auto& k : known_target_names()) known += (known.empty() ? "" : " ") + k;
      throw InputError{{"", 0, 0, Severity::Error,
                        fmt::format("unknown target '{}' (known: {})", n, known), "cli"}};
    }
    out.push_back(*t);
  }
  return out;
}

Defines parse_defines(const std::vector<std::string>& args) {
  Defines out;
  for (const auto& a : args) {
    std::pair<std::string, std::string> d;
    if (!parse_define(a, &d))
      throw InputError{{"", 0, 0, Severity::Error,
                        fmt::format("-D {}: expected NAME or NAME=VALUE", a), "cli"}};
    out.push_back(d);
  }
  return out;
}

}  // namespace sk::cli
