// OSMesa backend: libOSMesa loaded with dlopen, contexts made by OSMesaCreateContextAttribs
// (compatibility or core profile; OSMesa has no OpenGL ES). A small RGBA8 default buffer
// exists only because OSMesaMakeCurrent needs one; rendering goes into FBOs.
#include <GL/osmesa.h>
#include <fmt/format.h>

#include <vector>

#include "gl/backends.h"
#include "gl/dynlib.h"

namespace sk::gl::detail {

namespace {

struct OSMesaApi {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaGetCurrentContext) GetCurrentContext = nullptr;
  decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// Loaded once; nullptr (with *error) when libOSMesa or one of its functions is missing.
const OSMesaApi* osmesa_api(std::string* error) {
  static std::string load_error;
  static const OSMesaApi* api = [] () -> const OSMesaApi* {
    static OSMesaApi a;
    if (!load_symbols({"libOSMesa.so.8", "libOSMesa.so"}, "libOSMesa",
                      {{"OSMesaCreateContextAttribs", a.CreateContextAttribs},
                       {"OSMesaDestroyContext", a.DestroyContext},
                       {"OSMesaMakeCurrent", a.MakeCurrent},
                       {"OSMesaGetCurrentContext", a.GetCurrentContext},
                       {"OSMesaGetProcAddress", a.GetProcAddress}},
                      &load_error))
      return nullptr;
    return &a;
  }();
  if (!api) *error = load_error;
  return api;
}

void* osmesa_get_proc(const char* name) {
  std::string ignored;
  const OSMesaApi* api = osmesa_api(&ignored);
  return api ? reinterpret_cast<void*>(api->GetProcAddress(name)) : nullptr;
}

constexpr int kDefaultSize = 16;  // the default buffer nobody draws into

class OSMesaContextImpl final : public Context {
 public:
  OSMesaContextImpl(const ContextRequest& r, const OSMesaApi* api, OSMesaContext ctx)
      : Context(r), api_(api), ctx_(ctx), buffer_(4 * kDefaultSize * kDefaultSize) {}
  ~OSMesaContextImpl() override {
    // OSMesaDestroyContext unbinds the context if it is current.
    if (ctx_) api_->DestroyContext(ctx_);
  }
  bool make_current() override {
    before_bind();
    bool ok = api_->MakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kDefaultSize,
                                kDefaultSize) == GL_TRUE;
    after_bind(ok);
    return ok;
  }
  void release_current() override {
    if (api_->GetCurrentContext() == ctx_) api_->MakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  bool finish_init(std::string* error) { return init(&osmesa_get_proc, error); }

 private:
  const OSMesaApi* api_;
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context(const ContextRequest& r, std::string* error) {
  if (r.profile == Profile::ES) {
    *error = describe(r) + ": OSMesa has no OpenGL ES contexts (use the EGL backend)";
    return nullptr;
  }
  std::string why;
  const OSMesaApi* api = osmesa_api(&why);
  if (!api) {
    *error = describe(r) + ": " + why;
    return nullptr;
  }
  const int attribs[] = {
      OSMESA_FORMAT, OSMESA_RGBA,
      OSMESA_DEPTH_BITS, 24,
      OSMESA_STENCIL_BITS, 8,
      OSMESA_ACCUM_BITS, 0,
      OSMESA_PROFILE, r.profile == Profile::Core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, r.major,
      OSMESA_CONTEXT_MINOR_VERSION, r.minor,
      0};
  OSMesaContext ctx = api->CreateContextAttribs(attribs, nullptr);
  if (!ctx) {
    // create_context() adds what the driver offers (llvmpipe: compatibility 2.1-4.5 and
    // core 3.2-4.5; softpipe: 3.3 of either).
    *error = describe(r) + ": OSMesaCreateContextAttribs failed (version/profile not available)";
    return nullptr;
  }
  auto c = std::make_unique<OSMesaContextImpl>(r, api, ctx);
  if (!c->make_current()) {
    *error = describe(r) + ": OSMesaMakeCurrent failed";
    return nullptr;
  }
  if (!c->finish_init(error)) return nullptr;
  return c;
}

}  // namespace sk::gl::detail
