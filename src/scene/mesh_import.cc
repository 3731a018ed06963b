// Mesh import with assimp.
#include "scene/mesh_import.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace qtree::scene {

namespace {
constexpr int kMaxVertices = 100000;
constexpr double kMinExtent = 0.01;
constexpr double kMaxExtent = 1.0;

// Why a triangle mesh is not a closed, outward-facing surface, or "" when it is one: every
// undirected edge shared by exactly two triangles, and a positive enclosed volume (the
// triangles wound counter-clockwise seen from outside).
std::string SurfaceProblem(const aiMesh* m) {
  std::map<std::pair<unsigned, unsigned>, int> edges;
  double volume6 = 0.0;  // six times the signed volume (divergence theorem)
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    const aiFace& face = m->mFaces[f];
    if (face.mNumIndices != 3) return "has a face that is not a triangle";
    for (int k = 0; k < 3; ++k) {
      unsigned a = face.mIndices[k], b = face.mIndices[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
    const aiVector3D& p = m->mVertices[face.mIndices[0]];
    const aiVector3D& q = m->mVertices[face.mIndices[1]];
    const aiVector3D& r = m->mVertices[face.mIndices[2]];
    volume6 += static_cast<double>(p * (q ^ r));
  }
  for (const auto& [edge, count] : edges) {
    if (count != 2) {
      return "is not closed (an edge is shared by " + std::to_string(count) + " triangles, expected 2)";
    }
  }
  if (!(volume6 > 0.0)) return "is inside out (its triangles face inward: the enclosed volume is negative)";
  return "";
}

// Scales the vertices, then puts the axis at the xy centre of the bounding box and the base at
// z = 0; the box's extents in *size, the largest distance from the axis in *radius.
void Normalize(aiMesh* m, double scale, std::array<double, 3>* size, double* radius) {
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    aiVector3D& v = m->mVertices[i];
    v *= static_cast<float>(scale);
    const double c[3] = {v.x, v.y, v.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  const float cx = static_cast<float>(0.5 * (lo[0] + hi[0]));
  const float cy = static_cast<float>(0.5 * (lo[1] + hi[1]));
  const float z0 = static_cast<float>(lo[2]);
  *radius = 0.0;
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    aiVector3D& v = m->mVertices[i];
    v.x -= cx;
    v.y -= cy;
    v.z -= z0;
    *radius = std::max(*radius, std::hypot(static_cast<double>(v.x), static_cast<double>(v.y)));
  }
  for (int k = 0; k < 3; ++k) (*size)[k] = hi[k] - lo[k];
}

}  // namespace

bool ImportMesh(const std::string& path, double scale, ImportedMesh* mesh, std::string* error) {
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (ai == nullptr || ai->mNumMeshes == 0) {
    *error = "cannot read mesh '" + path + "': " + importer.GetErrorString();
    return false;
  }
  if (ai->mNumMeshes != 1) {
    *error = "mesh '" + path + "' holds " + std::to_string(ai->mNumMeshes) +
             " meshes; expected exactly one";
    return false;
  }
  aiMesh* m = ai->mMeshes[0];
  if (m->mNumVertices < 4 || m->mNumVertices > kMaxVertices) {
    *error = "mesh '" + path + "' has " + std::to_string(m->mNumVertices) +
             " vertices; expected 4 to " + std::to_string(kMaxVertices);
    return false;
  }
  if (const std::string problem = SurfaceProblem(m); !problem.empty()) {
    *error = "mesh '" + path + "' " + problem;
    return false;
  }
  std::array<double, 3> size;
  double radius = 0.0;
  Normalize(m, scale, &size, &radius);
  for (int k = 0; k < 3; ++k) {
    if (!(size[k] >= kMinExtent && size[k] <= kMaxExtent)) {
      *error = "mesh '" + path + "' is " + std::to_string(size[k]) + " m along axis " + std::to_string(k) +
               " after scaling; expected 0.01 to 1 m (check 'scale')";
      return false;
    }
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(ai, "stlb");
  if (blob == nullptr) {
    *error = "cannot export mesh '" + path + "' as STL: " + exporter.GetErrorString();
    return false;
  }
  mesh->stl.assign(static_cast<const char*>(blob->data), blob->size);
  mesh->radius = radius;
  mesh->size_x = size[0];
  mesh->size_y = size[1];
  mesh->height = size[2];
  mesh->vertices = static_cast<int>(m->mNumVertices);
  mesh->triangles = static_cast<int>(m->mNumFaces);
  return true;
}

}  // namespace qtree::scene
