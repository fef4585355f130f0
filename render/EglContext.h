#pragma once

#include <memory>
#include <string>

#include "Image.h"
#include "RenderContext.h"

namespace pivot::render {

/// Which EGL platforms EglContext::create may try: normally both, in order; tests pin one.
enum class EglPlatform { Any, Device, Surfaceless };

/// A headless OpenGL 3.3 core context through EGL, with no window, X server or GPU needed
/// (Mesa's llvmpipe is enough). It draws into a framebuffer object, multisampled (4x) where
/// GL_MAX_SAMPLES allows, and reads the picture back with readPixels().
class EglContext final : public RenderContext {
 public:
  /// Opens a display (EGL_EXT_platform_device first, then EGL_MESA_platform_surfaceless),
  /// creates the context and its framebuffers. On failure `out` stays empty.
  static Status create(Size size, std::unique_ptr<EglContext>& out,
                       EglPlatform platforms = EglPlatform::Any);

  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext() override;

  Status makeCurrent() override;
  Size size() const override { return size_; }

  /// Resolves the multisampled buffer and reads it, row 0 at the top.
  Status readPixels(Image& out);

  /// "device" or "surfaceless": the EGL platform the display came from.
  const std::string& platform() const { return platform_; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }
  /// Samples per pixel of the drawing framebuffer (1 when there is no multisampling).
  int samples() const { return samples_; }

 private:
  EglContext() = default;
  Status createFramebuffers();

  Size size_;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
  std::string renderer_;
  int samples_ = 1;
  // Multisampled, or the resolve one itself; then single-sampled, read back.
  unsigned drawFbo_ = 0, drawColor_ = 0, drawDepth_ = 0;
  unsigned resolveFbo_ = 0, resolveColor_ = 0, resolveDepth_ = 0;
};

}  // namespace pivot::render
