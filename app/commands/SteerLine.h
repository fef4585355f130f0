#pragma once

#include <string>

#include "geometry/Pose2.h"

namespace pivot::app {

/// One input line of `pivot steer`: 'x0 y0 yaw0 x1 y1 yaw1', or blank, or anything else.
struct SteerLine {
  enum class Kind { Blank, Query, Bad };
  Kind kind = Kind::Blank;
  Pose2 from, to;  ///< set for a query
};

/// Reads one line: blank when it holds only spaces, tabs or a carriage return; a query when it
/// holds exactly six numbers, coordinates within ±limits::kCoordinate m and yaws within
/// ±limits::kAngle rad; bad otherwise.
SteerLine parseSteerLine(const std::string& line);

}  // namespace pivot::app
