# Everything the executable does, as a library the GUI benchmark links too.
add_library(pivot_app STATIC
  SceneLoading.cpp
  BenchResults.cpp
  VideoEncoder.cpp
  VideoRecording.cpp
  SceneSummary.cpp
  OptionChecks.cpp
  PlannerOptions.cpp
  commands/BenchCommand.cpp
  commands/CheckCommand.cpp
  commands/DemoCommand.cpp
  commands/ExportCommand.cpp
  commands/GuiCommand.cpp
  gui/BalanceChart.cpp
  gui/EditGeometry.cpp
  gui/FileBrowser.cpp
  gui/GuiApp.cpp
  gui/GuiPanels.cpp
  gui/GuiRunners.cpp
  gui/GuiScript.cpp
  gui/KeyTaps.cpp
  gui/PlannerJob.cpp
  gui/SceneHistory.cpp
  gui/Shortcuts.cpp
  gui/TraceTimeline.cpp
  gui/WindowEvents.cpp
  commands/MotionCommand.cpp
  commands/PlanCommand.cpp
  commands/RenderCommand.cpp
  commands/SimulateCommand.cpp
  commands/SteerCommand.cpp
  commands/SteerLine.cpp
  commands/ValidateCommand.cpp
)
target_include_directories(pivot_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pivot_app PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          PIVOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(pivot_app PUBLIC pivot_planner pivot_simulate pivot_render CLI11::CLI11 Threads::Threads
                                    PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
add_executable(pivot main.cpp)
target_compile_definitions(pivot PRIVATE PIVOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(pivot PRIVATE pivot_app)
# build/<preset>/pivot, where the README says it is.
set_target_properties(pivot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
