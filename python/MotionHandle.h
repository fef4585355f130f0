#pragma once

#include <memory>
#include <optional>

#include "export/MotionTables.h"
#include "motion/Motion.h"
#include "robot/RobotModel.h"

namespace pivot::python {

/// A motion with the robot model it moves, and its floor contacts once asked for.
struct MotionHandle {
  Motion motion;
  std::shared_ptr<const RobotModel> model;

  /// Soles, footsteps and support polygons, computed on first use.
  const MotionContacts& contacts() const;

 private:
  mutable std::optional<MotionContacts> contacts_;
};

}  // namespace pivot::python
