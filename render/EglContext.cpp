#include "EglContext.h"

#include <cstring>
#include <vector>

#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "Gl.h"

namespace pivot::render {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

// A display from the device platform: the first device whose display initializes. Mesa lists
// a software device (llvmpipe) when there is no GPU.
EGLDisplay openDeviceDisplay(const char* clientExtensions) {
  if (!hasExtension(clientExtensions, "EGL_EXT_platform_device")) return EGL_NO_DISPLAY;
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (queryDevices == nullptr || getPlatformDisplay == nullptr) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!queryDevices(count, devices.data(), &count)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay openSurfacelessDisplay(const char* clientExtensions) {
  if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) return EGL_NO_DISPLAY;
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  return EGL_NO_DISPLAY;
}

}  // namespace

Status EglContext::create(Size size, std::unique_ptr<EglContext>& out, EglPlatform platforms) {
  out.reset();
  if (size.width <= 0 || size.height <= 0) return Status::failed("image size must be positive");
  std::unique_ptr<EglContext> c(new EglContext());
  c->size_ = size;

  // Client extensions: queried without a display (EGL_EXT_client_extensions).
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  EGLDisplay display = EGL_NO_DISPLAY;
  if (platforms != EglPlatform::Surfaceless) {
    display = openDeviceDisplay(client);
    c->platform_ = "device";
  }
  if (display == EGL_NO_DISPLAY && platforms != EglPlatform::Device) {
    display = openSurfacelessDisplay(client);
    c->platform_ = "surfaceless";
  }
  if (display == EGL_NO_DISPLAY)
    return Status::noDisplay(client == nullptr
                                 ? "no EGL client extensions (is an EGL vendor library installed?)"
                                 : "neither the EGL device nor the surfaceless platform has a "
                                   "usable display");
  c->display_ = display;

  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    return Status::noDisplay("the EGL display lacks EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API))
    return Status::noDisplay("EGL cannot bind the OpenGL API: " + eglErrorName(eglGetError()));

  // No surface will be made, so any surface type goes.
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE,     8, EGL_GREEN_SIZE,      8,
                                  EGL_BLUE_SIZE,    8, EGL_ALPHA_SIZE,      8,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs < 1)
    return Status::noDisplay("no EGL config for OpenGL with RGBA8");

  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   3,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   3,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT)
    return Status::noDisplay("cannot create an OpenGL 3.3 core context: " +
                             eglErrorName(eglGetError()));
  c->context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return Status::noDisplay("cannot make the OpenGL context current: " +
                             eglErrorName(eglGetError()));

  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (renderer == nullptr)
    return Status::noDisplay("OpenGL calls do not reach the context (GL_RENDERER is null)");
  c->renderer_ = reinterpret_cast<const char*>(renderer);

  if (Status s = c->createFramebuffers(); !s.ok()) return s;
  out = std::move(c);
  return Status::success();
}

Status EglContext::createFramebuffers() {
  // A colour and a depth buffer (the perspective view needs one) of `samples` samples.
  auto makeTarget = [this](int samples, unsigned& fbo, unsigned& color, unsigned& depth) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto storage = [&](unsigned& buffer, GLenum format) {
      glGenRenderbuffers(1, &buffer);
      glBindRenderbuffer(GL_RENDERBUFFER, buffer);
      if (samples > 1)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, size_.width,
                                         size_.height);
      else
        glRenderbufferStorage(GL_RENDERBUFFER, format, size_.width, size_.height);
    };
    storage(color, GL_RGBA8);
    storage(depth, GL_DEPTH_COMPONENT24);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  };

  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (size_.width > maxSize || size_.height > maxSize)
    return Status::failed("image size " + std::to_string(size_.width) + "x" +
                          std::to_string(size_.height) + " exceeds the renderer's limit of " +
                          std::to_string(maxSize));

  if (!makeTarget(1, resolveFbo_, resolveColor_, resolveDepth_))
    return Status::failed("the OpenGL framebuffer is incomplete");
  samples_ = maxSamples >= 4 ? 4 : 1;
  if (samples_ > 1 && !makeTarget(samples_, drawFbo_, drawColor_, drawDepth_)) samples_ = 1;
  if (samples_ == 1) {
    // Without multisampling, draw straight into the buffer that is read back.
    if (drawFbo_ != 0) glDeleteFramebuffers(1, &drawFbo_);
    if (drawColor_ != 0) glDeleteRenderbuffers(1, &drawColor_);
    if (drawDepth_ != 0) glDeleteRenderbuffers(1, &drawDepth_);
    drawFbo_ = resolveFbo_;
    drawColor_ = 0;
    drawDepth_ = 0;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  if (glGetError() != GL_NO_ERROR) return Status::failed("OpenGL error creating the framebuffers");
  return Status::success();
}

EglContext::~EglContext() {
  if (display_ == nullptr) return;
  if (context_ != nullptr &&
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_))) {
    if (drawFbo_ != 0 && drawFbo_ != resolveFbo_) glDeleteFramebuffers(1, &drawFbo_);
    if (drawColor_ != 0) glDeleteRenderbuffers(1, &drawColor_);
    if (drawDepth_ != 0) glDeleteRenderbuffers(1, &drawDepth_);
    if (resolveFbo_ != 0) glDeleteFramebuffers(1, &resolveFbo_);
    if (resolveColor_ != 0) glDeleteRenderbuffers(1, &resolveColor_);
    if (resolveDepth_ != 0) glDeleteRenderbuffers(1, &resolveDepth_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, static_cast<EGLContext>(context_));
  }
  // No eglTerminate: EGL hands every caller the same display for a device, without reference
  // counting here (no EGL_KHR_display_reference in Mesa 22), so terminating it would break the
  // other contexts on it. Initializing it again is a no-op, so nothing piles up.
}

Status EglContext::makeCurrent() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_)))
    return Status::failed("cannot make the OpenGL context current: " + eglErrorName(eglGetError()));
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  return Status::success();
}

Status EglContext::readPixels(Image& out) {
  if (Status s = makeCurrent(); !s.ok()) return s;
  const int w = size_.width, h = size_.height;
  if (drawFbo_ != resolveFbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(w) * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " reading the picture back");

  // OpenGL's row 0 is the bottom one; images put the top row first.
  out.width = w;
  out.height = h;
  out.rgba.resize(bottomUp.size());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row,
                bottomUp.data() + static_cast<std::size_t>(h - 1 - y) * row, row);
  return Status::success();
}

}  // namespace pivot::render
