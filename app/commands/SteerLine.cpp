#include "SteerLine.h"

#include <cmath>
#include <sstream>

namespace pivot::app {

SteerLine parseSteerLine(const std::string& line) {
  SteerLine out;
  if (line.find_first_not_of(" \t\r") == std::string::npos) return out;
  std::istringstream in(line);
  double v[6];
  int n = 0;
  while (n < 6 && in >> v[n]) ++n;
  std::string rest;
  // One finiteness test on the sum: an overflowing sum is refused too.
  if (n != 6 || (in >> rest) || !std::isfinite(v[0] + v[1] + v[2] + v[3] + v[4] + v[5])) {
    out.kind = SteerLine::Kind::Bad;
    return out;
  }
  out.kind = SteerLine::Kind::Query;
  out.from = {v[0], v[1], v[2]};
  out.to = {v[3], v[4], v[5]};
  return out;
}

}  // namespace pivot::app
