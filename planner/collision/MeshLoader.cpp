#include "collision/MeshLoader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "error/InputError.h"
#include "scene/InputLimits.h"

namespace pivot {

namespace {

std::uint64_t bitsOf(double v) {
  v += 0.0;  // -0 and +0 are the same point
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// One vertex for each distinct position, so that triangles that meet share their edges. An
// open-addressing table of vertex indices: assimp's own pass (aiProcess_JoinIdenticalVertices)
// takes eight times as long on a million triangles.
class Welder {
 public:
  Welder(TriangleMesh& out, std::size_t expected) : out_(out) {
    std::size_t size = 16;
    while (size < expected + expected / 2) size *= 2;
    slots_.assign(size, -1);
  }

  int index(const std::array<double, 3>& v) {
    std::uint64_t h = bitsOf(v[0]) * 0x9E3779B97F4A7C15ull;
    h ^= bitsOf(v[1]) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= bitsOf(v[2]) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = static_cast<std::size_t>(h ^ (h >> 29)) & mask;; s = (s + 1) & mask) {
      if (slots_[s] < 0) {
        if (2 * out_.vertices.size() >= slots_.size()) {  // half full: grow, then look again
          grow();
          return index(v);
        }
        slots_[s] = static_cast<int>(out_.vertices.size());
        out_.vertices.push_back(v);
        return slots_[s];
      }
      const auto& u = out_.vertices[static_cast<std::size_t>(slots_[s])];
      if (bitsOf(u[0]) == bitsOf(v[0]) && bitsOf(u[1]) == bitsOf(v[1]) &&
          bitsOf(u[2]) == bitsOf(v[2]))
        return slots_[s];
    }
  }

 private:
  void grow() {
    std::vector<std::array<double, 3>> kept;
    kept.swap(out_.vertices);
    slots_.assign(slots_.size() * 2, -1);
    for (const auto& v : kept) index(v);
  }

  TriangleMesh& out_;
  std::vector<int> slots_;
};

// Node hierarchies deeper than this are refused (each level is a call).
constexpr int kMaxNodeDepth = 64;

void collect(const std::filesystem::path& file, const aiScene* scene, const aiNode* node,
             const aiMatrix4x4& parent, int depth, Welder& welder, TriangleMesh& out) {
  if (depth > kMaxNodeDepth)
    throw InputError(file.string() + ": its node hierarchy is deeper than " +
                     std::to_string(kMaxNodeDepth) + " levels");
  const aiMatrix4x4 transform = parent * node->mTransformation;
  std::vector<int> index;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    // A mesh drawn by many nodes counts once per node.
    if (out.triangles.size() + mesh->mNumFaces > limits::kMeshTriangles)
      throw InputError(file.string() + ": more than " + std::to_string(limits::kMeshTriangles) +
                       " triangles, the most a mesh file may have");
    index.resize(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(file.string() + ": vertex " + std::to_string(v) + " of mesh " +
                         std::to_string(node->mMeshes[m]) + " is not a finite point");
      index[v] = welder.index({p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no volume
      out.triangles.push_back(
          {index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(file, scene, node->mChildren[c], transform, depth + 1, welder, out);
}

}  // namespace

TriangleMesh loadTriangleMesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(file.string() + ": assimp cannot read it: " + importer.GetErrorString());
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  faces = std::min(faces, limits::kMeshTriangles);
  TriangleMesh out;
  out.triangles.reserve(faces);  // enough for every mesh drawn once
  // Closed meshes have about half as many distinct vertices as triangles.
  Welder welder(out, faces / 2 + 16);
  collect(file, scene, scene->mRootNode, aiMatrix4x4(), 0, welder, out);
  if (out.triangles.empty()) throw InputError(file.string() + ": the mesh has no triangles");
  return out;
}

}  // namespace pivot
