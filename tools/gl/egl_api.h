// Internal: the EGL entry points the EGL backend uses, loaded from libEGL.so.1 with dlopen.
#pragma once
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

namespace sk::gl::detail {

struct EglApi {
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  // Extensions, through eglGetProcAddress (null when absent).
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceStringEXT = nullptr;
};

// Loaded once; nullptr (with *error) when libEGL or a core EGL function is missing.
const EglApi* egl_api(std::string* error);

// "EGL_BAD_MATCH" or the hex value.
std::string egl_error_name(EGLint e);

// Whether the space-separated extension string `list` (may be null) contains `name`.
bool egl_has_extension(const char* list, const char* name);

}  // namespace sk::gl::detail
