// Loads sk::gl::Functions through a backend GetProcAddress and names GL error codes.
#include "gl/functions.h"

#include <fmt/format.h>

namespace sk::gl {

bool load(Functions& f, GetProcFn get, std::string* missing) {
  std::string absent;
#define SK_GL_LOAD(type, name, required)                          \
  f.name = reinterpret_cast<type>(get("gl" #name));               \
  if (!f.name && (required)) {                                    \
    if (!absent.empty()) absent += ", ";                          \
    absent += "gl" #name;                                         \
  }
  SK_GL_FUNCTION_LIST(SK_GL_LOAD)
#undef SK_GL_LOAD
  if (missing) *missing = absent;
  return absent.empty();
}

int function_count() {
  int n = 0;
#define SK_GL_COUNT(type, name, required) ++n;
  SK_GL_FUNCTION_LIST(SK_GL_COUNT)
#undef SK_GL_COUNT
  return n;
}

std::string error_name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    default: return fmt::format("0x{:04X}", static_cast<unsigned>(e));
  }
}

}  // namespace sk::gl
