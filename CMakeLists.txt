cmake_minimum_required(VERSION 3.25)
project(pivot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PIVOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PIVOT_BUILD_TESTS "Build the tests and benchmarks" ON)
option(PIVOT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# The Python module is left out of sanitizer builds: the interpreter would need their runtimes.
if(PIVOT_SANITIZE OR PIVOT_FUZZ)
  set(PIVOT_PYTHON_DEFAULT OFF)
else()
  set(PIVOT_PYTHON_DEFAULT ON)
endif()
option(PIVOT_PYTHON "Build the Python module (pybind11)" ${PIVOT_PYTHON_DEFAULT})
# The libraries go into the Python module, a shared object, as well as into the executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra)
# Flags a program built against these libraries needs too (tests/install's consumer).
set(PIVOT_CONSUMER_FLAGS "")
if(PIVOT_SANITIZE)
  # Undefined behaviour stops the program, so a test or a fuzzer sees it as a failure.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  string(APPEND PIVOT_CONSUMER_FLAGS " -fsanitize=address,undefined")
endif()
if(PIVOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PIVOT_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage for libFuzzer in every library; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
  string(APPEND PIVOT_CONSUMER_FLAGS " -fsanitize=fuzzer-no-link")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# GLVND: libOpenGL for GL itself, libEGL for a headless context.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
find_package(glfw3 3.3 REQUIRED)
# Dear ImGui 1.86 from Debian is a static library with its back ends, found by pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Debian's Python: the packages the bindings and the Python tests use (pybind11, numpy, pytest,
# networkx, matplotlib) are Debian's, and another python3 earlier on PATH would not see them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(PIVOT_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

add_subdirectory(planner)
add_subdirectory(render)
add_subdirectory(app)
if(PIVOT_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/Install.cmake)

if(PIVOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PIVOT_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
