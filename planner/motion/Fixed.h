#pragma once

#include <cstdio>
#include <string>

namespace pivot {

/// `x` with `digits` decimals, for the motion stage's messages.
inline std::string fixed(double x, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace pivot
