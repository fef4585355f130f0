# The Python module `pivot` (pybind11 from Debian): built into build/<preset>/python/, so
# PYTHONPATH=build/release/python python3 -c "import pivot" works after the build.
pybind11_add_module(pivot_python MODULE NO_EXTRAS
  PivotModule.cpp
  SceneBindings.cpp
  PlanBindings.cpp
  TraceBindings.cpp
  MotionBindings.cpp
  RenderBindings.cpp
)
target_link_libraries(pivot_python PRIVATE pivot_planner pivot_render)
target_compile_definitions(pivot_python PRIVATE PIVOT_VERSION="${PROJECT_VERSION}"
                                                PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(pivot_python PROPERTIES
  OUTPUT_NAME pivot
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
