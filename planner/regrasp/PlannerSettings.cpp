#include "regrasp/PlannerSettings.h"

#include <array>

namespace pivot {

namespace {

constexpr std::array kMethods{
    MethodInfo{PlannerMethod::Full, "full",
               "visibility PRM, multiplexing, diffusion, with every addition"},
    MethodInfo{PlannerMethod::Paper, "paper",
               "the paper's method in its order (Fig. 7), with none of the additions"},
    MethodInfo{PlannerMethod::DiffusionOnly, "diffusion-only",
               "no visibility preprocessing: multiplexing and diffusion from start and goal"},
    MethodInfo{PlannerMethod::PrmOnly, "prm-only",
               "the roadmaps built from the visibility PRM, no diffusion"},
};

constexpr std::array kAdditions{
    AdditionInfo{Addition::GapCrossings, "gap-crossings",
                 "each gap between obstacles the box fits through is tried as a straight "
                 "crossing before any random sample"},
    AdditionInfo{Addition::PassageCrossings, "passage-crossings",
                 "narrow-place samples are tried as straight crossings (three aligned poses), "
                 "in the visibility PRM and during diffusion"},
    AdditionInfo{Addition::TurnedCrossings, "turned-crossings",
                 "each crossing also goes in with the box turned round, so either face leads"},
    AdditionInfo{Addition::NarrowSampling, "narrow-sampling",
                 "half the box samples and diffusion targets come from bridge tests aligned "
                 "with the nearest wall"},
    AdditionInfo{Addition::NearGuards, "near-guards",
                 "visibility is tried only against guards within visibility_radius"},
    AdditionInfo{Addition::VisibilityCap, "visibility-cap",
                 "the visibility PRM also ends at visibility_max_nodes guards and connectors, "
                 "whatever the coverage rule says"},
    AdditionInfo{Addition::ObjectEdges, "object-edges",
                 "a new grasp node is first linked to the grasp nodes of its object roadmap "
                 "neighbours"},
    AdditionInfo{Addition::WalkRound, "walk-round",
                 "a regrasp first tries a short walk round the box before the walking roadmap"},
    AdditionInfo{Addition::DropRegrasps, "drop-regrasps",
                 "after a path is found, transfers that keep one grasp to a later regrasp "
                 "place are looked for, and the search runs again; the optimizer removes a "
                 "regrasp where one of its two grasps can carry the box through it"},
    AdditionInfo{Addition::ReplanTransfers, "replan-transfers",
                 "the optimizer plans each transfer again between its ends (RRT-Connect of its "
                 "grasp) and keeps the shorter"},
    AdditionInfo{Addition::MoveRegrasps, "move-regrasps",
                 "the optimizer moves each regrasp up to 2 m along the box path, where the "
                 "plan then takes less robot motion"},
    AdditionInfo{Addition::Reachability, "reachability",
                 "a quick proof that the box cannot reach the goal ends hopeless runs early"},
    AdditionInfo{Addition::MotionTime, "motion-time",
                 "the search weighs seconds of robot motion, grasp changes included (else "
                 "metres travelled by the box and the walking robot)"},
};
static_assert(kAdditions.size() == kAdditionCount);

// The first entry of a registry that `match` accepts, or nullptr.
template <typename Entries, typename Match>
const auto* entryWhere(const Entries& entries, Match match) {
  for (const auto& e : entries)
    if (match(e)) return &e;
  return static_cast<const typename Entries::value_type*>(nullptr);
}

}  // namespace

std::span<const MethodInfo> plannerMethods() {
  return kMethods;
}

const char* methodName(PlannerMethod method) {
  const auto* m = entryWhere(kMethods, [&](const MethodInfo& e) { return e.method == method; });
  return m ? m->name : "full";
}

std::optional<PlannerMethod> findMethod(std::string_view name) {
  const auto* m = entryWhere(kMethods, [&](const MethodInfo& e) { return name == e.name; });
  return m ? std::optional(m->method) : std::nullopt;
}

namespace {

template <typename Entries>
std::string joinedNames(const Entries& entries) {
  std::string names;
  for (const auto& e : entries) {
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

}  // namespace

std::string methodNames() {
  return joinedNames(plannerMethods());
}

std::string additionNames() {
  return joinedNames(plannerAdditions());
}

std::span<const AdditionInfo> plannerAdditions() {
  return kAdditions;
}

const char* additionName(Addition addition) {
  const auto* a =
      entryWhere(kAdditions, [&](const AdditionInfo& e) { return e.addition == addition; });
  return a ? a->name : "";
}

std::optional<Addition> findAddition(std::string_view name) {
  const auto* a = entryWhere(kAdditions, [&](const AdditionInfo& e) { return name == e.name; });
  return a ? std::optional(a->addition) : std::nullopt;
}

}  // namespace pivot

namespace pivot {

namespace {

using S = RegraspSettings;
using Entry = Setting<RegraspSettings>;
using IntField = int& (*)(S&);
using DoubleField = double& (*)(S&);

const std::array kSettings{
    Entry{"clearance", "m",
          "every motion of the planner and of the optimizer's shortcuts keeps this far from the "
          "obstacles",
          0.0, 0.1, DoubleField{[](S& s) -> double& { return s.clearance; }}},
    Entry{"visibility_stop", "",
          "the visibility PRM stops after this many samples in a row add no guard (the paper's N)",
          1, 1e9, IntField{[](S& s) -> int& { return s.visibility_stop; }}},
    Entry{"visibility_cap", "",
          "the visibility PRM also stops at this many guards and connectors (critical nodes, "
          "start and goal do not count; addition visibility-cap)",
          1, 1e9, IntField{[](S& s) -> int& { return s.visibility_max_nodes; }}},
    Entry{"visibility_radius", "m",
          "guards farther than this are not tried for visibility (addition near-guards)", 0.01, 1e6,
          DoubleField{[](S& s) -> double& { return s.visibility_radius; }}},
    Entry{"critical_resolution", "m",
          "step through the blocked stretches of an edge when finding critical configurations",
          0.001, 1.0, DoubleField{[](S& s) -> double& { return s.critical_resolution; }}},
    Entry{"grasp_neighbors", "",
          "connection attempts per new manipulation-roadmap node (at most 2 within its "
          "component)",
          1, 1000, IntField{[](S& s) -> int& { return s.grasp_neighbors; }}},
    Entry{"grasp_radius", "m", "planar radius of those attempts", 0.01, 1e6,
          DoubleField{[](S& s) -> double& { return s.grasp_radius; }}},
    Entry{"diffusion_max_nodes", "", "diffusion gives up after this many nodes (failed)", 1, 1e9,
          IntField{[](S& s) -> int& { return s.diffusion_max_nodes; }}},
    Entry{"diffusion_step", "m", "the diffusion's first extension step; it tunes itself", 0.01,
          100.0, DoubleField{[](S& s) -> double& { return s.diffusion_step; }}},
    Entry{"diffusion_domain", "m", "the dynamic-domain radius of a node whose extension failed",
          0.01, 100.0, DoubleField{[](S& s) -> double& { return s.diffusion_domain; }}},
    Entry{"walk_nodes", "", "nodes of the walking roadmap, the PRM of the robot alone", 1, 1e6,
          IntField{[](S& s) -> int& { return s.walk.nodes; }}},
    Entry{"walk_neighbors", "", "connection attempts per new walking-roadmap node, nearest first",
          1, 1000, IntField{[](S& s) -> int& { return s.walk.neighbors; }}},
    Entry{"walk_connect_radius", "m", "no walking-roadmap connection is tried beyond this", 0.01,
          1e6, DoubleField{[](S& s) -> double& { return s.walk.connect_radius; }}},
};

}  // namespace

std::span<const Setting<RegraspSettings>> regraspSettingsTable() {
  return kSettings;
}

RegraspSettings sceneRegraspSettings(const Scene& scene) {
  RegraspSettings s;
  s.seed = scene.planner.seed;
  s.time_limit_s = scene.planner.time_limit_s;
  readSceneSettings(regraspSettingsTable(), scene, "planner", s);
  return s;
}

}  // namespace pivot
