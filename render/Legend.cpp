#include "Legend.h"

#include <algorithm>
#include <cmath>

namespace pivot::render {

namespace {
constexpr double kPad = 6.0, kSwatch = 18.0, kMargin = 8.0;
}  // namespace

double legendPanelWidth(const std::vector<LegendEntry>& entries, const TextAtlas& atlas) {
  double labels = 0.0;
  for (const LegendEntry& e : entries) labels = std::max(labels, atlas.width(e.label));
  return kPad + kSwatch + 4.0 + labels + kPad;
}

void buildLegend(const std::vector<LegendEntry>& entries, const TextAtlas& atlas, double width,
                 double top, std::vector<TextVertex>& text, DrawList& markers) {
  if (entries.empty()) return;
  const double row = atlas.lineHeight() + 3.0;
  const double w = legendPanelWidth(entries, atlas);
  const double h = kPad * 2 + row * static_cast<double>(entries.size()) - 3.0;
  const double x0 = std::round(width - kMargin - w), y0 = std::round(top + kMargin);
  atlas.rect(text, x0, y0, x0 + w, y0 + h, palette::kLegendPanel);
  double y = y0 + kPad;
  for (const LegendEntry& e : entries) {
    const double cx = x0 + kPad + kSwatch / 2, cy = y + atlas.lineHeight() / 2;
    switch (e.swatch) {
      case LegendEntry::Swatch::Marker:
        // Markers are point sprites: their centre on a pixel centre keeps them symmetric.
        markers.marker(std::floor(cx) + 0.5, std::floor(cy) + 0.5, 0.0, e.shape, 9.0, e.colour);
        break;
      case LegendEntry::Swatch::Band:
        atlas.rect(text, cx - kSwatch / 2, cy - 1.5, cx + kSwatch / 2, cy + 1.5, e.colour);
        break;
      case LegendEntry::Swatch::Box:
        atlas.rect(text, cx - 6, cy - 5, cx + 6, cy + 5, e.colour);
        break;
    }
    atlas.text(text, x0 + kPad + kSwatch + 4.0, y, e.label, palette::kLegendText);
    y += row;
  }
}

}  // namespace pivot::render
