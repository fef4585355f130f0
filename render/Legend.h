#pragma once

#include <string>
#include <vector>

#include "DrawList.h"
#include "TextAtlas.h"

namespace pivot::render {

/// One line of the legend: a marker or a band of colour, and what it stands for.
struct LegendEntry {
  enum class Swatch { Marker, Band, Box };
  Swatch swatch = Swatch::Band;
  MarkerShape shape = MarkerShape::Disc;
  Rgba colour;
  std::string label;
};

/// The panel's width in pixels.
double legendPanelWidth(const std::vector<LegendEntry>& entries, const TextAtlas& atlas);

/// The legend as a panel in the picture's top-right corner: the panel, bands and text as
/// screen-space quads in `text`, marker swatches in `markers` (pixel coordinates, z = 0).
void buildLegend(const std::vector<LegendEntry>& entries, const TextAtlas& atlas, double width,
                 double top, std::vector<TextVertex>& text, DrawList& markers);

}  // namespace pivot::render
