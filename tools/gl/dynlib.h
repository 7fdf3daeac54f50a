// Run-time loading of libOSMesa / libEGL with dlopen: a missing library becomes an error
// message instead of a loader failure. Handles stay open for the life of the process.
#pragma once
#include <initializer_list>
#include <string>

namespace sk::gl::detail {

// Opens the first of `names` that loads (RTLD_NOW | RTLD_LOCAL) and caches the handle, so
// later calls are cheap. Returns nullptr and sets *error (every name tried, with dlerror).
void* open_library(std::initializer_list<const char*> names, std::string* error);

// dlsym wrapper; nullptr when absent.
void* find_symbol(void* handle, const char* name);

// Looks up `name` and stores it in `fn` (any function-pointer type). Appends the name to
// *missing when absent. Returns whether it was found.
template <typename Fn>
bool bind_symbol(void* handle, const char* name, Fn& fn, std::string* missing) {
  fn = reinterpret_cast<Fn>(find_symbol(handle, name));
  if (!fn && missing) {
    if (!missing->empty()) *missing += ", ";
    *missing += name;
  }
  return fn != nullptr;
}

}  // namespace sk::gl::detail
