// Mesh objects: read with assimp, checked, normalised and exported as the STL MuJoCo 2.2 reads.
#pragma once

#include <string>

namespace qtree::scene {

// A mesh prepared for the composed model.
struct ImportedMesh {
  std::string stl;          // binary STL bytes, vertices in metres, axis at x = y = 0, base z = 0
  double radius = 0.0;      // bounding cylinder about the vertical axis (m)
  double size_x = 0.0;      // bounding box full extents (m)
  double size_y = 0.0;
  double height = 0.0;
  int vertices = 0;         // after joining identical vertices
  int triangles = 0;
};

// Reads a mesh in any format assimp knows, scales it, and checks it is closed with a sane size
// (1 cm .. 1 m) and vertex count (4 .. 100000). Returns an error message in *error when not.
bool ImportMesh(const std::string& path, double scale, ImportedMesh* mesh, std::string* error);

}  // namespace qtree::scene
