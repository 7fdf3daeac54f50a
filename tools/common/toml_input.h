// Reading the project's TOML inputs (manifest.toml, scene.toml, function tests, render
// configs): the file read and parsed with every failure as one InputError at FILE:LINE:COL,
// and a table checked against the keys it may hold.
#pragma once
#include <toml++/toml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace sk {

// Reads (common/source_file.h limits and encoding checks) and parses `path`. Throws
// InputError: read errors as read_source gives them, parse errors at `display`:LINE:COL;
// both with `origin` ("manifest", "scene", ...).
toml::table read_toml_file(const std::filesystem::path& path, const std::string& display, const char* origin);

struct UnknownKey {
  toml::source_region at;  // the key's (or, when it has none, its value's) place
  std::string message;     // "unknown key 'k' in <where> (known: a, b)"
};

// The first key of `t` not among `keys`; std::nullopt when every key is known.
std::optional<UnknownKey> find_unknown_key(const toml::table& t, const std::vector<std::string>& keys,
                                           const char* where);
std::optional<UnknownKey> find_unknown_key(const toml::table& t, std::initializer_list<const char*> keys,
                                           const char* where);

}  // namespace sk
