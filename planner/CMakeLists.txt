# The planning library: no OpenGL, no window, no printing, no global state.
add_library(pivot_planner
  geometry/PlanarPath.cpp
  scene/AtomicFile.cpp
  scene/JsonReader.cpp
  scene/Scene.cpp
  scene/SceneJson.cpp
  steering/ReedsShepp.cpp
  steering/Dubins.cpp
  steering/WalkingSteering.cpp
  roadmap/Roadmap.cpp
  trace/Trace.cpp
  trace/TraceJson.cpp
  trace/TraceReplay.cpp
  collision/Assembly.cpp
  collision/MeshLoader.cpp
  collision/Footprint.cpp
  collision/FootprintIndex.cpp
  collision/RectDistance.cpp
  collision/CollisionWorld.cpp
  collision/Solid.cpp
  collision/MotionValidator.cpp
  collision/SceneCheck.cpp
  plan/Plan.cpp
  plan/PlanJson.cpp
  plan/PlanValidator.cpp
  plan/PlanPlayback.cpp
  plan/MotionTime.cpp
  regrasp/PlannerSettings.cpp
  regrasp/ConfigurationSampler.cpp
  regrasp/WalkRoadmap.cpp
  regrasp/PassageGaps.cpp
  regrasp/VisibilityPrm.cpp
  regrasp/MultiplexedRoadmaps.cpp
  regrasp/PlanExtraction.cpp
  regrasp/Reachability.cpp
  regrasp/TransferConnect.cpp
  regrasp/WalkRound.cpp
  regrasp/RegraspPlanner.cpp
  optimize/PlanOptimizer.cpp
  optimize/PlanningRun.cpp
  motion/PivotingSequence.cpp
  motion/ZmpPreviewControl.cpp
  motion/FootstepPlanner.cpp
  motion/WholeBodyIk.cpp
  motion/MotionJson.cpp
  motion/MotionCheck.cpp
  motion/BoxHold.cpp
  motion/MotionGenerator.cpp
  robot/RobotModel.cpp
  robot/Kinematics.cpp
  robot/RobotProfile.cpp
  robot/Standing.cpp
  robot/RobotBody.cpp
  export/MotionTables.cpp
  export/PlanCsv.cpp
  export/RoadmapGraphMl.cpp
)
target_include_directories(pivot_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pivot>)
target_link_libraries(pivot_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fcl assimp::assimp)
# URDF reading for the robot model; urdfdom brings TinyXML, also used there for the XML checks.
# Neither appears in our headers.
find_package(urdfdom REQUIRED)
# Clipper (polyclipping, Debian's libpolyclipping-dev) unions the projected triangles of mesh
# obstacles into footprints; see docs/planner.md for why this library.
find_library(PIVOT_POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_link_libraries(pivot_planner PRIVATE ${PIVOT_POLYCLIPPING_LIBRARY})
target_link_libraries(pivot_planner PRIVATE urdfdom::urdfdom_model)

# The physics replay (planner/simulate): MuJoCo (Debian's libmujoco-dev 2.2.2) executes a
# whole-body motion with contacts; see docs/simulation.md for why this engine. Found by hand:
# the package's CMake file names a qhull include folder that no Debian package installs.
find_path(PIVOT_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(PIVOT_MUJOCO_LIBRARY mujoco REQUIRED)
add_library(pivot_simulate
  simulate/BalanceStabilizer.cpp
  simulate/LimbTracking.cpp
  simulate/MujocoScene.cpp
  simulate/PhysicsReplay.cpp
  simulate/SimulationReport.cpp
)
target_include_directories(pivot_simulate PRIVATE ${PIVOT_MUJOCO_INCLUDE_DIR})
target_link_libraries(pivot_simulate PUBLIC pivot_planner PRIVATE ${PIVOT_MUJOCO_LIBRARY})
