# A project of our users: builds against an installed Pivot with find_package.
cmake_minimum_required(VERSION 3.25)
project(pivot_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Pivot 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Pivot::planner Pivot::render)
