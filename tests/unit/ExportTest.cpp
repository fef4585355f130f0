// Exports read back as other tools would: the motion's footsteps and support polygons against
// what the generator says it did, the CSV tables cell by cell against the motion and plan, the
// GraphML roadmaps against the trace's events.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "export/MotionTables.h"
#include "export/PlanCsv.h"
#include "export/RoadmapGraphMl.h"
#include "motion/MotionGenerator.h"
#include "plan/PlanJson.h"
#include "scene/JsonReader.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

const RobotModel& hrp2() {
  static const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  return model;
}

// The corridor's hand-made plan (a transfer, a walk round the box, a transfer) and its motion.
struct CorridorMotion {
  Scene scene = loadScene(test::testData("corridor.json"));
  Plan plan = loadPlan(test::testData("corridor_plan.json"));
  Motion motion;
  CorridorMotion() {
    const CollisionWorld world(scene);
    MotionResult r = generateMotion(scene, plan, hrp2(), world);
    EXPECT_TRUE(r.ok) << r.message;
    motion = std::move(r.motion);
  }
};

const CorridorMotion& corridor() {
  static const CorridorMotion c;
  return c;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

TEST(ExportMotion, FootstepsAreTheStepsTheGeneratorMade) {
  const Motion& m = corridor().motion;
  const MotionContacts c = motionContacts(hrp2(), m);
  ASSERT_EQ(static_cast<int>(c.footsteps.size()), m.summary.steps);
  // Each step event (at lift-off) has a footstep of its foot lifting then, landing where the
  // event says.
  std::size_t k = 0;
  for (const MotionEvent& e : m.events) {
    if (e.type != MotionEventType::Step) continue;
    ASSERT_LT(k, c.footsteps.size());
    const MotionFootstep& s = c.footsteps[k++];
    EXPECT_NEAR(s.lift_s, e.t, m.dt + 1e-9) << e.detail;
    EXPECT_NE(e.detail.find(std::string(footName(s.foot)) + " foot"), std::string::npos)
        << e.detail;
    char to[64];
    std::snprintf(to, sizeof to, "(%.3f, %.3f,", s.to.x, s.to.y);
    EXPECT_NE(e.detail.find(to), std::string::npos) << e.detail << " vs " << to;
    EXPECT_GT(s.land_s, s.lift_s);
    EXPECT_GT(std::hypot(s.to.x - s.from.x, s.to.y - s.from.y) + std::abs(s.to.yaw - s.from.yaw),
              1e-3);
  }
}

TEST(ExportMotion, SupportPolygonsHoldTheZmpWithTheMotionsMargin) {
  const Motion& m = corridor().motion;
  const MotionContacts c = motionContacts(hrp2(), m);
  ASSERT_EQ(c.polygons.size(), m.frames.size());
  double least = 1e9;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    // One foot: its sole's rectangle; both: their hull, larger.
    const std::vector<Eigen::Vector2d>& p = c.polygons[i];
    double area = 0.0;
    for (std::size_t v = 0; v < p.size(); ++v) {
      const Eigen::Vector2d& a = p[v];
      const Eigen::Vector2d& b = p[(v + 1) % p.size()];
      area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    const double sole = 0.24 * 0.138;
    if (m.frames[i].support == Support::Double)
      EXPECT_GT(area, 2.0 * sole) << i;
    else
      EXPECT_NEAR(area, sole, 1e-9) << i;
    least = std::min(least, c.zmp_margins[i]);
  }
  // The stored ZMP is the checked one to 1 mm.
  EXPECT_NEAR(least, m.summary.min_zmp_margin_m, 1e-3);
  EXPECT_GT(least, 0.0);
}

TEST(ExportMotion, FramesCsvHoldsEveryJointByNameAndTheMotionsValues) {
  const Motion& m = corridor().motion;
  const auto rows = parseCsv(motionFramesCsv(m, motionContacts(hrp2(), m)));
  ASSERT_EQ(rows.size(), m.frames.size() + 1);
  const std::vector<std::string>& header = rows[0];
  EXPECT_EQ(header.size(), 11 + m.joint_names.size() + 19);
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].size(), header.size()) << i;
  for (std::size_t i = 0; i < m.frames.size(); i += 211) {
    const MotionFrame& f = m.frames[i];
    const auto& row = rows[i + 1];
    EXPECT_NEAR(std::stod(row[column(header, "t")]), f.t, 1e-9);
    EXPECT_EQ(row[column(header, "support")], supportName(f.support));
    for (std::size_t j = 0; j < m.joint_names.size(); ++j)
      EXPECT_NEAR(std::stod(row[column(header, m.joint_names[j])]), f.q[static_cast<int>(j)], 1e-6);
    EXPECT_NEAR(std::stod(row[column(header, "base_z")]), f.base.translation().z(), 1e-6);
    EXPECT_NEAR(std::stod(row[column(header, "box_x")]), f.object.translation().x(), 1e-6);
    EXPECT_NEAR(std::stod(row[column(header, "com_z")]), f.com.z(), 1e-9);
    EXPECT_NEAR(std::stod(row[column(header, "zmp_y")]), f.zmp.y(), 1e-6);
  }
  const auto events = parseCsv(motionEventsCsv(m));
  ASSERT_EQ(events.size(), m.events.size() + 1);
  // Details hold commas: quoted, and read back whole.
  EXPECT_EQ(events[1].size(), 3u);
  EXPECT_EQ(events.back()[2], m.events.back().detail);
}

