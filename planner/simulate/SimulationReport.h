#pragma once

#include <string>

#include "scene/JsonReader.h"
#include "simulate/PhysicsReplay.h"

namespace pivot {

/// A pivot-simulation/1 document (docs/formats.md): the verdict, the settings, the figures and
/// one column per sampled quantity, for the scene and motion files named.
Json simulationReportJson(const SimulationResult& result, const PhysicsSettings& settings,
                          const std::string& sceneFile, const std::string& motionFile);

/// The verdict and the main figures on one line: "upright, box 1.2 cm and 0.8 deg from its goal,
/// ..." or the failure first.
std::string simulationLine(const SimulationResult& result);

}  // namespace pivot
