// Checking a TOML table against the keys it may hold, for the readers of manifest.toml and
// render configs: the first unknown key, where it stands and the message that names it.
#pragma once
#include <toml++/toml.h>

#include <initializer_list>
#include <optional>
#include <string>

namespace sk {

struct UnknownKey {
  toml::source_region at;  // the key's (or, when it has none, its value's) place
  std::string message;     // "unknown key 'k' in <where> (known: a, b)"
};

// The first key of `t` not among `keys`; std::nullopt when every key is known.
std::optional<UnknownKey> find_unknown_key(const toml::table& t, std::initializer_list<const char*> keys,
                                           const char* where);

}  // namespace sk
