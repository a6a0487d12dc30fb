#include "osmesa_gl.h"

#include <dlfcn.h>

#include "repose/image/render.h"

namespace repose::image::detail {

namespace {

void* openLibrary(const std::string& requested, std::string& tried) {
  if (!requested.empty()) {
    if (void* h = ::dlopen(requested.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
    tried = ::dlerror();
    return nullptr;
  }
  // The versioned name first: the unversioned link comes only with the -dev package.
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    if (void* h = ::dlopen(name, RTLD_NOW | RTLD_LOCAL)) return h;
    tried += (tried.empty() ? "" : "; ") + std::string(::dlerror());
  }
  return nullptr;
}

template <class F>
F symbol(void* library, const char* name) {
  void* p = ::dlsym(library, name);
  if (!p) throw RenderError(std::string("OSMesa library lacks ") + name);
  return reinterpret_cast<F>(p);
}

}  // namespace

OsMesaContext::OsMesaContext(const std::string& library) {
  std::string tried;
  library_ = openLibrary(library, tried);
  if (!library_) throw RenderError("cannot load OSMesa for off-screen rendering (install libosmesa6): " + tried);
  try {
    auto create = symbol<decltype(&::OSMesaCreateContextAttribs)>(library_, "OSMesaCreateContextAttribs");
    auto getProc = symbol<decltype(&::OSMesaGetProcAddress)>(library_, "OSMesaGetProcAddress");
    makeCurrent_ = symbol<decltype(&::OSMesaMakeCurrent)>(library_, "OSMesaMakeCurrent");
    destroy_ = symbol<decltype(&::OSMesaDestroyContext)>(library_, "OSMesaDestroyContext");
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = create(attributes, nullptr);
    if (!context_) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
    // Entry points: exported by libOSMesa itself, or through its GetProcAddress.
    auto lookup = [&](const char* name) -> void* {
      if (void* p = ::dlsym(library_, name)) return p;
      return reinterpret_cast<void*>(getProc(name));
    };
#define REPOSE_GL_LOAD(name)                                      \
  gl_.name = reinterpret_cast<decltype(gl_.name)>(lookup(#name)); \
  if (!gl_.name) throw RenderError("OSMesa provides no GL function " #name);
    REPOSE_GL_FUNCTIONS(REPOSE_GL_LOAD)
#undef REPOSE_GL_LOAD
    makeCurrent();
  } catch (...) {
    if (context_) destroy_(context_);
    ::dlclose(library_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  destroy_(context_);
  ::dlclose(library_);
}

void OsMesaContext::makeCurrent() {
  if (!makeCurrent_(context_, buffer_, GL_UNSIGNED_BYTE, 4, 4))
    throw RenderError("OSMesa could not make its context current");
}

}  // namespace repose::image::detail
