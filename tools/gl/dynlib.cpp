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

bool load_symbols(std::initializer_list<const char*> libraries, const char* label,
                  std::initializer_list<SymbolSlot> symbols, std::string* error) {
  void* lib = open_library(libraries, error);
  if (!lib) return false;
  std::string missing;
  for (const SymbolSlot& s : symbols) {
    void* symbol = find_symbol(lib, s.name());
    s.store(symbol);
    if (symbol) continue;
    if (!missing.empty()) missing += ", ";
    missing += s.name();
  }
  if (missing.empty()) return true;
  if (error) *error = std::string(label) + " lacks " + missing;
  return false;
}

}  // namespace sk::gl::detail
