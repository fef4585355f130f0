#include "SteerLine.h"

#include <cmath>
#include <sstream>

#include "scene/InputLimits.h"

namespace pivot::app {

SteerLine parseSteerLine(const std::string& line) {
  SteerLine out;
  if (line.find_first_not_of(" \t\r") == std::string::npos) return out;
  std::istringstream in(line);
  double v[6];
  int n = 0;
  while (n < 6 && in >> v[n]) ++n;
  std::string rest;
  // Each number on its own, within the coordinates and angles a file may hold: a sum's
  // finiteness let 1e308 and -1e308 cancel, and their difference overflowed.
  bool inRange = true;
  for (int i = 0; i < n; ++i) {
    const double most = i % 3 == 2 ? limits::kAngle : limits::kCoordinate;
    inRange = inRange && std::isfinite(v[i]) && std::abs(v[i]) <= most;
  }
  if (n != 6 || (in >> rest) || !inRange) {
    out.kind = SteerLine::Kind::Bad;
    return out;
  }
  out.kind = SteerLine::Kind::Query;
  out.from = {v[0], v[1], v[2]};
  out.to = {v[3], v[4], v[5]};
  return out;
}

}  // namespace pivot::app
