// Mesh objects as users have them (scans and CAD files: STL, OBJ, PLY, DAE, glTF; open,
// non-manifold, in millimetres, y up): read with assimp, every mesh of the file merged, turned to
// z up, scaled, and reduced to the convex hull (qhull), the solid MuJoCo 2.2 collides anyway;
// exported as the binary STL the composed model loads.
#pragma once

#include <string>

namespace qtree::scene {

// Which axis of the file points up.
enum class UpAxis { kZ, kY, kX };

// A mesh prepared for the composed model.
struct ImportedMesh {
  std::string stl;          // the hull as binary STL: metres, axis at x = y = 0, base z = 0
  double radius = 0.0;      // bounding cylinder about the vertical axis (m)
  double size_x = 0.0;      // bounding box full extents (m)
  double size_y = 0.0;
  double height = 0.0;
  double volume = 0.0;      // of the hull (m^3)
  int vertices = 0;         // distinct positions of the file (welded within a tolerance)
  int triangles = 0;        // of the file
  int hull_vertices = 0;
  int hull_triangles = 0;
  int open_edges = 0;       // of the file's surface: shared by one triangle (a hole)
  int nonmanifold_edges = 0;  // shared by three or more
  // how far the file's down was turned to stand the hull on the face it rests on (deg; 0 when
  // that face already faced straight down, or none did within 20 deg)
  double levelled_deg = 0.0;
};

// Reads a mesh in any format assimp knows, merges its meshes, turns `up` to z, scales it, takes
// its convex hull and stands it on the hull face nearest the file's down that it can rest on.
// Refuses, with a sentence in *error, what cannot mean a solid (fewer than 4 points, a flat
// hull), a size outside 1 cm .. 1 m (with a hint when it looks like millimetres), or more than
// 1 000 000 vertices.
bool ImportMesh(const std::string& path, double scale, UpAxis up, ImportedMesh* mesh, std::string* error);

}  // namespace qtree::scene
