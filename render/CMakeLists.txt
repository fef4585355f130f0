# The renderer: OpenGL 3.3 core, headless through EGL. No main, no printing, no global state;
# it uses planner/ only for the data it draws.
add_library(pivot_render
  DrawList.cpp
  EglContext.cpp
  GlfwWindow.cpp
  GpuBatch.cpp
  ImageCompare.cpp
  Layers.cpp
  Legend.cpp
  OffscreenView.cpp
  OrbitCamera.cpp
  Png.cpp
  RoadmapGeometry.cpp
  RobotGeometry.cpp
  SceneGeometry.cpp
  SceneRenderer.cpp
  TextAtlas.cpp
  TopCamera.cpp
)
# Included as "render/EglContext.h", so a reader sees which library a header is from.
target_include_directories(pivot_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pivot>)
target_link_libraries(pivot_render
  PUBLIC pivot_planner
  PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG PkgConfig::IMGUI glfw)
