#include "common/toml_keys.h"

#include <fmt/format.h>

namespace sk {

namespace {

bool is_one_of(std::string_view key, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (key == k) return true;
  return false;
}

std::string comma_list(std::initializer_list<const char*> keys) {
  std::string list;
  for (const char* key : keys) list += std::string(list.empty() ? "" : ", ") + key;
  return list;
}

}  // namespace

std::optional<UnknownKey> find_unknown_key(const toml::table& t, std::initializer_list<const char*> keys,
                                           const char* where) {
  for (auto&& [k, v] : t) {
    if (is_one_of(k.str(), keys)) continue;
    return UnknownKey{k.source().begin.line ? k.source() : v.source(),
                      fmt::format("unknown key '{}' in {} (known: {})", k.str(), where, comma_list(keys))};
  }
  return std::nullopt;
}

}  // namespace sk