TEST(Export, PlanCsvHasOneRowPerSampleAndEmptyCellsWhereASegmentHasNone) {
  const Plan plan = loadPlan(test::testData("corridor_plan.json"));
  const auto rows = parseCsv(planCsv(plan));
  std::size_t samples = 0;
  for (const PlanSegment& s : plan.segments) samples += s.samples.size();
  ASSERT_EQ(rows.size(), samples + 1);
  const auto& header = rows[0];
  std::size_t r = 1;
  for (std::size_t s = 0; s < plan.segments.size(); ++s) {
    const PlanSegment& seg = plan.segments[s];
    for (const PlanSample& sample : seg.samples) {
      const auto& row = rows[r++];
      ASSERT_EQ(row.size(), header.size());
      EXPECT_EQ(row[column(header, "segment")], std::to_string(s));
      EXPECT_NEAR(std::stod(row[column(header, "box_x")]), sample.object.x, 1e-9);
      EXPECT_NEAR(std::stod(row[column(header, "robot_yaw")]), sample.robot.yaw, 1e-9);
      if (seg.type == PlanSegment::Type::Transit) {
        EXPECT_EQ(row[column(header, "type")], "transit");
        EXPECT_EQ(row[column(header, "grasp")], "");
        EXPECT_EQ(row[column(header, "to_grasp")], std::to_string(seg.to_grasp));
        EXPECT_EQ(row[column(header, "edge_x")], "");
      } else {
        EXPECT_EQ(row[column(header, "grasp")], std::to_string(seg.grasp));
        EXPECT_EQ(row[column(header, "from_grasp")], "");
      }
    }
  }
}

TEST(Export, GraphMlHoldsEveryNodeAndEdgeTheEventsAddedUpToTheCount) {
  Trace trace;
  trace.phase(Phase::Visibility);
  trace.node({RoadmapRef::Kind::Object}, 0, {1.0, 2.0, 0.5}, NodeKind::Guard);
  trace.node({RoadmapRef::Kind::Object}, 1, {3.0, 2.0, 0.0}, NodeKind::Critical);
  trace.edge({RoadmapRef::Kind::Object}, 0, 0, 1, "L+S+", 2.5);
  trace.node({RoadmapRef::Kind::Grasp, 1}, 0, {1.0, 2.0, 0.5}, NodeKind::Seed);
  TraceHeader header;
  header.scene = "a <b> & \"c\"";
  header.grasps = 2;
  const std::string all = roadmapGraphMl(header, trace.events(), 100);
  auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count(all, "<node "), 3u);
  EXPECT_EQ(count(all, "<edge "), 1u);
  EXPECT_NE(all.find("<graph id=\"a &lt;b&gt; &amp; &quot;c&quot;\""), std::string::npos);
  EXPECT_NE(all.find("<node id=\"grasp1/0\"><data key=\"roadmap\">grasp</data><data "
                     "key=\"grasp\">1</data><data key=\"event\">4</data>"),
            std::string::npos);
  EXPECT_NE(all.find("source=\"object/0\" target=\"object/1\""), std::string::npos);
  EXPECT_NE(all.find("<data key=\"kind\">critical</data><data key=\"x\">3</data>"),
            std::string::npos);
  // After three events: two nodes, no edge yet.
  const std::string early = roadmapGraphMl(header, trace.events(), 3);
  EXPECT_EQ(count(early, "<node "), 2u);
  EXPECT_EQ(count(early, "<edge "), 0u);
}

TEST(Export, ModelOfOtherJointsIsRefusedByName) {
  // One frame standing at zero: enough for the checks of the model against the motion.
  Motion standing;
  standing.joint_names = hrp2().jointNames();
  MotionFrame f;
  f.q = Eigen::VectorXd::Zero(hrp2().dof());
  standing.frames.push_back(f);
  EXPECT_NO_THROW(motionContacts(hrp2(), standing));
  Motion m = standing;
  m.joint_names[3] = "ELBOW";
  EXPECT_THROW(motionContacts(hrp2(), m), InputError);
  m = standing;
  m.frames[0].q.resize(3);
  EXPECT_THROW(motionContacts(hrp2(), m), InputError);
  m = standing;
  m.links.left_sole = "no_such_link";
  try {
    motionContacts(hrp2(), m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
}

TEST(Export, CsvFieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("a, b"), "\"a, b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}

}  // namespace
}  // namespace pivot
