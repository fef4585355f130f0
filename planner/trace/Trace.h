#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/PlanarPath.h"
#include "geometry/Pose2.h"
#include "roadmap/Roadmap.h"

namespace pivot {

/// Which roadmap an event changes.
struct RoadmapRef {
  enum class Kind : std::uint8_t {
    Object,   ///< the visibility roadmap of the box alone
    Grasp,    ///< the manipulation roadmap of one grasp (robot + box)
    Regrasp,  ///< robot poses at grasps, linked by walks with the box standing still
    Walk,     ///< the robot's walking roadmap among the static obstacles
  };
  Kind kind = Kind::Object;
  int grasp = 0;  ///< Grasp only

  friend bool operator==(const RoadmapRef&, const RoadmapRef&) = default;
  /// "object", "grasp 2", "regrasp", "walk".
  std::string name() const;
};

/// Planner phases, in the order they run.
enum class Phase : std::uint8_t { Walk, Visibility, Seeding, Diffusion, Optimization, Done };
const char* phaseName(Phase phase);

/// One change of the planner's state. Events carry no clock, so the same scene and seed give
/// the same trace byte for byte.
struct TraceEvent {
  enum class Type : std::uint8_t {
    Phase,     ///< a phase begins: `phase`; `text` may say why the one before ended
    Node,      ///< node `id` added to `roadmap` at `q` with `kind`
    Edge,      ///< edge `id` added to `roadmap` between nodes `a` and `b`: `word`, `length`
    Regrasp,   ///< regrasp link: regrasp roadmap edge `id` between nodes `a` and `b`, the robot
               ///< walking `walk` from grasp `from_grasp` to `to_grasp` around the box at `q`
    Solution,  ///< a path was found: `length` (cost), `regrasps`
    Optimize,  ///< the optimizer changed the plan: `text` says what, `length` is the new length
  };
  Type type = Type::Phase;
  Phase phase = Phase::Walk;
  RoadmapRef roadmap;
  int id = -1;
  int a = -1;
  int b = -1;
  Pose2 q;
  NodeKind kind = NodeKind::Guard;
  std::string word;
  double length = 0.0;
  int from_grasp = -1;
  int to_grasp = -1;
  int regrasps = 0;
  std::string text;
  PlanarPath walk;  ///< Regrasp only: the robot's walk from node a's pose to node b's
};

/// The log of every roadmap change, appended to by the planner as it runs.
class Trace {
 public:
  /// `why`: what ended the phase before, when there is more to say than its work being done.
  void phase(Phase p, const std::string& why = "");
  void node(const RoadmapRef& roadmap, int id, const Pose2& q, NodeKind kind);
  void edge(const RoadmapRef& roadmap, int id, int a, int b, const std::string& word,
            double length);
  void regrasp(int id, int a, int b, const Pose2& object, int fromGrasp, int toGrasp,
               const PlanarPath& walk);
  void solution(double cost, int regrasps);
  void optimize(const std::string& what, double length);
  /// Drops the events from `size` on (changes that were taken back).
  void truncate(std::size_t size) {
    if (size < events_.size()) events_.resize(size);
  }

  const std::vector<TraceEvent>& events() const { return events_; }
  std::size_t size() const { return events_.size(); }
  /// Turns recording off (benchmarks); the planner then skips building events.
  void setEnabled(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }

 private:
  std::vector<TraceEvent> events_;
  bool enabled_ = true;
};

}  // namespace pivot
