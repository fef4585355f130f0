#pragma once

#include <memory>
#include <string>
#include <vector>

#include "Palette.h"
#include "Status.h"

struct ImFontAtlas;
struct ImFont;

namespace pivot::render {

/// A screen-space vertex in pixels (row 0 at the top) with a texture coordinate in the atlas.
struct TextVertex {
  float x, y;
  float u, v;
  float r, g, b, a;
};

/// Dear ImGui's built-in font (ProggyClean, 13 px) baked into a texture, for labels drawn by
/// the renderer itself: no ImGui context needed, so headless pictures get the same text as the
/// GUI. The texture belongs to the context current at create().
class TextAtlas {
 public:
  static Status create(std::unique_ptr<TextAtlas>& out);
  TextAtlas(const TextAtlas&) = delete;
  TextAtlas& operator=(const TextAtlas&) = delete;
  ~TextAtlas();

  double lineHeight() const;
  double width(const std::string& text) const;
  /// Appends the quads of `text` with its top-left corner at (x, y).
  void text(std::vector<TextVertex>& out, double x, double y, const std::string& text,
            Rgba colour) const;
  /// Appends a filled rectangle (through the atlas's white texel).
  void rect(std::vector<TextVertex>& out, double x0, double y0, double x1, double y1,
            Rgba colour) const;
  unsigned texture() const { return texture_; }

 private:
  TextAtlas();
  std::unique_ptr<ImFontAtlas> atlas_;
  ImFont* font_ = nullptr;
  unsigned texture_ = 0;
};

}  // namespace pivot::render
