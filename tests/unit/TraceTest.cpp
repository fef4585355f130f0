// The planner's trace: recording, pivot-trace/1 text that survives a round trip byte for byte,
// replay of every roadmap at any step, the debugger's navigation, and clear errors for bad files.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <stdexcept>

#include "TestFiles.h"
#include "trace/Trace.h"
#include "trace/TraceJson.h"
#include "trace/TraceReplay.h"

namespace pivot {
namespace {

const RoadmapRef kObject{RoadmapRef::Kind::Object, 0};
const RoadmapRef kRegrasp{RoadmapRef::Kind::Regrasp, 0};
const RoadmapRef kWalk{RoadmapRef::Kind::Walk, 0};
RoadmapRef grasp(int g) {
  return {RoadmapRef::Kind::Grasp, g};
}

// A walk round the box from regrasp node 0 to node 1: an arc, then a sidestep and turn.
PlanarPath walkAround() {
  PlanarPath w({2.52, 1.5, 0.0}, 0.3);
  w.append({PathPiece::Kind::Left, 1.0, true, {}});
  const Pose2 arcEnd = w.end(), to{3.1, 2.08, -1.5707963};
  w.append({PathPiece::Kind::Linear,
            2.1,
            true,
            {to.x - arcEnd.x, to.y - arcEnd.y, to.yaw - arcEnd.yaw}});
  return w;
}

// Every event type, every roadmap; the comments give each event's index.
Trace handMadeTrace() {
  Trace t;
  t.phase(Phase::Walk);                                              // 0
  t.node(kWalk, 0, {1.0, 1.0, 0.0}, NodeKind::Walk);                 // 1
  t.node(kWalk, 1, {2.0, 1.0, 0.5}, NodeKind::Walk);                 // 2
  t.edge(kWalk, 0, 0, 1, "walk", 1.5);                               // 3
  t.phase(Phase::Visibility);                                        // 4
  t.node(kObject, 0, {1.5, 1.5, 0.0}, NodeKind::Start);              // 5
  t.node(kObject, 1, {7.5, 1.5, 0.0}, NodeKind::Goal);               // 6
  t.node(kObject, 2, {2.5, 1.0, -0.25}, NodeKind::Guard);            // 7
  t.node(kObject, 3, {3.1, 1.5, 0.0}, NodeKind::Critical);           // 8
  t.edge(kObject, 0, 0, 2, "L+S+", 1.2);                             // 9
  t.edge(kObject, 1, 2, 3, "R-", 0.1 + 0.2);                         // 10
  t.phase(Phase::Seeding);                                           // 11
  t.node(grasp(0), 0, {1.5, 1.5, 0.0}, NodeKind::Seed);              // 12
  t.node(grasp(0), 1, {3.1, 1.5, 0.0}, NodeKind::Critical);          // 13
  t.edge(grasp(0), 0, 0, 1, "S+", 1.0 / 3.0);                        // 14
  t.node(grasp(1), 0, {3.1, 1.5, 0.0}, NodeKind::Critical);          // 15
  t.node(kRegrasp, 0, {2.52, 1.5, 0.0}, NodeKind::Critical);         // 16
  t.node(kRegrasp, 1, {3.1, 2.08, -1.5707963}, NodeKind::Critical);  // 17
  t.regrasp(0, 0, 1, {3.1, 1.5, 0.0}, 0, 1, walkAround());           // 18
  t.phase(Phase::Diffusion);                                         // 19
  t.node(grasp(1), 1, {7.5, 1.5, 1e-300}, NodeKind::Diffusion);      // 20
  t.edge(grasp(1), 0, 0, 1, "L-R+", 4.0);                            // 21
  t.solution(12.5, 1);                                               // 22
  t.phase(Phase::Optimization);                                      // 23
  t.optimize("shortcut between nodes 3 and 7 \"direct\"", 11.25);    // 24
  t.phase(Phase::Done);                                              // 25
  return t;
}

TraceHeader header() {
  return {"one_passage", 7, 2, 0.5};
}

std::string parseError(const Json& doc) {
  try {
    parseTrace(doc, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Json goodDoc() {
  return Json::parse(traceToText(handMadeTrace(), header()));
}

TEST(TraceTest, NamesOfRoadmapsAndPhases) {
  EXPECT_EQ(kObject.name(), "object");
  EXPECT_EQ(grasp(2).name(), "grasp 2");
  EXPECT_EQ(kRegrasp.name(), "regrasp");
  EXPECT_EQ(kWalk.name(), "walk");
  EXPECT_STREQ(phaseName(Phase::Walk), "walk");
  EXPECT_STREQ(phaseName(Phase::Visibility), "visibility");
  EXPECT_STREQ(phaseName(Phase::Seeding), "seeding");
  EXPECT_STREQ(phaseName(Phase::Diffusion), "diffusion");
  EXPECT_STREQ(phaseName(Phase::Optimization), "optimization");
  EXPECT_STREQ(phaseName(Phase::Done), "done");
}

TEST(TraceTest, RecordsEventsAndNothingWhenDisabled) {
  Trace t = handMadeTrace();
  ASSERT_EQ(t.size(), 26u);
  const TraceEvent& r = t.events()[18];
  EXPECT_EQ(r.type, TraceEvent::Type::Regrasp);
  EXPECT_EQ(r.roadmap, kRegrasp);
  EXPECT_EQ(r.from_grasp, 0);
  EXPECT_EQ(r.to_grasp, 1);
  EXPECT_EQ(t.events()[22].length, 12.5);
  EXPECT_EQ(t.events()[22].regrasps, 1);

  t.setEnabled(false);
  t.phase(Phase::Done);
  t.node(kObject, 4, {}, NodeKind::Guard);
  t.edge(kObject, 2, 0, 1, "S+", 1.0);
  t.regrasp(1, 0, 1, {}, 1, 0, walkAround());
  t.solution(1.0, 0);
  t.optimize("x", 1.0);
  EXPECT_EQ(t.size(), 26u);
}

TEST(TraceTest, TextHasHeaderThenOneEventPerLine) {
  const std::string text = traceToText(handMadeTrace(), header());
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u + 5u + 1u + 26u + 2u);
  EXPECT_EQ(lines[0], "{");
  EXPECT_EQ(lines[1], "  \"format\": \"pivot-trace/1\",");
  EXPECT_EQ(lines[2], "  \"scene\": \"one_passage\",");
  EXPECT_EQ(lines[3], "  \"seed\": 7,");
  EXPECT_EQ(lines[4], "  \"grasps\": 2,");
  EXPECT_EQ(lines[5], "  \"turning_radius\": 0.5,");
  EXPECT_EQ(lines[6], "  \"events\": [");
  EXPECT_EQ(lines[7], "    {\"type\":\"phase\",\"phase\":\"walk\"},");
  EXPECT_EQ(lines[7 + 10],
            "    {\"type\":\"edge\",\"roadmap\":\"object\",\"id\":1,\"a\":2,\"b\":3,"
            "\"word\":\"R-\",\"length\":0.30000000000000004},");
  EXPECT_EQ(lines[7 + 13],
            "    {\"type\":\"node\",\"roadmap\":\"grasp 0\",\"id\":1,\"q\":[3.1,1.5,0.0],"
            "\"kind\":\"critical\"},");
  EXPECT_EQ(lines[7 + 18].rfind(
                "    {\"type\":\"regrasp\",\"id\":0,\"a\":0,\"b\":1,\"q\":[3.1,1.5,0.0],"
                "\"from_grasp\":0,\"to_grasp\":1,\"length\":3.1,\"walk\":{\"start\":[2.52,1.5,"
                "0.0],\"radius\":0.3,\"pieces\":[[\"L+\",1.0],[\"I\",2.1,[",
                0),
            0u)
      << lines[7 + 18];
  EXPECT_EQ(lines[7 + 22], "    {\"type\":\"solution\",\"length\":12.5,\"regrasps\":1},");
  EXPECT_EQ(lines[7 + 24],
            "    {\"type\":\"optimize\",\"text\":\"shortcut between nodes 3 and 7 "
            "\\\"direct\\\"\",\"length\":11.25},");
  EXPECT_EQ(lines[7 + 25], "    {\"type\":\"phase\",\"phase\":\"done\"}");
  EXPECT_EQ(lines[7 + 26], "  ]");
  EXPECT_EQ(lines[7 + 27], "}");

  EXPECT_EQ(traceToText(std::vector<TraceEvent>{}, header()).substr(text.find("\"events\"")),
            "\"events\": []\n}\n");
}

TEST(TraceTest, WriteParseWriteGivesIdenticalText) {
  const Trace trace = handMadeTrace();
  const std::string first = traceToText(trace, header());
  const TraceFile parsed = parseTrace(parseJsonText(first, "t.json"), "t.json");
  EXPECT_EQ(parsed.header.scene, "one_passage");
  EXPECT_EQ(parsed.header.seed, 7u);
  EXPECT_EQ(parsed.header.grasps, 2);
  EXPECT_EQ(parsed.header.turning_radius, 0.5);
  ASSERT_EQ(parsed.events.size(), trace.size());
  for (std::size_t i = 0; i < trace.size(); ++i)
    EXPECT_EQ(traceEventToJson(parsed.events[i]), traceEventToJson(trace.events()[i])) << i;
  EXPECT_EQ(parsed.events[20].q.yaw, 1e-300);
  EXPECT_EQ(parsed.events[14].length, 1.0 / 3.0);
  EXPECT_EQ(traceToText(parsed.events, parsed.header), first);
}

TEST(TraceTest, SaveAndLoadAFile) {
  const test::TempDir dir;
  const auto file = dir.path() / "run.trace.json";
  const Trace trace = handMadeTrace();
  saveTrace(trace, header(), file);
  const TraceFile loaded = loadTrace(file);
  EXPECT_EQ(traceToText(loaded.events, loaded.header), traceToText(trace, header()));
  // Saving again over the file replaces it whole.
  saveTrace(loaded.events, loaded.header, file);
  EXPECT_EQ(loadTrace(file).events.size(), 26u);
}

struct Counts {
  int nodes, edges, components;
};

void expectCounts(const Roadmap& r, Counts c, const std::string& what) {
  EXPECT_EQ(r.nodeCount(), c.nodes) << what;
  EXPECT_EQ(r.edgeCount(), c.edges) << what;
  EXPECT_EQ(componentCount(r), c.components) << what;
}

TEST(TraceTest, ReplayRebuildsEveryRoadmapAtAnyCount) {
  const Trace trace = handMadeTrace();
  const auto& ev = trace.events();

  const RoadmapState empty = replay(ev, 0, 2);
  ASSERT_EQ(empty.grasps.size(), 2u);
  EXPECT_EQ(empty.phase, Phase::Walk);
  EXPECT_EQ(empty.applied, 0u);
  expectCounts(empty.object, {0, 0, 0}, "object @0");
  expectCounts(empty.walk, {0, 0, 0}, "walk @0");

  const RoadmapState s3 = replay(ev, 3, 2);  // both walk nodes, no edge yet
  expectCounts(s3.walk, {2, 0, 2}, "walk @3");
  const RoadmapState s4 = replay(ev, 4, 2);
  expectCounts(s4.walk, {2, 1, 1}, "walk @4");
  EXPECT_EQ(s4.walk.edge(0).word, "walk");

  const RoadmapState s11 = replay(ev, 11, 2);  // after the visibility phase's events
  EXPECT_EQ(s11.phase, Phase::Visibility);
  expectCounts(s11.object, {4, 2, 2}, "object @11");
  EXPECT_TRUE(s11.object.sameComponent(0, 3));
  EXPECT_FALSE(s11.object.sameComponent(0, 1));
  EXPECT_EQ(s11.object.node(3).kind, NodeKind::Critical);
  expectCounts(s11.grasps[0], {0, 0, 0}, "grasp 0 @11");

  const RoadmapState s19 = replay(ev, 19, 2);  // the regrasp link is in
  EXPECT_EQ(s19.phase, Phase::Seeding);
  expectCounts(s19.grasps[0], {2, 1, 1}, "grasp 0 @19");
  expectCounts(s19.grasps[1], {1, 0, 1}, "grasp 1 @19");
  expectCounts(s19.regrasp, {2, 1, 1}, "regrasp @19");
  EXPECT_EQ(s19.regrasp.edge(0).word, "walk");
  EXPECT_EQ(s19.regrasp.edge(0).length, 3.1);
  ASSERT_EQ(s19.regraspWalks.size(), 1u);
  EXPECT_EQ(s19.regraspWalks[0].word(), "L+I");
  EXPECT_EQ(s19.regraspWalks[0].end().x, walkAround().end().x);
  EXPECT_FALSE(s19.solved);

  const RoadmapState s23 = replay(ev, 23, 2);
  EXPECT_TRUE(s23.solved);
  EXPECT_EQ(s23.length, 12.5);
  EXPECT_EQ(s23.regrasps, 1);
  expectCounts(s23.grasps[1], {2, 1, 1}, "grasp 1 @23");

  const RoadmapState all = replay(ev, 1000, 2);  // counts past the end stop at the end
  EXPECT_EQ(all.applied, 26u);
  EXPECT_EQ(all.phase, Phase::Done);
  EXPECT_EQ(all.length, 11.25);
  EXPECT_EQ(all.optimizations, 1);
  EXPECT_EQ(all.optimization, "shortcut between nodes 3 and 7 \"direct\"");
  expectCounts(all.object, {4, 2, 2}, "object @end");
  expectCounts(all.walk, {2, 1, 1}, "walk @end");
  EXPECT_EQ(&all.roadmap(grasp(1)), &all.grasps[1]);
}

TEST(TraceTest, ReplayRefusesEventsThatDoNotFit) {
  const Trace good = handMadeTrace();
  std::vector<TraceEvent> ev = good.events();
  ev[9].b = 7;  // the object roadmap has 4 nodes then
  try {
    replay(ev, ev.size(), 2);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "trace event 9 (edge 0 added to object roadmap between nodes 0 and 7: L+S+, "
              "length 1.20 m): node 7 does not exist: the object roadmap has 4 nodes");
  }
  ev = good.events();
  ev[12].roadmap = grasp(5);
  EXPECT_THROW(replay(ev, ev.size(), 2), std::invalid_argument);
  ev = good.events();
  ev[6].id = 0;
  EXPECT_THROW(replay(ev, ev.size(), 2), std::invalid_argument);
  ev = good.events();
  ev[18].walk = PlanarPath({2.0, 1.5, 0.0}, 0.3);  // starts 0.52 m from regrasp node 0
  EXPECT_THROW(replay(ev, ev.size(), 2), std::invalid_argument);
}

TEST(TraceTest, NavigationFindsTheRightEvents) {
  const Trace trace = handMadeTrace();
  const auto& ev = trace.events();
  using F = EventFilter;
  EXPECT_EQ(nextEvent(ev, 0, F::Phase), 0u);
  EXPECT_EQ(nextEvent(ev, 1, F::Phase), 4u);
  EXPECT_EQ(nextEvent(ev, 12, F::Phase), 19u);
  EXPECT_EQ(previousEvent(ev, 4, F::Phase), 0u);
  EXPECT_EQ(previousEvent(ev, 26, F::Phase), 25u);
  EXPECT_EQ(previousEvent(ev, 0, F::Phase), std::nullopt);

  EXPECT_EQ(nextEvent(ev, 0, F::Critical), 8u);
  EXPECT_EQ(nextEvent(ev, 9, F::Critical), 13u);
  EXPECT_EQ(nextEvent(ev, 18, F::Critical), std::nullopt);
  EXPECT_EQ(previousEvent(ev, 15, F::Critical), 13u);
  EXPECT_EQ(previousEvent(ev, 100, F::Critical), 17u);

  EXPECT_EQ(nextEvent(ev, 0, F::Regrasp), 18u);
  EXPECT_EQ(nextEvent(ev, 19, F::Regrasp), std::nullopt);
  EXPECT_EQ(previousEvent(ev, 26, F::Regrasp), 18u);
  EXPECT_EQ(nextEvent(ev, 0, F::Solution), 22u);
  EXPECT_EQ(previousEvent(ev, 22, F::Solution), std::nullopt);
  EXPECT_EQ(nextEvent(ev, 5, F::Any), 5u);
  EXPECT_EQ(nextEvent(ev, 26, F::Any), std::nullopt);
  EXPECT_EQ(previousEvent(ev, 5, F::Any), 4u);
}

TEST(TraceTest, CursorMovesLikeReplay) {
  const Trace trace = handMadeTrace();
  const auto& ev = trace.events();
  TraceCursor cursor(ev, 2);
  EXPECT_EQ(cursor.count(), 0u);
  EXPECT_EQ(cursor.current(), nullptr);
  EXPECT_FALSE(cursor.back());
  EXPECT_FALSE(cursor.previous(EventFilter::Any));

  ASSERT_TRUE(cursor.next(EventFilter::Critical));  // shows event 8
  EXPECT_EQ(cursor.count(), 9u);
  EXPECT_EQ(cursor.current(), &ev[8]);
  expectCounts(cursor.state().object, {4, 0, 4}, "object after event 8");
  ASSERT_TRUE(cursor.next(EventFilter::Critical));
  EXPECT_EQ(cursor.count(), 14u);
  ASSERT_TRUE(cursor.previous(EventFilter::Critical));
  EXPECT_EQ(cursor.count(), 9u);
  EXPECT_FALSE(cursor.previous(EventFilter::Critical));  // event 8 is the first one
  EXPECT_EQ(cursor.count(), 9u);

  ASSERT_TRUE(cursor.next(EventFilter::Regrasp));
  EXPECT_EQ(cursor.count(), 19u);
  expectCounts(cursor.state().regrasp, {2, 1, 1}, "regrasp after event 18");
  ASSERT_TRUE(cursor.next(EventFilter::Solution));
  EXPECT_TRUE(cursor.state().solved);
  ASSERT_TRUE(cursor.previous(EventFilter::Phase));  // the diffusion phase, event 19
  EXPECT_EQ(cursor.count(), 20u);
  EXPECT_FALSE(cursor.state().solved);
  ASSERT_TRUE(cursor.back());
  EXPECT_EQ(cursor.count(), 19u);

  // Every position, visited forward and backward, equals a fresh replay.
  for (std::size_t c : {26u, 0u, 13u, 12u, 25u, 3u, 26u}) {
    const RoadmapState& s = cursor.seek(c);
    const RoadmapState r = replay(ev, c, 2);
    EXPECT_EQ(s.applied, r.applied);
    EXPECT_EQ(s.phase, r.phase);
    EXPECT_EQ(s.object.edgeCount(), r.object.edgeCount());
    EXPECT_EQ(s.grasps[0].nodeCount(), r.grasps[0].nodeCount());
    EXPECT_EQ(s.regrasp.edgeCount(), r.regrasp.edgeCount());
    EXPECT_EQ(s.solved, r.solved);
  }
  EXPECT_FALSE(cursor.step());
  EXPECT_EQ(cursor.seek(99).applied, 26u);
}

TEST(TraceTest, DescribeEventInWords) {
  const Trace trace = handMadeTrace();
  const auto& ev = trace.events();
  EXPECT_EQ(describeEvent(ev[11]), "phase seeding begins");
  EXPECT_EQ(describeEvent(ev[25]), "planning done");
  TraceEvent node = ev[13];
  node.roadmap = grasp(2);
  node.id = 12;
  EXPECT_EQ(describeEvent(node),
            "node 12 added to grasp 2 roadmap at (3.10, 1.50, 0.00): critical");
  EXPECT_EQ(describeEvent(ev[7]), "node 2 added to object roadmap at (2.50, 1.00, -0.25): guard");
  EXPECT_EQ(describeEvent(ev[9]),
            "edge 0 added to object roadmap between nodes 0 and 2: L+S+, length 1.20 m");
  EXPECT_EQ(describeEvent(ev[18]),
            "regrasp link 0 between regrasp nodes 0 and 1: walk from grasp 0 to grasp 1 around "
            "the box at (3.10, 1.50, 0.00), a walk of 3.10 m");
  EXPECT_EQ(describeEvent(ev[22]), "solution found: cost 12.50 s, 1 regrasp");
  TraceEvent two = ev[22];
  two.regrasps = 2;
  EXPECT_EQ(describeEvent(two), "solution found: cost 12.50 s, 2 regrasps");
  EXPECT_EQ(describeEvent(ev[24]),
            "optimization: shortcut between nodes 3 and 7 \"direct\"; plan length now 11.25 m (box "
            "path + walks)");
}

TEST(TraceTest, MalformedTracesAreRejectedNamingFileAndPath) {
  struct Case {
    const char* name;
    std::function<void(Json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"bad format", [](Json& d) { d["format"] = "pivot-trace/2"; },
       "t.json: format: unknown format \"pivot-trace/2\", expected \"pivot-trace/1\""},
      {"plan format", [](Json& d) { d["format"] = "pivot-plan/1"; },
       "t.json: format: unknown format \"pivot-plan/1\", expected \"pivot-trace/1\""},
      {"no format", [](Json& d) { d.erase("format"); },
       "t.json: (top level): missing \"format\": expected \"pivot-trace/1\""},
      {"no events", [](Json& d) { d.erase("events"); }, "t.json: events: missing required field"},
      {"grasps", [](Json& d) { d["grasps"] = -1; },
       "t.json: grasps: must be a number of grasps >= 0, got -1"},
      {"unknown kind", [](Json& d) { d["events"][12]["kind"] = "x"; },
       "t.json: events[12].kind: unknown node kind \"x\", expected one of guard, connector, "
       "critical, diffusion, start, goal, seed, walk"},
      {"unknown type", [](Json& d) { d["events"][3]["type"] = "teleport"; },
       "t.json: events[3].type: unknown event type \"teleport\", expected \"phase\", \"node\", "
       "\"edge\", \"regrasp\", \"solution\" or \"optimize\""},
      {"unknown phase", [](Json& d) { d["events"][4]["phase"] = "nap"; },
       "t.json: events[4].phase: unknown phase \"nap\", expected walk, visibility, seeding, "
       "diffusion, optimization or done"},
      {"dangling edge", [](Json& d) { d["events"][10]["b"] = 4; },
       "t.json: events[10].b: node 4 does not exist yet: the object roadmap has 4 nodes"},
      {"edge before its node", [](Json& d) { d["events"][14]["roadmap"] = "grasp 1"; },
       "t.json: events[14].a: node 0 does not exist yet: the grasp 1 roadmap has 0 nodes"},
      {"wrong node id", [](Json& d) { d["events"][7]["id"] = 3; },
       "t.json: events[7].id: node 3 added to the object roadmap, which has 2 nodes: expected "
       "id 2"},
      {"wrong edge id", [](Json& d) { d["events"][21]["id"] = 1; },
       "t.json: events[21].id: edge 1 added to the grasp 1 roadmap, which has 0 edges: expected "
       "id 0"},
      {"dangling regrasp link", [](Json& d) { d["events"][18]["b"] = 2; },
       "t.json: events[18].b: node 2 does not exist yet: the regrasp roadmap has 2 nodes"},
      {"missing grasp roadmap", [](Json& d) { d["events"][15]["roadmap"] = "grasp 2"; },
       "t.json: events[15].roadmap: \"grasp 2\" does not exist: the trace has 2 grasps"},
      {"odd grasp spelling", [](Json& d) { d["events"][15]["roadmap"] = "grasp 01"; },
       "t.json: events[15].roadmap: unknown roadmap \"grasp 01\", expected \"object\", "
       "\"grasp <index>\", \"regrasp\" or \"walk\""},
      {"regrasp grasp", [](Json& d) { d["events"][18]["to_grasp"] = 2; },
       "t.json: events[18].to_grasp: grasp 2 does not exist: the trace has 2 grasps"},
      {"bad pose",
       [](Json& d) {
         d["events"][5]["q"] = Json::array({1.0, 2.0});
       },
       "t.json: events[5].q: expected an array of 3 numbers, got 2 elements"},
      {"negative length", [](Json& d) { d["events"][9]["length"] = -1.0; },
       "t.json: events[9].length: must be >= 0, got -1.0"},
      {"missing word", [](Json& d) { d["events"][9].erase("word"); },
       "t.json: events[9].word: missing required field"},
      {"bad walk piece", [](Json& d) { d["events"][18]["walk"]["pieces"][0][0] = "L"; },
       "t.json: events[18].walk.pieces[0][0]: unknown path piece \"L\", expected \"L+\", "
       "\"L-\", \"S+\", \"S-\", \"R+\", \"R-\" or \"I\""},
      {"walk of another length", [](Json& d) { d["events"][18]["length"] = 3.0; },
       "t.json: events[18].length: the walk is 3.1 m long, not 3.0"},
      {"event not an object", [](Json& d) { d["events"][0] = 3; },
       "t.json: events[0]: expected an object, got a number"},
  };
  for (const Case& c : cases) {
    Json doc = goodDoc();
    c.edit(doc);
    EXPECT_EQ(parseError(doc), c.expected) << c.name;
  }
  EXPECT_EQ(parseError(goodDoc()), "");
}

TEST(TraceTest, LoadErrorsNameTheFile) {
  const test::TempDir dir;
  Json doc = goodDoc();
  doc["events"][12]["kind"] = "x";
  const auto bad = dir.write("t.json", doc.dump(2));
  try {
    loadTrace(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": events[12].kind: unknown node kind "
                                                         "\"x\"",
                                          0),
              0u)
        << e.what();
  }
  const auto broken = dir.write("broken.json", "{\"format\": \"pivot-trace/1\",\n  \"events\": [");
  try {
    loadTrace(broken);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(broken.string() + ":2:", 0), 0u) << e.what();
  }
  EXPECT_THROW(loadTrace(dir.path() / "missing.json"), InputError);
}

}  // namespace
}  // namespace pivot
