#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "collision/CollisionWorld.h"
#include "collision/Footprint.h"
#include "collision/FootprintIndex.h"
#include "collision/SceneCheck.h"
#include "regrasp/PassageGaps.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

const HeightBand kBand{0.01, 1.54};

// A closed prism over a simple outline (counter-clockwise), its caps fanned from outline[fan]
// (which must see every other vertex).
void addPrism(TriangleMesh& m, const std::vector<Point2>& outline, double z0, double z1,
              std::size_t fan = 0) {
  const int base = static_cast<int>(m.vertices.size());
  const int n = static_cast<int>(outline.size());
  for (const Point2& p : outline) m.vertices.push_back({p[0], p[1], z0});
  for (const Point2& p : outline) m.vertices.push_back({p[0], p[1], z1});
  const int f = static_cast<int>(fan);
  for (int k = 1; k + 1 < n; ++k) {
    const int i = (f + k) % n, j = (f + k + 1) % n;
    m.triangles.push_back({base + f, base + j, base + i});              // bottom, facing down
    m.triangles.push_back({base + n + f, base + n + i, base + n + j});  // top
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({base + i, base + j, base + n + j});
    m.triangles.push_back({base + i, base + n + j, base + n + i});
  }
}

TriangleMesh prism(const std::vector<Point2>& outline, double z0, double z1, std::size_t fan = 0) {
  TriangleMesh m;
  addPrism(m, outline, z0, z1, fan);
  return m;
}

std::vector<Point2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// An L: a 2 m arm along x and a 1.5 m arm along y, 0.2 m thick; its inner corner is index 3.
const std::vector<Point2> kL{{0, 0}, {2, 0}, {2, 0.2}, {0.2, 0.2}, {0.2, 1.5}, {0, 1.5}};

