#include "common/toml_input.h"

#include <fmt/format.h>

#include "common/diagnostic.h"
#include "common/source_file.h"

namespace sk {

toml::table read_toml_file(const std::filesystem::path& path, const std::string& display, const char* origin) {
  Diagnostic err;
  auto src = read_source(path, &err);
  if (!src) {
    err.origin = origin;
    throw InputError{err};
  }
  try {
    return toml::parse(src->text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError{{display, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
                      Severity::Error, std::string(e.description()), origin}};
  }
}

std::optional<UnknownKey> find_unknown_key(const toml::table& t, const std::vector<std::string>& keys,
                                           const char* where) {
  for (auto&& [k, v] : t) {
    bool known = false;
    for (const auto& key : keys) known = known || k.str() == key;
    if (known) continue;
    std::string list;
    for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
    return UnknownKey{k.source().begin.line ? k.source() : v.source(),
                      fmt::format("unknown key '{}' in {} (known: {})", k.str(), where, list)};
  }
  return std::nullopt;
}

std::optional<UnknownKey> find_unknown_key(const toml::table& t, std::initializer_list<const char*> keys,
                                           const char* where) {
  return find_unknown_key(t, std::vector<std::string>(keys.begin(), keys.end()), where);
}

}  // namespace sk
