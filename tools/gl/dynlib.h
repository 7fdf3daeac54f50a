// Run-time loading of libOSMesa / libEGL with dlopen: a missing library becomes an error
// message instead of a loader failure. Handles stay open for the life of the process.
#pragma once
#include <initializer_list>
#include <string>
#include <type_traits>

namespace sk::gl::detail {

// Opens the first of `names` that loads (RTLD_NOW | RTLD_LOCAL) and caches the handle, so
// later calls are cheap. Returns nullptr and sets *error (every name tried, with dlerror).
void* open_library(std::initializer_list<const char*> names, std::string* error);

// dlsym wrapper; nullptr when absent.
void* find_symbol(void* handle, const char* name);

// One row of a symbol table: a symbol's name and the function pointer (any type) it fills.
class SymbolSlot {
 public:
  template <typename Fn>
  SymbolSlot(const char* name, Fn& fn) : name_(name), slot_(&fn), store_(&store_as<Fn>) {
    static_assert(std::is_function_v<std::remove_pointer_t<Fn>>, "a function pointer");
  }
  const char* name() const { return name_; }
  void store(void* symbol) const { store_(slot_, symbol); }

 private:
  template <typename Fn>
  static void store_as(void* slot, void* symbol) {
    *static_cast<Fn*>(slot) = reinterpret_cast<Fn>(symbol);
  }
  const char* name_;
  void* slot_;
  void (*store_)(void* slot, void* symbol);
};

// Opens the first of `libraries` that loads (open_library) and fills every slot of `symbols`.
// False when the library does not load (*error as open_library's) or lacks symbols
// (*error = "<label> lacks NAME, NAME"); the slots found are filled either way.
bool load_symbols(std::initializer_list<const char*> libraries, const char* label,
                  std::initializer_list<SymbolSlot> symbols, std::string* error);

}  // namespace sk::gl::detail