double ringArea(const std::vector<Point2>& r) {
  double a = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point2& p = r[i];
    const Point2& q = r[(i + 1) % r.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2.0;
}

FloorRect rectAt(double x, double y, double yaw, double sx, double sy) {
  return FloorRect::make({x, y, yaw}, sx, sy);
}

TEST(Footprint, BoxIsItsRectangleAndAFlatBoxIsFloor) {
  const Footprint f = boxFootprint({3.0, 2.0, 1.0, 0.4, 0.3, 1.2}, kBand);
  ASSERT_EQ(f.polygons.size(), 1u);
  EXPECT_EQ(f.polygons[0].outer.size(), 4u);
  EXPECT_NEAR(ringArea(f.polygons[0].outer), 0.4, 2e-6);  // corners on the 1 µm grid
  const FloorRect r = FloorRect::make({3.0, 2.0, 0.3}, 1.0, 0.4);
  for (const Point2& p : f.polygons[0].outer) {
    bool corner = false;
    for (int i = 0; i < 4; ++i)
      corner = corner || std::hypot(p[0] - r.corners[2 * i], p[1] - r.corners[2 * i + 1]) < 1e-6;
    EXPECT_TRUE(corner) << p[0] << ", " << p[1];
  }
  EXPECT_TRUE(boxFootprint({3.0, 2.0, 1.0, 0.4, 0.0, 0.005}, kBand).empty());
}

TEST(Footprint, NonConvexWallIsOneOutlineWithItsNotchFree) {
  const Footprint f = meshFootprint(prism(kL, 0.0, 1.2, 3), {}, 1.0, kBand);
  ASSERT_EQ(f.polygons.size(), 1u);
  EXPECT_TRUE(f.lines.empty());
  EXPECT_EQ(f.polygons[0].outer.size(), 6u);
  EXPECT_NEAR(ringArea(f.polygons[0].outer), 2.0 * 0.2 + 0.2 * 1.3, 1e-6);
  EXPECT_EQ(f.floorTriangles, 4u);  // the bottom cap, at z = 0
  const FootprintIndex index({f});
  EXPECT_TRUE(index.inside(0.1, 1.0));
  EXPECT_TRUE(index.inside(1.5, 0.1));
  EXPECT_FALSE(index.inside(1.0, 1.0));  // in the notch
  // A 0.5 m box in the notch, 0.3 m from both arms.
  EXPECT_NEAR(index.distance(rectAt(0.75, 0.75, 0.0, 0.5, 0.5)), 0.3, 1e-6);
}

TEST(Footprint, OverlappingComponentsBecomeOneArea) {
  TriangleMesh m;
  addPrism(m, rectangle(0, 0, 2, 0.2), 0.0, 1.2);
  addPrism(m, rectangle(0, 0, 0.2, 1.5), 0.0, 1.2);
  addPrism(m, rectangle(4, 0, 5, 1), 0.0, 0.8);
  const Footprint f = meshFootprint(m, {}, 1.0, kBand);
  ASSERT_EQ(f.polygons.size(), 2u);
  double area = 0.0;
  for (const FootprintPolygon& p : f.polygons) area += ringArea(p.outer);
  EXPECT_NEAR(area, 0.66 + 1.0, 1e-6);
}

TEST(Footprint, ClosedRingKeepsItsCourtyardFreeEvenWhenTallerThanTheBand) {
  // A square ring of walls 3 m tall, 0.5 m thick: top and bottom lie outside the band, so only
  // the cross-sections at the band's ends cover its inside.
  TriangleMesh m;
  const std::vector<Point2> outer = rectangle(0, 0, 3, 3);
  const std::vector<Point2> inner = rectangle(0.5, 0.5, 2.5, 2.5);
  // Four closed blocks that meet: the ring as several overlapping components.
  addPrism(m, rectangle(0, 0, 3, 0.5), -0.1, 3.0);
  addPrism(m, rectangle(0, 2.5, 3, 3), -0.1, 3.0);
  addPrism(m, rectangle(0, 0, 0.5, 3), -0.1, 3.0);
  addPrism(m, rectangle(2.5, 0, 3, 3), -0.1, 3.0);
  const Footprint f = meshFootprint(m, {}, 1.0, kBand);
  ASSERT_EQ(f.polygons.size(), 1u);
  ASSERT_EQ(f.polygons[0].holes.size(), 1u);
  EXPECT_NEAR(ringArea(f.polygons[0].outer), 9.0, 1e-6);
  EXPECT_NEAR(ringArea(f.polygons[0].holes[0]), -4.0, 1e-6);
  const FootprintIndex index({f});
  EXPECT_FALSE(index.inside(1.5, 1.5));
  EXPECT_TRUE(index.inside(0.25, 1.5));
  EXPECT_FALSE(index.overlaps(rectAt(1.5, 1.5, 0.4, 0.5, 0.5)));
  EXPECT_NEAR(index.distance(rectAt(1.5, 1.5, 0.0, 0.5, 0.5)), 0.75, 1e-6);
  // Wholly inside the wall's material, touching no outline: still a collision.
  EXPECT_TRUE(index.overlaps(rectAt(0.25, 1.5, 0.0, 0.2, 0.2)));
  EXPECT_EQ(index.distance(rectAt(0.25, 1.5, 0.0, 0.2, 0.2)), 0.0);
}

TEST(Footprint, SolidBlockSunkBelowTheFloorCoversItsInside) {
  // 3 x 3 x 2.1 m, from 0.1 m below the floor: no face of it lies inside the band but its sides.
  const Footprint f = meshFootprint(prism(rectangle(2, 2, 5, 5), -0.1, 2.0), {}, 1.0, kBand);
  ASSERT_EQ(f.polygons.size(), 1u);
  EXPECT_NEAR(ringArea(f.polygons[0].outer), 9.0, 1e-6);
  const FootprintIndex index({f});
  EXPECT_TRUE(index.overlaps(rectAt(3.5, 3.5, 0.2, 0.5, 0.5)));
}

TEST(Footprint, UprightSheetWithNoThicknessIsALine) {
  // One vertical quad from (1, 0) to (1, 2), 2 m tall: an open mesh with no area seen from above.
  TriangleMesh m;
  m.vertices = {{1, 0, 0}, {1, 2, 0}, {1, 2, 2}, {1, 0, 2}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Footprint f = meshFootprint(m, {}, 1.0, kBand);
  EXPECT_TRUE(f.polygons.empty());
  ASSERT_EQ(f.lines.size(), 1u);
  const FootprintIndex index({f});
  EXPECT_TRUE(index.overlaps(rectAt(1.0, 1.0, 0.3, 0.5, 0.5)));
  EXPECT_FALSE(index.inside(1.5, 1.0));
  EXPECT_NEAR(index.distance(rectAt(1.5, 1.0, 0.0, 0.5, 0.5)), 0.25, 1e-6);
  EXPECT_NEAR(index.distance(rectAt(1.0, 2.5, 0.0, 0.5, 0.5)), 0.25, 1e-6);
}

TEST(Footprint, RoomOfSheetsJoinedAtTheCornersLeavesItsFloorFree) {
  // Four upright walls of no thickness that meet at the corners: their cross-section closes
  // round the room, but they bound no solid, so the room's floor stays free.
  TriangleMesh m;
  const std::vector<Point2> corners = rectangle(0, 0, 6, 4);
  for (const Point2& c : corners) m.vertices.push_back({c[0], c[1], 0.0});
  for (const Point2& c : corners) m.vertices.push_back({c[0], c[1], 2.5});
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    m.triangles.push_back({i, j, 4 + j});
    m.triangles.push_back({i, 4 + j, 4 + i});
  }
  const Footprint f = meshFootprint(m, {}, 1.0, kBand);
  EXPECT_TRUE(f.polygons.empty());
  double length = 0.0;
  for (const auto& line : f.lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      length += std::hypot(line[i + 1][0] - line[i][0], line[i + 1][1] - line[i][1]);
  EXPECT_NEAR(length, 20.0, 1e-5);
  const FootprintIndex index({f});
  EXPECT_FALSE(index.overlaps(rectAt(3.0, 2.0, 0.3, 0.5, 0.5)));
  EXPECT_NEAR(index.distance(rectAt(3.0, 2.0, 0.0, 0.5, 0.5)), 1.75, 1e-6);
  // With a solid post in the room the walls are cut against its area: all of them stay.
  addPrism(m, rectangle(2.9, 1.9, 3.1, 2.1), 0.0, 1.0);
  const Footprint g = meshFootprint(m, {}, 1.0, kBand);
  EXPECT_EQ(g.polygons.size(), 1u);
  length = 0.0;
  for (const auto& line : g.lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      length += std::hypot(line[i + 1][0] - line[i][0], line[i + 1][1] - line[i][1]);
  EXPECT_NEAR(length, 20.0, 1e-5);
}

TEST(Footprint, SliverRoundedOffItsLineKeepsItsWholeLength) {
  // An upright triangle along y whose middle vertex rounds 1 µm off the line through the others:
  // a sliver 2 m long, kept whole as a line (its ends are the points farthest apart, not the
  // lowest and highest by x).
  TriangleMesh m;
  m.vertices = {{1.0000004, 0.0, 0.1}, {1.0000006, 1.0, 0.6}, {1.0000004, 2.0, 1.1}};
  m.triangles = {{0, 1, 2}};
  const Footprint f = meshFootprint(m, {}, 1.0, kBand);
  EXPECT_TRUE(f.polygons.empty());
  ASSERT_EQ(f.lines.size(), 1u);
  const auto& l = f.lines[0];
  EXPECT_NEAR(std::hypot(l.back()[0] - l.front()[0], l.back()[1] - l.front()[1]), 2.0, 1e-5);
}

TEST(Footprint, SheetsOnAnAreasOutlineAddNoLines) {
  // A closed prism whose top lies above the band: its side faces project onto its outline.
  const Footprint f = meshFootprint(prism(kL, 0.0, 2.5, 3), {}, 1.0, kBand);
  EXPECT_EQ(f.polygons.size(), 1u);
  EXPECT_TRUE(f.lines.empty());
  EXPECT_EQ(f.aboveTriangles, 4u);
}

TEST(Footprint, FloorOnlyMeshIsEmpty) {
  const Footprint f = meshFootprint(prism(rectangle(0, 0, 9, 6), 0.0, 0.002), {}, 1.0, kBand);
  EXPECT_TRUE(f.empty());
  EXPECT_EQ(f.floorTriangles, f.triangles);
}

TEST(Footprint, ScaledAndPosedMeshLandsWhereItsPoseSays) {
  // The L authored in centimetres, in a frame turned 0.9 rad and shifted; the pose undoes it.
  const Pose2 pose{3.0, -1.0, 0.9};
  std::vector<Point2> authored;
  for (const Point2& p : kL) {
    const Pose2 local = relative(pose, {p[0], p[1], 0.0});
    authored.push_back({local.x * 100.0, local.y * 100.0});
  }
  const Footprint posed = meshFootprint(prism(authored, 0.0, 120.0, 3), pose, 0.01, kBand);
  const Footprint world = meshFootprint(prism(kL, 0.0, 1.2, 3), {}, 1.0, kBand);
  ASSERT_EQ(posed.polygons.size(), 1u);
  ASSERT_EQ(posed.polygons[0].outer.size(), world.polygons[0].outer.size());
  for (std::size_t i = 0; i < world.polygons[0].outer.size(); ++i) {
    EXPECT_NEAR(posed.polygons[0].outer[i][0], world.polygons[0].outer[i][0], 2e-6);
    EXPECT_NEAR(posed.polygons[0].outer[i][1], world.polygons[0].outer[i][1], 2e-6);
  }
}

TEST(Footprint, DegenerateTrianglesChangeNothing) {
  TriangleMesh m = prism(kL, 0.0, 1.2, 3);
  const Footprint clean = meshFootprint(m, {}, 1.0, kBand);
  m.triangles.push_back({0, 0, 0});       // a point
  m.triangles.push_back({0, 1, 1});       // an edge twice
  m.triangles.push_back({0, 1, 7});       // upright, along the outline
  m.vertices.push_back({1.0, 0.0, 0.5});  // on the edge from vertex 0 to 1
  m.triangles.push_back({0, 1, static_cast<int>(m.vertices.size()) - 1});  // collinear sliver
  const Footprint dirty = meshFootprint(m, {}, 1.0, kBand);
  ASSERT_EQ(dirty.polygons.size(), 1u);
  EXPECT_TRUE(dirty.lines.empty());
  EXPECT_EQ(dirty.polygons[0].outer, clean.polygons[0].outer);
}

TEST(Footprint, DistanceAgreesWithFclOnRandomPoses) {
  // The L wall in 3D (FCL's mesh distance) against its footprint, for prisms standing on the
  // floor: they overlap the wall in height, so the 3D distance is the planar one.
  const TriangleMesh mesh = prism(kL, 0.0, 1.2, 3);
  const Pose2 place{1.0, 0.5, 0.4};
  const FootprintIndex index({meshFootprint(mesh, place, 1.0, kBand)});

  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points;
  for (const auto& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<fcl::Triangle> tris;
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(points, tris);
  model->endModel();
  fcl::Transform3d wallPose = fcl::Transform3d::Identity();
  wallPose.linear() = Eigen::AngleAxisd(place.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  wallPose.translation() << place.x, place.y, 0.0;
  fcl::CollisionObjectd wall(model, wallPose);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-1.5, 4.0), y(-1.0, 3.5), yaw(-3.2, 3.2);
  auto shape = std::make_shared<fcl::Boxd>(0.5, 0.4, 0.7);
  int apart = 0, touching = 0;
  for (int i = 0; i < 2000; ++i) {
    const Pose2 p{x(rng), y(rng), yaw(rng)};
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() << p.x, p.y, 0.35;
    fcl::CollisionObjectd box(shape, t);
    const double ours = index.distance(rectAt(p.x, p.y, p.yaw, 0.5, 0.4));
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(&box, &wall, creq, cres);
    if (cres.isCollision()) {
      // The box is wider than the wall is thick: it cannot hide inside it.
      EXPECT_EQ(ours, 0.0) << p.x << " " << p.y << " " << p.yaw;
      ++touching;
      continue;
    }
    fcl::DistanceRequestd dreq;
    dreq.enable_nearest_points = false;
    fcl::DistanceResultd dres;
    fcl::distance(&box, &wall, dreq, dres);
    EXPECT_NEAR(ours, dres.min_distance, 1e-5) << p.x << " " << p.y << " " << p.yaw;
    ++apart;
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(touching, 100);
}

TEST(Footprint, InsideGridAgreesWithRayCasting) {
  // Many footprints, some overlapping, some with holes: the grid's answer against the rays
  // that touching() casts, on random points.
  std::vector<Footprint> fs;
  TriangleMesh ring;
  addPrism(ring, rectangle(0, 0, 3, 0.5), 0.0, 3.0);
  addPrism(ring, rectangle(0, 2.5, 3, 3), 0.0, 3.0);
  addPrism(ring, rectangle(0, 0, 0.5, 3), 0.0, 3.0);
  addPrism(ring, rectangle(2.5, 0, 3, 3), 0.0, 3.0);
  fs.push_back(meshFootprint(ring, {0.3, 0.7, 0.2}, 1.0, kBand));
  fs.push_back(meshFootprint(prism(kL, 0.0, 1.2, 3), {4.0, 1.0, -0.7}, 1.0, kBand));
  fs.push_back(boxFootprint({1.5, 1.5, 0.3, 2.0, 0.3, 1.0}, kBand));
  fs.push_back(rectangleFootprint({-0.5, 0.0, 0.0}, 1.0, 10.0));
  const FootprintIndex index(fs);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-2.0, 7.0), y(-2.0, 5.0);
  for (int i = 0; i < 20000; ++i) {
    const double px = x(rng), py = y(rng);
    const bool byRay = !index.touching(rectAt(px, py, 0.0, 1e-7, 1e-7)).empty();
    ASSERT_EQ(index.inside(px, py), byRay) << px << " " << py;
  }
}

TEST(PassageGaps, FoundBetweenWallsWhateverTheirSpelling) {
  // Two walls along y with a 0.7 m slot between y = 2 and y = 2.7, at x = 3.
  const std::vector<Footprint> boxes{boxFootprint({3.0, 1.0, 0.2, 2.0, 0.0, 1.2}, kBand),
                                     boxFootprint({3.0, 4.35, 0.2, 3.3, 0.0, 1.2}, kBand)};
  // The same walls joined behind by a third (a U, one non-convex polygon) in one mesh.
  TriangleMesh u;
  addPrism(u, rectangle(2.9, 0.0, 3.1, 2.0), 0.0, 1.2);
  addPrism(u, rectangle(2.9, 2.7, 3.1, 6.0), 0.0, 1.2);
  addPrism(u, rectangle(2.9, 0.0, 6.0, 0.2), 0.0, 1.2);
  addPrism(u, rectangle(5.8, 0.0, 6.0, 6.0), 0.0, 1.2);
  addPrism(u, rectangle(2.9, 5.8, 6.0, 6.0), 0.0, 1.2);
  const std::vector<Footprint> joined{meshFootprint(u, {}, 1.0, kBand)};
  ASSERT_EQ(joined[0].polygons.size(), 1u);
  for (const auto* set : {&boxes, &joined}) {
    const std::vector<Pose2> gaps = passageGaps(FootprintIndex(*set), 0.5, 1.0);
    ASSERT_FALSE(gaps.empty());
    EXPECT_NEAR(gaps[0].x, 3.0, 0.11);
    EXPECT_NEAR(gaps[0].y, 2.35, 1e-6);
    EXPECT_NEAR(std::abs(std::cos(gaps[0].yaw)), 1.0, 1e-6);  // crossing along x
  }
}

TEST(PassageGaps, NoneAcrossAWallsInside) {
  // A wall 0.8 m thick: its two long sides are 0.8 m apart, with no floor between them.
  const std::vector<Footprint> fs{boxFootprint({3.0, 3.0, 4.0, 0.8, 0.0, 1.2}, kBand)};
  EXPECT_TRUE(passageGaps(FootprintIndex(fs), 0.5, 1.0).empty());
}

std::filesystem::path writeObj(const std::string& name, const TriangleMesh& m) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream out(file);
  for (const auto& v : m.vertices) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return file;
}

Scene roomWithMeshes(const std::vector<std::pair<std::string, std::filesystem::path>>& meshes) {
  Scene scene;
  scene.name = "room";
  scene.source = "room.json";
  scene.bounds = {0, 0, 9, 6};
  recomputeFaceGrasps(scene);
  scene.start = {1.5, 1.5, 0.0};
  scene.goal = {7.5, 1.5, 0.0};
  for (const auto& [name, file] : meshes) {
    MeshObstacle m;
    m.file = file.string();
    m.resolved = file;
    scene.obstacles.push_back({name, m, Json::object()});
  }
  return scene;
}

TEST(CollisionWorld, RoomMeshWithAFloorSlabPlansOnItsFloor) {
  TriangleMesh room = prism(rectangle(0, 0, 9, 6), 0.0, 0.002);
  addPrism(room, rectangle(4.4, 0.0, 4.6, 4.0), 0.0, 1.2);
  const Scene scene = roomWithMeshes({{"walls", writeObj("room_with_floor.obj", room)}});
  const CollisionWorld world(scene);
  const Assembly box = objectAssembly(scene);
  EXPECT_FALSE(world.collides(box, scene.start));
  EXPECT_TRUE(world.collides(box, {4.5, 2.0, 0.0}));
  EXPECT_EQ(world.obstaclesHit(box, {4.5, 2.0, 0.0}), std::vector<std::string>{"walls"});
  EXPECT_NEAR(world.distance(box, {3.0, 2.0, 0.0}), 4.4 - 3.25, 1e-6);
  for (const SceneProblem& p : checkScene(scene, world)) EXPECT_FALSE(p.error) << p.message;
  // In 3D the slab is floor too: a foot on it touches nothing; a foot in the wall does.
  Solid foot;
  foot.size = {0.2, 0.1, 0.02};
  foot.pose.translation() << 2.0, 2.0, 0.01;
  EXPECT_EQ(world.obstacleTouching(foot), "");
  foot.pose.translation() << 4.5, 2.0, 0.01;
  EXPECT_EQ(world.obstacleTouching(foot), "walls");
}

TEST(SceneCheck, WarnsOfAnObstacleWithNoFootprint) {
  const Scene scene =
      roomWithMeshes({{"rug", writeObj("rug.obj", prism(rectangle(3, 3, 5, 4), 0.0, 0.005))}});
  const CollisionWorld world(scene);
  const std::vector<SceneProblem> problems = checkScene(scene, world);
  bool warned = false;
  for (const SceneProblem& p : problems) {
    EXPECT_FALSE(p.error) << p.message;
    if (p.path == "obstacles[0]") {
      warned = true;
      EXPECT_NE(p.message.find("'rug' has no footprint"), std::string::npos) << p.message;
    }
  }
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace pivot
