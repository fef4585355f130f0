#include "export/PlanCsv.h"

#include "scene/NumberText.h"

namespace pivot {

namespace {

constexpr int kDigits = 9;  // the plan file's shortest doubles, to a nanometre

void poseCells(std::string& out, const Pose2& p) {
  for (double v : {p.x, p.y, p.yaw}) {
    out += ',';
    appendNumber(out, v, kDigits);
  }
}

}  // namespace

std::string planCsv(const Plan& plan) {
  std::string out =
      "segment,type,grasp,from_grasp,to_grasp,sample,box_x,box_y,box_yaw,robot_x,robot_y,"
      "robot_yaw,edge_x,edge_y,edge_yaw\n";
  for (std::size_t s = 0; s < plan.segments.size(); ++s) {
    const PlanSegment& seg = plan.segments[s];
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    std::string head = std::to_string(s);
    head += transfer ? ",transfer," : ",transit,";
    if (transfer) {
      head += std::to_string(seg.grasp);
      head += ",,";
    } else {
      head += ',';
      head += std::to_string(seg.from_grasp);
      head += ',';
      head += std::to_string(seg.to_grasp);
    }
    for (std::size_t i = 0; i < seg.samples.size(); ++i) {
      const PlanSample& sample = seg.samples[i];
      out += head;
      out += ',';
      out += std::to_string(i);
      poseCells(out, sample.object);
      poseCells(out, sample.robot);
      if (sample.edge)
        poseCells(out, *sample.edge);
      else
        out += ",,,";
      out += '\n';
    }
  }
  return out;
}

}  // namespace pivot
