#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "osmesa_gl.h"
#include "render_camera.h"
#include "render_culling.h"
#include "render_shaders.h"
#include "repose/image/render.h"

namespace repose::image {

using detail::Camera;
using detail::GlApi;

namespace {

std::array<GLfloat, 3> rgb(const cv::Scalar& bgr) {
  return {static_cast<GLfloat>(bgr[2] / 255), static_cast<GLfloat>(bgr[1] / 255), static_cast<GLfloat>(bgr[0] / 255)};
}

}  // namespace

struct HeapRenderer::Impl {
  explicit Impl(const std::string& library) : context(library) {
    const GlApi& g = context.gl();
    fastSpheres = link("sphere", "", detail::kSphereVertexShader, detail::kSphereFragmentShader);
    exactSpheres =
        link("sphere", "#define EXACT_DEPTH 1\n", detail::kSphereVertexShader, detail::kSphereFragmentShader);
    resolve = link("resolve", "", detail::kResolveVertexShader, detail::kResolveFragmentShader);
    g.glGenVertexArrays(1, &sphereVao);
    g.glGenVertexArrays(1, &emptyVao);  // the core profile draws nothing without a bound VAO
    g.glGenBuffers(1, &sphereBuffer);
    g.glBindVertexArray(sphereVao);
    g.glBindBuffer(GL_ARRAY_BUFFER, sphereBuffer);
    g.glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(detail::ViewSphere), nullptr);
    g.glEnableVertexAttribArray(0);
    g.glVertexAttribDivisor(0, 1);  // one sphere per instance, four corners per quad
    g.glGenFramebuffers(1, &superFbo);
    g.glGenFramebuffers(1, &finalFbo);
    g.glGenTextures(1, &superColour);
    g.glGenRenderbuffers(1, &superDepth);
    g.glGenRenderbuffers(1, &finalColour);
    g.glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    checkErrors("setting up the renderer");
  }

  ~Impl() {
    // The context must be current for the deletes; if it cannot be, destroying it frees them.
    try {
      context.makeCurrent();
      const GlApi& g = context.gl();
      g.glDeleteFramebuffers(1, &superFbo);
      g.glDeleteFramebuffers(1, &finalFbo);
      g.glDeleteTextures(1, &superColour);
      g.glDeleteRenderbuffers(1, &superDepth);
      g.glDeleteRenderbuffers(1, &finalColour);
      g.glDeleteBuffers(1, &sphereBuffer);
      g.glDeleteVertexArrays(1, &sphereVao);
      g.glDeleteVertexArrays(1, &emptyVao);
      for (GLuint p : {fastSpheres, exactSpheres, resolve}) g.glDeleteProgram(p);
    } catch (const RenderError&) {
    }
  }

