#include "BalanceChart.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace pivot::app {

BalanceWindow balanceWindow(const Motion& motion, double time, double half_s, int samples) {
  BalanceWindow w;
  if (motion.frames.empty()) return w;
  const double end = motion.frames.back().t;
  w.now_s = std::clamp(time, 0.0, end);
  w.from_s = std::max(0.0, w.now_s - half_s);
  w.to_s = std::min(end, w.now_s + half_s);
  const Eigen::Vector3d origin = frameAt(motion, w.now_s).com;
  const int n = std::max(2, samples);
  w.lo = -2.0f;
  w.hi = 2.0f;
  for (int i = 0; i < n; ++i) {
    const double t = w.from_s + (w.to_s - w.from_s) * i / (n - 1);
    const MotionFrame& f = frameAt(motion, t);
    const float values[4] = {static_cast<float>(100.0 * (f.com.x() - origin.x())),
                             static_cast<float>(100.0 * (f.com.y() - origin.y())),
                             static_cast<float>(100.0 * (f.zmp.x() - origin.x())),
                             static_cast<float>(100.0 * (f.zmp.y() - origin.y()))};
    w.t.push_back(static_cast<float>(t));
    w.com_x.push_back(values[0]);
    w.com_y.push_back(values[1]);
    w.zmp_x.push_back(values[2]);
    w.zmp_y.push_back(values[3]);
    for (float v : values) {
      w.lo = std::min(w.lo, v);
      w.hi = std::max(w.hi, v);
    }
  }
  return w;
}

namespace {

void strip(const BalanceWindow& w, const char* axis, const std::vector<float>& com,
           const std::vector<float>& zmp) {
  const float width = ImGui::GetContentRegionAvail().x;
  const float height = 70.0f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 b(a.x + width, a.y + height);
  ImGui::InvisibleButton(axis, ImVec2(width, height));
  draw->AddRectFilled(a, b, IM_COL32(30, 30, 36, 255));
  const double span = std::max(1e-6, w.to_s - w.from_s);
  auto px = [&](float t) { return a.x + static_cast<float>((t - w.from_s) / span) * width; };
  auto py = [&](float v) { return b.y - (v - w.lo) / (w.hi - w.lo) * height; };
  draw->AddLine(ImVec2(a.x, py(0.0f)), ImVec2(b.x, py(0.0f)), IM_COL32(90, 90, 100, 255));
  for (const auto& [series, colour] :
       {std::pair{&com, IM_COL32(90, 160, 255, 255)}, {&zmp, IM_COL32(255, 110, 90, 255)}}) {
    for (std::size_t i = 1; i < series->size(); ++i)
      draw->AddLine(ImVec2(px(w.t[i - 1]), py((*series)[i - 1])),
                    ImVec2(px(w.t[i]), py((*series)[i])), colour, 1.5f);
  }
  const float now = px(static_cast<float>(w.now_s));
  draw->AddLine(ImVec2(now, a.y), ImVec2(now, b.y), IM_COL32(255, 255, 255, 160));
  char label[64];
  std::snprintf(label, sizeof label, "%s, cm", axis);
  draw->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(200, 200, 200, 255), label);
}

}  // namespace

void drawBalanceChart(const BalanceWindow& w) {
  if (w.t.empty()) return;
  ImGui::TextColored(ImVec4(0.35f, 0.63f, 1.0f, 1.0f), "CoM");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1.0f, 0.43f, 0.35f, 1.0f), "ZMP");
  ImGui::SameLine();
  ImGui::TextDisabled("from the CoM now, %.0f to %.0f s", w.from_s, w.to_s);
  strip(w, "x", w.com_x, w.zmp_x);
  strip(w, "y", w.com_y, w.zmp_y);
}

}  // namespace pivot::app
