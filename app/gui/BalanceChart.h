#pragma once

#include <vector>

#include "motion/Motion.h"

namespace pivot::app {

/// The CoM and the ZMP over a window of a motion around a time, in cm from the CoM at that
/// time, for the playback's strip chart.
struct BalanceWindow {
  double from_s = 0.0, to_s = 0.0;  ///< the window, clamped to the motion
  double now_s = 0.0;
  std::vector<float> t;  ///< sample times, s
  std::vector<float> com_x, com_y, zmp_x, zmp_y;
  float lo = 0.0f, hi = 0.0f;  ///< the values' range, cm, at least +-2
};

/// About `samples` frames spread over [time - half, time + half]; empty without frames.
BalanceWindow balanceWindow(const Motion& motion, double time, double half_s, int samples);

/// Draws the window as two strip charts (x, y) with the present marked, full width.
void drawBalanceChart(const BalanceWindow& w);

}  // namespace pivot::app