  GLuint compile(GLenum type, const std::string& source, const std::string& what) {
    const GlApi& g = context.gl();
    const GLuint s = g.glCreateShader(type);
    const char* text = source.c_str();
    g.glShaderSource(s, 1, &text, nullptr);
    g.glCompileShader(s);
    GLint ok = 0;
    g.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = infoLog(s, true);
      g.glDeleteShader(s);
      throw RenderError(what + " shader does not compile: " + log);
    }
    return s;
  }

  GLuint link(const std::string& what, const std::string& defines, const char* vertex, const char* fragment) {
    const GlApi& g = context.gl();
    const std::string header = "#version 330 core\n" + defines;
    const GLuint vs = compile(GL_VERTEX_SHADER, header + vertex, what + " vertex");
    const GLuint fs = compile(GL_FRAGMENT_SHADER, header + fragment, what + " fragment");
    const GLuint program = g.glCreateProgram();
    g.glAttachShader(program, vs);
    g.glAttachShader(program, fs);
    g.glLinkProgram(program);
    g.glDeleteShader(vs);
    g.glDeleteShader(fs);
    GLint ok = 0;
    g.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw RenderError(what + " shader program does not link: " + infoLog(program, false));
    return program;
  }

  std::string infoLog(GLuint object, bool shader) const {
    const GlApi& g = context.gl();
    std::string log(4096, '\0');
    GLsizei n = 0;
    if (shader)
      g.glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), &n, log.data());
    else
      g.glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), &n, log.data());
    log.resize(static_cast<std::size_t>(n));
    return log;
  }

  void checkErrors(const char* step) const {
    const GLenum e = context.gl().glGetError();
    if (e != GL_NO_ERROR) throw RenderError(std::string("OpenGL error ") + std::to_string(e) + " while " + step);
  }

  void checkComplete(const char* which, int width, int height) const {
    const GLenum status = context.gl().glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(std::string(which) + " framebuffer of " + std::to_string(width) + " x " +
                        std::to_string(height) + " px is incomplete (status " + std::to_string(status) + ")");
  }

  // The supersampled framebuffer (colour as a texture, for the resolve pass) and the final one.
  void ensureFramebuffers(const Camera& c, int width, int height) {
    if (c.width > maxSize || c.height > maxSize)
      throw RenderError("render of " + std::to_string(c.width) + " x " + std::to_string(c.height) +
                        " px (image times supersampling) exceeds the GL limit of " + std::to_string(maxSize) +
                        " px: lower the size or the supersampling");
    const GlApi& g = context.gl();
    if (c.width != superWidth || c.height != superHeight) {
      g.glBindFramebuffer(GL_FRAMEBUFFER, superFbo);
      g.glBindTexture(GL_TEXTURE_2D, superColour);
      g.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, c.width, c.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, superColour, 0);
      g.glBindRenderbuffer(GL_RENDERBUFFER, superDepth);
      g.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, c.width, c.height);
      g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, superDepth);
      checkComplete("supersampled", c.width, c.height);
      superWidth = c.width, superHeight = c.height;
    }
    if (width != finalWidth || height != finalHeight) {
      g.glBindFramebuffer(GL_FRAMEBUFFER, finalFbo);
      g.glBindRenderbuffer(GL_RENDERBUFFER, finalColour);
      g.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
      g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, finalColour);
      checkComplete("image", width, height);
      finalWidth = width, finalHeight = height;
    }
  }

  // The plate: a band of the plate colour below the base, cleared before the spheres so that
  // spheres resting on it are drawn over it.
  void drawPlate(const Camera& c, const RenderOptions& o) const {
    const GlApi& g = context.gl();
    const double k = o.supersampling, s = k * o.pxPerMm;
    const double halfWidth = o.plateWidthMm > 0 ? s * o.plateWidthMm / 2 : c.width;
    const int x0 = std::max(0, static_cast<int>(std::lround(c.principalColumn - halfWidth)));
    const int x1 = std::min(c.width, static_cast<int>(std::lround(c.principalColumn + halfWidth)));
    const double baseRow = k * o.baseRowFraction * o.height;
    const int rowTop = std::max(0, static_cast<int>(std::lround(baseRow)));
    const int rowBottom = o.plateThicknessMm > 0
                              ? std::min(c.height, static_cast<int>(std::lround(baseRow + s * o.plateThicknessMm)))
                              : c.height;
    if (x1 <= x0 || rowBottom <= rowTop) return;
    g.glEnable(GL_SCISSOR_TEST);
    g.glScissor(x0, c.height - rowBottom, x1 - x0, rowBottom - rowTop);  // GL rows count from the bottom
    const auto plate = rgb(o.plateBgr);
    g.glClearColor(plate[0], plate[1], plate[2], 1);
    g.glClear(GL_COLOR_BUFFER_BIT);
    g.glDisable(GL_SCISSOR_TEST);
  }

  void drawSpheres(const Camera& c, const RenderOptions& o) const {
    if (c.spheres.empty()) return;
    const GlApi& g = context.gl();
    const GLuint program = o.exactDepth ? exactSpheres : fastSpheres;
    g.glUseProgram(program);
    auto uniform = [&](const char* name) { return g.glGetUniformLocation(program, name); };
    g.glUniform2f(uniform("framebuffer"), static_cast<GLfloat>(c.width), static_cast<GLfloat>(c.height));
    g.glUniform2f(uniform("principal"), static_cast<GLfloat>(c.principalColumn), static_cast<GLfloat>(c.principalRow));
    g.glUniform1f(uniform("scale"), static_cast<GLfloat>(c.scale));
    g.glUniform1i(uniform("perspective"), c.perspective ? 1 : 0);
    g.glUniform2f(uniform("depthRange"), static_cast<GLfloat>(c.nearMm), static_cast<GLfloat>(c.farMm));
    const auto seed = rgb(o.seedBgr);
    g.glUniform3f(uniform("colour"), seed[0], seed[1], seed[2]);
    g.glUniform1f(uniform("shading"), static_cast<GLfloat>(o.shading));
    // Towards the light: from the camera's upper left, normalised (−0.4, 0.6, −0.7).
    g.glUniform3f(uniform("light"), -0.4193f, 0.6290f, -0.6547f);
    g.glBindVertexArray(sphereVao);
    g.glBindBuffer(GL_ARRAY_BUFFER, sphereBuffer);
    g.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.spheres.size() * sizeof(detail::ViewSphere)),
                   c.spheres.data(), GL_STREAM_DRAW);
    g.glEnable(GL_DEPTH_TEST);
    g.glDepthFunc(GL_LESS);
    g.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(c.spheres.size()));
    g.glDisable(GL_DEPTH_TEST);
  }

  // Box-averages the supersampled image into the final framebuffer.
  void drawResolve(const RenderOptions& o) const {
    const GlApi& g = context.gl();
    g.glBindFramebuffer(GL_FRAMEBUFFER, finalFbo);
    g.glViewport(0, 0, o.width, o.height);
    g.glUseProgram(resolve);
    g.glActiveTexture(GL_TEXTURE0);
    g.glBindTexture(GL_TEXTURE_2D, superColour);
    g.glUniform1i(g.glGetUniformLocation(resolve, "supersampled"), 0);
    g.glUniform1i(g.glGetUniformLocation(resolve, "factor"), o.supersampling);
    g.glBindVertexArray(emptyVao);
    g.glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  cv::Mat render(std::span<const Sphere> spheres, const RenderOptions& o) {
    Camera c = detail::makeCamera(spheres, o);
    if (o.cullHidden) detail::cullHiddenSpheres(c);
    context.makeCurrent();
    const GlApi& g = context.gl();
    ensureFramebuffers(c, o.width, o.height);
    g.glBindFramebuffer(GL_FRAMEBUFFER, superFbo);
    g.glViewport(0, 0, c.width, c.height);
    const auto background = rgb(o.backgroundBgr);
    g.glClearColor(background[0], background[1], background[2], 1);
    g.glClearDepth(1);
    g.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (o.drawPlate) drawPlate(c, o);
    drawSpheres(c, o);
    drawResolve(o);
    cv::Mat bgra(o.height, o.width, CV_8UC4);
    g.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    g.glReadPixels(0, 0, o.width, o.height, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data);
    checkErrors("rendering the heap");
    cv::flip(bgra, bgra, 0);  // GL rows count from the bottom
    cv::Mat bgr;
    cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }

  detail::OsMesaContext context;
  GLuint fastSpheres = 0, exactSpheres = 0, resolve = 0;
  GLuint sphereVao = 0, emptyVao = 0, sphereBuffer = 0;
  GLuint superFbo = 0, finalFbo = 0, superColour = 0, superDepth = 0, finalColour = 0;
  GLint maxSize = 0;
  int superWidth = 0, superHeight = 0, finalWidth = 0, finalHeight = 0;
};

HeapRenderer::HeapRenderer(const std::string& osmesaLibrary) : impl_(std::make_unique<Impl>(osmesaLibrary)) {}
HeapRenderer::~HeapRenderer() = default;
HeapRenderer::HeapRenderer(HeapRenderer&&) noexcept = default;
HeapRenderer& HeapRenderer::operator=(HeapRenderer&&) noexcept = default;

cv::Mat HeapRenderer::render(std::span<const Sphere> spheres, const RenderOptions& options) {
  return impl_->render(spheres, options);
}

std::string HeapRenderer::description() const {
  impl_->context.makeCurrent();
  const GlApi& g = impl_->context.gl();
  auto text = [&](GLenum name) {
    const auto* s = g.glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

cv::Mat renderHeap(std::span<const Sphere> spheres, const RenderOptions& options) {
  HeapRenderer renderer;
  return renderer.render(spheres, options);
}

}  // namespace repose::image
