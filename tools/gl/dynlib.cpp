// dlopen/dlsym helpers with a process-wide cache of opened libraries.
#include "gl/dynlib.h"

#include <dlfcn.h>

#include <map>
#include <mutex>

namespace sk::gl::detail {

void* open_library(std::initializer_list<const char*> names, std::string* error) {
  static std::mutex mutex;
  static std::map<std::string, void*> cache;  // first name -> handle; never dlclosed
  std::lock_guard<std::mutex> lock(mutex);
  if (names.size() == 0) return nullptr;
  std::string key = *names.begin();
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  std::string tried;
  for (const char* name : names) {
    if (void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL)) {
      cache[key] = h;
      return h;
    }
    const char* why = dlerror();
    if (!tried.empty()) tried += "; ";
    tried += why ? why : name;
  }
  if (error) *error = "cannot load " + key + " (" + tried + ")";
  return nullptr;
}

void* find_symbol(void* handle, const char* name) {
  return handle ? dlsym(handle, name) : nullptr;
}

}  // namespace sk::gl::detail
