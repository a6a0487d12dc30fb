#pragma once

// libOSMesa opened at run time (dlopen) and the GL entry points the renderer uses, looked up
// in it: a machine without OSMesa can still run everything but rendering, and gets a clear
// error from it. Private to libimage.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

namespace repose::image::detail {

// Every GL function the renderer calls; the prototypes only give the pointer types.
#define REPOSE_GL_FUNCTIONS(X)                                                                                         \
  X(glGetString)                                                                                                       \
  X(glGetError)                                                                                                        \
  X(glGetIntegerv)                                                                                                     \
  X(glViewport)                                                                                                        \
  X(glEnable) X(glDisable) X(glDepthFunc) X(glClearColor) X(glClearDepth) X(glClear) X(glScissor) X(glReadPixels)      \
      X(glPixelStorei) X(glFinish) X(glGenFramebuffers) X(glBindFramebuffer) X(glFramebufferRenderbuffer)              \
          X(glCheckFramebufferStatus) X(glDeleteFramebuffers) X(glGenRenderbuffers) X(glBindRenderbuffer)              \
              X(glRenderbufferStorage) X(glDeleteRenderbuffers) X(glCreateShader) X(glShaderSource) X(glCompileShader) \
                  X(glGetShaderiv) X(glGetShaderInfoLog) X(glDeleteShader) X(glCreateProgram) X(glAttachShader)        \
                      X(glLinkProgram) X(glGetProgramiv) X(glGetProgramInfoLog) X(glDeleteProgram) X(glUseProgram)     \
                          X(glGetUniformLocation) X(glUniform1i) X(glUniform1f) X(glUniform2f) X(glUniform3f)          \
                              X(glGenVertexArrays) X(glBindVertexArray) X(glDeleteVertexArrays) X(glGenBuffers)        \
                                  X(glBindBuffer) X(glBufferData) X(glDeleteBuffers) X(glVertexAttribPointer)          \
                                      X(glEnableVertexAttribArray) X(glVertexAttribDivisor) X(glDrawArraysInstanced)   \
                                          X(glDrawArrays) X(glGenTextures) X(glBindTexture) X(glTexImage2D)            \
                                              X(glTexParameteri) X(glDeleteTextures) X(glFramebufferTexture2D)         \
                                                  X(glActiveTexture)

struct GlApi {
#define REPOSE_GL_POINTER(name) decltype(&::name) name = nullptr;  // NOLINT(bugprone-macro-parentheses): a declarator
  REPOSE_GL_FUNCTIONS(REPOSE_GL_POINTER)
#undef REPOSE_GL_POINTER
};

/// An OSMesa core-profile context (GL ≥ 3.3) bound to a tiny buffer of its own; the renderer
/// draws into framebuffer objects. Owns the library handle.
class OsMesaContext {
 public:
  /// Throws RenderError naming the library or the failing step.
  explicit OsMesaContext(const std::string& library);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Binds the context to the calling thread. Throws RenderError on failure.
  void makeCurrent();
  const GlApi& gl() const { return gl_; }

 private:
  void* library_ = nullptr;
  OSMesaContext context_ = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent_ = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_ = nullptr;
  unsigned char buffer_[4 * 4 * 4] = {};
  GlApi gl_;
};

}  // namespace repose::image::detail
