// Mesh import with assimp.
#include "scene/mesh_import.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace qtree::scene {

namespace {
constexpr int kMaxVertices = 100000;
constexpr double kMinExtent = 0.01;
constexpr double kMaxExtent = 1.0;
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

  // closed: every undirected edge is shared by exactly two triangles
  std::map<std::pair<unsigned, unsigned>, int> edges;
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    const aiFace& face = m->mFaces[f];
    if (face.mNumIndices != 3) {
      *error = "mesh '" + path + "' has a face that is not a triangle";
      return false;
    }
    for (int k = 0; k < 3; ++k) {
      unsigned a = face.mIndices[k], b = face.mIndices[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, count] : edges) {
    if (count != 2) {
      *error = "mesh '" + path + "' is not closed (an edge is shared by " +
               std::to_string(count) + " triangles, expected 2)";
      return false;
    }
  }

  // scale, then put the axis at the xy centre of the bounding box and the base at z = 0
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
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    if (!(extent >= kMinExtent && extent <= kMaxExtent)) {
      *error = "mesh '" + path + "' is " + std::to_string(extent) +
               " m along axis " + std::to_string(k) +
               " after scaling; expected 0.01 to 1 m (check 'scale')";
      return false;
    }
  }
  const float cx = static_cast<float>(0.5 * (lo[0] + hi[0]));
  const float cy = static_cast<float>(0.5 * (lo[1] + hi[1]));
  const float z0 = static_cast<float>(lo[2]);
  double radius = 0.0;
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    aiVector3D& v = m->mVertices[i];
    v.x -= cx;
    v.y -= cy;
    v.z -= z0;
    radius = std::max(radius, std::hypot(static_cast<double>(v.x), static_cast<double>(v.y)));
  }

  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(ai, "stlb");
  if (blob == nullptr) {
    *error = "cannot export mesh '" + path + "' as STL: " + exporter.GetErrorString();
    return false;
  }
  mesh->stl.assign(static_cast<const char*>(blob->data), blob->size);
  mesh->radius = radius;
  mesh->size_x = hi[0] - lo[0];
  mesh->size_y = hi[1] - lo[1];
  mesh->height = hi[2] - lo[2];
  mesh->vertices = static_cast<int>(m->mNumVertices);
  mesh->triangles = static_cast<int>(m->mNumFaces);
  return true;
}

}  // namespace qtree::scene
