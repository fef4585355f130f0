#include "Layers.h"

#include <sstream>

namespace pivot::render {
namespace {

constexpr Layer kAll[] = {Layer::Grid,      Layer::Obstacles, Layer::Boxes,  Layer::Object,
                          Layer::Grasps,    Layer::Regrasp,   Layer::Walk,   Layer::Diffusion,
                          Layer::Plan,      Layer::Robot,     Layer::Legend, Layer::Contacts,
                          Layer::Footprints};

}  // namespace

LayerSet LayerSet::all() {
  LayerSet s;
  for (Layer l : kAll) s.set(l, true);
  return s;
}

LayerSet LayerSet::defaults() {
  LayerSet s = all();
  s.set(Layer::Walk, false);
  s.set(Layer::Footprints, false);
  return s;
}

bool LayerSet::showsRoadmap(const RoadmapRef& ref) const {
  switch (ref.kind) {
    case RoadmapRef::Kind::Object:
      return has(Layer::Object);
    case RoadmapRef::Kind::Regrasp:
      return has(Layer::Regrasp);
    case RoadmapRef::Kind::Walk:
      return has(Layer::Walk);
    case RoadmapRef::Kind::Grasp:
      return has(Layer::Grasps) && showsGrasp(ref.grasp);
  }
  return false;
}

void LayerSet::set(Layer l, bool on) {
  if (on)
    bits |= static_cast<std::uint32_t>(l);
  else
    bits &= ~static_cast<std::uint32_t>(l);
}

const char* layerName(Layer l) {
  switch (l) {
    case Layer::Grid:
      return "grid";
    case Layer::Obstacles:
      return "obstacles";
    case Layer::Boxes:
      return "boxes";
    case Layer::Object:
      return "object";
    case Layer::Grasps:
      return "grasps";
    case Layer::Regrasp:
      return "regrasp";
    case Layer::Walk:
      return "walk";
    case Layer::Diffusion:
      return "diffusion";
    case Layer::Plan:
      return "plan";
    case Layer::Robot:
      return "robot";
    case Layer::Legend:
      return "legend";
    case Layer::Contacts:
      return "contacts";
    case Layer::Footprints:
      return "footprints";
  }
  return "?";
}

std::optional<LayerSet> parseLayers(const std::string& text, std::string& error) {
  LayerSet s;
  bool someGrasp = false;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "all") {
      s = LayerSet::all();
      continue;
    }
    if (name == "none") {
      s = LayerSet{};
      continue;
    }
    if (name.rfind("grasp:", 0) == 0) {
      const std::string digits = name.substr(6);
      if (digits.empty() || digits.size() > 2 ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        error = "'" + name + "' is not grasp:<index> with an index from 0 to 63";
        return std::nullopt;
      }
      const int g = std::stoi(digits);
      if (g > 63) {
        error = "'" + name + "' is not grasp:<index> with an index from 0 to 63";
        return std::nullopt;
      }
      if (!someGrasp) s.grasps = 0;
      someGrasp = true;
      s.grasps |= std::uint64_t{1} << g;
      s.set(Layer::Grasps, true);
      continue;
    }
    bool known = false;
    for (Layer l : kAll)
      if (name == layerName(l)) {
        s.set(l, true);
        known = true;
      }
    if (!known) {
      error = "unknown layer '" + name + "', expected a comma-separated list of";
      for (Layer l : kAll) error += std::string(" ") + layerName(l);
      error += ", all, none or grasp:<index>";
      return std::nullopt;
    }
  }
  return s;
}

}  // namespace pivot::render
