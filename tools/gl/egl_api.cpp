// Loads libEGL.so.1 at run time and names EGL error codes.
#include "gl/egl_api.h"

#include <fmt/format.h>

#include <cstring>

#include "gl/dynlib.h"

namespace sk::gl::detail {

const EglApi* egl_api(std::string* error) {
  static std::string load_error;
  static const EglApi* api = []() -> const EglApi* {
    static EglApi a;
    if (!load_symbols({"libEGL.so.1", "libEGL.so"}, "libEGL",
                      {{"eglGetProcAddress", a.GetProcAddress},
                       {"eglGetError", a.GetError},
                       {"eglQueryString", a.QueryString},
                       {"eglInitialize", a.Initialize},
                       {"eglTerminate", a.Terminate},
                       {"eglBindAPI", a.BindAPI},
                       {"eglChooseConfig", a.ChooseConfig},
                       {"eglCreateContext", a.CreateContext},
                       {"eglDestroyContext", a.DestroyContext},
                       {"eglMakeCurrent", a.MakeCurrent},
                       {"eglGetCurrentContext", a.GetCurrentContext},
                       {"eglCreatePbufferSurface", a.CreatePbufferSurface},
                       {"eglDestroySurface", a.DestroySurface}},
                      &load_error))
      return nullptr;
    a.GetPlatformDisplayEXT = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        a.GetProcAddress("eglGetPlatformDisplayEXT"));
    a.QueryDevicesEXT =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(a.GetProcAddress("eglQueryDevicesEXT"));
    a.QueryDeviceStringEXT = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        a.GetProcAddress("eglQueryDeviceStringEXT"));
    return &a;
  }();
  if (!api) *error = load_error;
  return api;
}

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return fmt::format("EGL error 0x{:04X}", static_cast<unsigned>(e));
  }
}

bool egl_has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    bool start = p == list || p[-1] == ' ';
    bool end = p[n] == '\0' || p[n] == ' ';
    if (start && end) return true;
  }
  return false;
}

}  // namespace sk::gl::detail
