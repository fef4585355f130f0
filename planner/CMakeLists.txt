# The planning library: no OpenGL, no window, no printing, no global state.
#
# Each pipeline stage (a folder) is compiled on its own and sees only the stages it uses and
# theirs: its include root holds links to those folders and no others, so an include against
# the pipeline's order does not compile (docs/planner.md, "Layers"). pivot_planner is all of
# them in one library, with the whole folder as its include root for the code above it.
find_package(urdfdom REQUIRED)
# Clipper (polyclipping, Debian's libpolyclipping-dev) unions the projected triangles of mesh
# obstacles into footprints; see docs/planner.md for why this library.
find_library(PIVOT_POLYCLIPPING_LIBRARY polyclipping REQUIRED)
set(PIVOT_STAGE_ROOTS ${CMAKE_CURRENT_BINARY_DIR}/stages)

# pivot_stage(NAME USES stage... SOURCES file... [LIBRARIES target...]): the object library
# pivot_stage_NAME of the folder NAME, which may include its own headers and those of the
# stages it USES, directly or through them.
function(pivot_stage name)
  cmake_parse_arguments(S "" "" "USES;SOURCES;LIBRARIES" ${ARGN})
  set(visible ${name} error)  # error/InputError.h: every stage may throw it
  foreach(used IN LISTS S_USES)
    get_property(below GLOBAL PROPERTY PIVOT_STAGE_SEES_${used})
    if(NOT below)
      message(FATAL_ERROR "stage ${name} uses '${used}', which is not a stage declared before it")
    endif()
    list(APPEND visible ${below})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY PIVOT_STAGE_SEES_${name} ${visible})
  set(root ${PIVOT_STAGE_ROOTS}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(stage IN LISTS visible)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${stage} ${root}/${stage} SYMBOLIC)
  endforeach()
  add_library(pivot_stage_${name} OBJECT ${S_SOURCES})
  target_include_directories(pivot_stage_${name} PRIVATE ${root})
  target_link_libraries(pivot_stage_${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
                        ${S_LIBRARIES})
  set_property(GLOBAL APPEND PROPERTY PIVOT_PLANNER_STAGES pivot_stage_${name})
endfunction()

# In the pipeline's order.
pivot_stage(geometry SOURCES geometry/PlanarPath.cpp)
pivot_stage(scene USES geometry SOURCES
  scene/AtomicFile.cpp scene/JsonReader.cpp scene/Scene.cpp scene/SceneJson.cpp
  scene/RobotVolumes.cpp)
pivot_stage(settings USES scene SOURCES settings/SettingsTable.cpp)
pivot_stage(steering USES geometry SOURCES
  steering/ReedsShepp.cpp steering/Dubins.cpp steering/WalkingSteering.cpp)
pivot_stage(collision USES scene LIBRARIES fcl assimp::assimp SOURCES
  collision/Assembly.cpp collision/MeshLoader.cpp collision/Footprint.cpp
  collision/FootprintIndex.cpp collision/RectDistance.cpp collision/CollisionWorld.cpp
  collision/Solid.cpp collision/MotionValidator.cpp collision/SceneCheck.cpp)
pivot_stage(roadmap USES geometry SOURCES roadmap/Roadmap.cpp)
pivot_stage(trace USES roadmap scene SOURCES
  trace/Trace.cpp trace/TraceJson.cpp trace/TraceReplay.cpp)
pivot_stage(plan USES collision SOURCES
  plan/Plan.cpp plan/PlanJson.cpp plan/PlanValidator.cpp plan/PlanPlayback.cpp
  plan/MotionTime.cpp)
pivot_stage(regrasp USES plan steering roadmap trace settings SOURCES
  regrasp/PlannerSettings.cpp regrasp/ConfigurationSampler.cpp regrasp/WalkRoadmap.cpp
  regrasp/PassageGaps.cpp regrasp/VisibilityPrm.cpp regrasp/MultiplexedRoadmaps.cpp
  regrasp/PlanExtraction.cpp regrasp/Reachability.cpp regrasp/TransferConnect.cpp
  regrasp/WalkRound.cpp regrasp/RegraspPlanner.cpp)
pivot_stage(optimize USES regrasp SOURCES optimize/PlanOptimizer.cpp)
pivot_stage(pipeline USES optimize SOURCES pipeline/PlanningRun.cpp)
pivot_stage(robot USES collision LIBRARIES fcl urdfdom::urdfdom_model SOURCES
  robot/RobotModel.cpp robot/Kinematics.cpp robot/RobotProfile.cpp robot/SceneRobot.cpp
  robot/Standing.cpp
  robot/RobotBody.cpp)
pivot_stage(motion USES plan robot settings LIBRARIES fcl SOURCES
  motion/MotionSettings.cpp motion/PivotingSequence.cpp motion/ZmpPreviewControl.cpp motion/FootstepPlanner.cpp
  motion/WholeBodyIk.cpp motion/MotionJson.cpp motion/MotionCheck.cpp motion/BoxHold.cpp
  motion/MotionGenerator.cpp)
pivot_stage(export USES motion trace SOURCES
  export/MotionTables.cpp export/PlanCsv.cpp export/RoadmapGraphMl.cpp)

get_property(stages GLOBAL PROPERTY PIVOT_PLANNER_STAGES)
add_library(pivot_planner STATIC)
foreach(stage IN LISTS stages)
  target_sources(pivot_planner PRIVATE $<TARGET_OBJECTS:${stage}>)
endforeach()
target_include_directories(pivot_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pivot>)
# URDF reading for the robot model: urdfdom brings TinyXML, also used there for the XML checks.
# None of fcl, assimp, Clipper and urdfdom appears in our headers.
target_link_libraries(pivot_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fcl assimp::assimp ${PIVOT_POLYCLIPPING_LIBRARY} urdfdom::urdfdom_model)

# The physics replay (planner/simulate): MuJoCo (Debian's libmujoco-dev 2.2.2) executes a
# whole-body motion with contacts; see docs/simulation.md for why this engine. Found by hand:
# the package's CMake file names a qhull include folder that no Debian package installs.
find_path(PIVOT_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(PIVOT_MUJOCO_LIBRARY mujoco REQUIRED)
pivot_stage(simulate USES motion settings SOURCES
  simulate/PhysicsSettings.cpp simulate/BalanceStabilizer.cpp simulate/LimbTracking.cpp simulate/MujocoScene.cpp
  simulate/PhysicsReplay.cpp simulate/SimulationReport.cpp)
target_include_directories(pivot_stage_simulate PRIVATE ${PIVOT_MUJOCO_INCLUDE_DIR})
add_library(pivot_simulate STATIC $<TARGET_OBJECTS:pivot_stage_simulate>)
target_link_libraries(pivot_simulate PUBLIC pivot_planner PRIVATE ${PIVOT_MUJOCO_LIBRARY})
