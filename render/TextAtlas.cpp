#include "TextAtlas.h"

#include <imgui.h>

#include <cmath>

#include "Gl.h"

namespace pivot::render {

TextAtlas::TextAtlas() : atlas_(std::make_unique<ImFontAtlas>()) {}

TextAtlas::~TextAtlas() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
}

Status TextAtlas::create(std::unique_ptr<TextAtlas>& out) {
  out.reset();
  std::unique_ptr<TextAtlas> t(new TextAtlas());
  t->font_ = t->atlas_->AddFontDefault();
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  t->atlas_->GetTexDataAsAlpha8(&pixels, &w, &h);
  if (t->font_ == nullptr || pixels == nullptr) return Status::failed("cannot build the font");
  glGenTextures(1, &t->texture_);
  glBindTexture(GL_TEXTURE_2D, t->texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
  // Pixel-exact glyphs: the quads are placed on whole pixels.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " making the font texture");
  out = std::move(t);
  return Status::success();
}

double TextAtlas::lineHeight() const {
  return font_->FontSize;
}

double TextAtlas::width(const std::string& text) const {
  double w = 0.0;
  for (unsigned char c : text)
    if (const ImFontGlyph* g = font_->FindGlyph(c)) w += g->AdvanceX;
  return w;
}

void TextAtlas::text(std::vector<TextVertex>& out, double x, double y, const std::string& text,
                     Rgba colour) const {
  float pen = static_cast<float>(std::round(x));
  const float top = static_cast<float>(std::round(y));
  for (unsigned char c : text) {
    const ImFontGlyph* g = font_->FindGlyph(c);
    if (g == nullptr) continue;
    if (g->Visible) {
      const float x0 = pen + g->X0, x1 = pen + g->X1, y0 = top + g->Y0, y1 = top + g->Y1;
      const TextVertex q[4] = {{x0, y0, g->U0, g->V0, colour.r, colour.g, colour.b, colour.a},
                               {x1, y0, g->U1, g->V0, colour.r, colour.g, colour.b, colour.a},
                               {x1, y1, g->U1, g->V1, colour.r, colour.g, colour.b, colour.a},
                               {x0, y1, g->U0, g->V1, colour.r, colour.g, colour.b, colour.a}};
      for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(q[k]);
    }
    pen += g->AdvanceX;
  }
}

void TextAtlas::rect(std::vector<TextVertex>& out, double x0, double y0, double x1, double y1,
                     Rgba colour) const {
  const ImVec2 w = atlas_->TexUvWhitePixel;
  const float a = static_cast<float>(x0), b = static_cast<float>(x1), c = static_cast<float>(y0),
              d = static_cast<float>(y1);
  const TextVertex q[4] = {{a, c, w.x, w.y, colour.r, colour.g, colour.b, colour.a},
                           {b, c, w.x, w.y, colour.r, colour.g, colour.b, colour.a},
                           {b, d, w.x, w.y, colour.r, colour.g, colour.b, colour.a},
                           {a, d, w.x, w.y, colour.r, colour.g, colour.b, colour.a}};
  for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(q[k]);
}

}  // namespace pivot::render
