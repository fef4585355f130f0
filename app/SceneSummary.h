#pragma once

#include <iosfwd>

#include "SceneLoading.h"

namespace pivot::app {

/// A few lines that tell what a scene holds: room, box, robot, grasps free at start and goal.
void printSceneSummary(const LoadedScene& loaded, std::ostream& out);

/// A line per obstacle on what the planner sees of it: its footprint's polygons, holes, lines
/// and vertices, and the triangles left out as floor or as above the bodies. With `vertices`,
/// every outline's points too.
void printFootprints(const LoadedScene& loaded, bool vertices, std::ostream& out);

}  // namespace pivot::app
