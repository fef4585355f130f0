#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace pivot {

/// Triangles of a mesh file, all its meshes merged, in the file's units and axes; vertices at the
/// same position are one vertex, so triangles that meet share their edges.
struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Loads any mesh format assimp reads. Throws InputError "file: why" when it cannot.
TriangleMesh loadTriangleMesh(const std::filesystem::path& file);

}  // namespace pivot
