#pragma once

#include <iosfwd>

#include "SceneLoading.h"

namespace pivot::app {

/// A few lines that tell what a scene holds: room, box, robot, grasps free at start and goal.
void printSceneSummary(const LoadedScene& loaded, std::ostream& out);

}  // namespace pivot::app
