// Mesh import: assimp reads, qhull takes the hull.
#include "scene/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

#include "common/format.h"

namespace qtree::scene {

namespace {

constexpr size_t kMaxVertices = 1000000;
constexpr double kMinExtent = 0.01;
constexpr double kMaxExtent = 1.0;
constexpr double kMinVolume = 1e-7;  // m^3: a 4.6 mm cube

using Point = std::array<double, 3>;

// Every vertex of every mesh of the file (placed by the file's node transforms), z up, scaled;
// and the triangles by index.
struct Soup {
  std::vector<Point> points;
  std::vector<std::array<uint32_t, 3>> triangles;
};

Point Up(const aiVector3D& v, UpAxis up, double scale) {
  // a cyclic permutation of the axes (a rotation): the file's up axis becomes z
  switch (up) {
    case UpAxis::kY: return {scale * v.z, scale * v.x, scale * v.y};
    case UpAxis::kX: return {scale * v.y, scale * v.z, scale * v.x};
    case UpAxis::kZ: break;
  }
  return {scale * v.x, scale * v.y, scale * v.z};
}

Soup Merge(const aiScene* ai, UpAxis up, double scale) {
  Soup s;
  for (unsigned k = 0; k < ai->mNumMeshes; ++k) {
    const aiMesh* m = ai->mMeshes[k];
    const uint32_t base = static_cast<uint32_t>(s.points.size());
    for (unsigned i = 0; i < m->mNumVertices; ++i) s.points.push_back(Up(m->mVertices[i], up, scale));
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices == 3) {
        s.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      }
    }
  }
  return s;
}

// Welds the positions closer than `tolerance` (a grid of that pitch) and counts the surface's
// open and non-manifold edges on the welded triangles.
void WeldAndCount(const Soup& s, double tolerance, ImportedMesh* mesh) {
  std::map<std::array<int64_t, 3>, uint32_t> cell;
  std::vector<uint32_t> id(s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i) {
    const std::array<int64_t, 3> key = {std::llround(s.points[i][0] / tolerance), std::llround(s.points[i][1] / tolerance),
                                        std::llround(s.points[i][2] / tolerance)};
    id[i] = cell.emplace(key, static_cast<uint32_t>(cell.size())).first->second;
  }
  std::unordered_map<uint64_t, int> edges;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) {
      uint64_t a = id[t[k]], b = id[t[(k + 1) % 3]];
      if (a == b) continue;  // a degenerate triangle's collapsed edge
      if (a > b) std::swap(a, b);
      ++edges[(a << 32) | b];
    }
  }
  mesh->vertices = static_cast<int>(cell.size());
  mesh->triangles = static_cast<int>(s.triangles.size());
  for (const auto& [edge, count] : edges) {
    if (count == 1) ++mesh->open_edges;
    if (count > 2) ++mesh->nonmanifold_edges;
  }
}

// The convex hull's triangles, wound counter-clockwise seen from outside; "" or why not.
std::string Hull(const std::vector<Point>& points, std::vector<std::array<Point, 3>>* triangles, double* volume) {
  if (points.size() < 4) return "has " + std::to_string(points.size()) + " points; a solid needs at least 4";
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Point& p : points) coords.insert(coords.end(), p.begin(), p.end());
  qhT qh_qh;
  qhT* qh = &qh_qh;
  FILE* quiet = std::fopen("/dev/null", "w");
  qh_zero(qh, quiet);
  char options[] = "qhull Qt";
  const int failed = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, quiet);
  std::string problem;
  if (failed != 0) {
    problem = "spans no solid: its points lie on one plane or line (a flat or degenerate mesh)";
  } else {
    facetT* facet;
    FORALLfacets {
      std::array<Point, 3> t;
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[k] = points[static_cast<size_t>(qh_pointid(qh, vertex->point))];
        ++k;
      }
      if (k != 3) continue;
      // orient by the facet's outward normal
      const Point u = {t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]};
      const Point v = {t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]};
      const Point n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      if (n[0] * facet->normal[0] + n[1] * facet->normal[1] + n[2] * facet->normal[2] < 0.0) std::swap(t[1], t[2]);
      triangles->push_back(t);
    }
    qh_getarea(qh, qh->facet_list);
    *volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(quiet);
  return problem;
}

// The angle (rad) and the turn that bring the hull's resting face nearest the file's down
// straight down: of the hull's faces within kMaxLevel of the down, those the hull can stand on
// (the centroid straight above the face, along its normal), the nearest. A scan whose bottom is
// a little off its file's axes then stands as it will rest; none within reach: no turn.
constexpr double kMaxLevel = 20.0 * M_PI / 180.0;

struct Levelling {
  double angle = 0.0;
  Point axis = {0.0, 0.0, 1.0};  // unit, horizontal
};

Point Sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point Cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Levelling RestingFace(const std::vector<std::array<Point, 3>>& hull) {
  Levelling best;
  if (hull.empty()) return best;
  // the solid's centroid: the tetrahedra from one corner to each outward-wound triangle
  const Point o = hull.front()[0];
  double volume = 0.0;
  Point centroid = {0.0, 0.0, 0.0};
  for (const auto& t : hull) {
    const double v = Dot(Sub(t[0], o), Cross(Sub(t[1], o), Sub(t[2], o))) / 6.0;
    volume += v;
    for (int k = 0; k < 3; ++k) centroid[k] += v * (o[k] + t[0][k] + t[1][k] + t[2][k]) / 4.0;
  }
  if (!(volume > 0.0)) return best;
  for (double& c : centroid) c /= volume;
  double nearest = kMaxLevel;
  for (const auto& t : hull) {
    Point n = Cross(Sub(t[1], t[0]), Sub(t[2], t[0]));
    const double area2 = std::sqrt(Dot(n, n));
    if (!(area2 > 0.0)) continue;
    for (double& c : n) c /= area2;
    const double angle = std::acos(std::clamp(-n[2], -1.0, 1.0));
    if (angle > nearest) continue;
    // the centroid projected on the face's plane lies inside it (barycentric, with a margin of
    // a millionth of its area for the edges two triangles of one face share)
    const double h = Dot(Sub(centroid, t[0]), n);
    const Point p = {centroid[0] - h * n[0], centroid[1] - h * n[1], centroid[2] - h * n[2]};
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      inside = Dot(Cross(Sub(t[(k + 1) % 3], t[k]), Sub(p, t[k])), n) >= -1e-6 * area2;
    }
    if (!inside) continue;
    nearest = angle;
    // the turn taking n to -z: about n x (-z), horizontal (none when n already is -z)
    const double s = std::hypot(n[0], n[1]);
    best.angle = s > 1e-12 ? angle : 0.0;
    if (s > 1e-12) best.axis = {-n[1] / s, n[0] / s, 0.0};
  }
  return best;
}

// p turned by `angle` about the unit `axis` (Rodrigues).
Point Turned(const Point& p, const Point& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const Point kxp = Cross(axis, p);
  const double kdp = Dot(axis, p);
  Point out;
  for (int k = 0; k < 3; ++k) out[k] = p[k] * c + kxp[k] * s + axis[k] * kdp * (1.0 - c);
  return out;
}

// The corners of the points' bounding box.
void Extents(const std::vector<Point>& points, Point* lo, Point* hi) {
  *lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  *hi = {-(*lo)[0], -(*lo)[1], -(*lo)[2]};
  for (const Point& p : points) {
    for (int k = 0; k < 3; ++k) (*lo)[k] = std::min((*lo)[k], p[k]), (*hi)[k] = std::max((*hi)[k], p[k]);
  }
}

// Moves the points so that the axis stands at their box's xy centre and the base at z = 0;
// *radius gets their largest distance from the axis.
void Centre(std::vector<Point>* points, const Point& lo, const Point& hi, double* radius) {
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  *radius = 0.0;
  for (Point& p : *points) {
    p = {p[0] - cx, p[1] - cy, p[2] - lo[2]};
    *radius = std::max(*radius, std::hypot(p[0], p[1]));
  }
}

// A size in words with a hint at the usual unit mistakes.
std::string SizeProblem(double largest, double smallest) {
  if (largest > kMaxExtent) {
    if (largest * 1e-3 <= kMaxExtent && smallest * 1e-3 >= kMinExtent * 0.5) {
      return Format("is %.4g m across: looks like millimetres: scale: 0.001?", largest);
    }
    if (largest * 1e-2 <= kMaxExtent && smallest * 1e-2 >= kMinExtent * 0.5) {
      return Format("is %.4g m across: looks like centimetres: scale: 0.01?", largest);
    }
    return Format("is %.4g m across; expected at most 1 m (check 'scale')", largest);
  }
  return Format("is %.4g m along its thinnest axis; expected at least 1 cm (check 'scale')", smallest);
}

void PutFloat(std::string* out, double x) {
  const float f = static_cast<float>(x);
  char b[4];
  std::memcpy(b, &f, 4);
  out->append(b, 4);
}

// Binary STL: an 80-byte header, the count, then per triangle its normal and three vertices.
std::string Stl(const std::vector<std::array<Point, 3>>& triangles) {
  std::string out(80, '\0');
  const char header[] = "qtree convex hull";
  std::memcpy(&out[0], header, sizeof header - 1);
  const uint32_t n = static_cast<uint32_t>(triangles.size());
  char count[4];
  std::memcpy(count, &n, 4);
  out.append(count, 4);
  for (const auto& t : triangles) {
    const Point u = {t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]};
    const Point v = {t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]};
    Point nrm = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::hypot(nrm[0], nrm[1], nrm[2]);
    for (double& c : nrm) c = len > 0.0 ? c / len : 0.0;
    for (double c : nrm) PutFloat(&out, c);
    for (const Point& p : t) {
      for (double c : p) PutFloat(&out, c);
    }
    out.append(2, '\0');
  }
  return out;
}

}  // namespace

bool ImportMesh(const std::string& path, double scale, UpAxis up, ImportedMesh* mesh, std::string* error) {
  Assimp::Importer importer;
  // materials, textures, normals and colours are ignored: only positions and faces are read
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_MATERIALS | aiComponent_TEXTURES);
  const aiScene* ai = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                                  aiProcess_RemoveComponent);
  if (ai == nullptr || ai->mNumMeshes == 0) {
    *error = "cannot read mesh '" + path + "': " + (ai == nullptr ? importer.GetErrorString() : "it holds no mesh");
    return false;
  }
  size_t count = 0;
  for (unsigned k = 0; k < ai->mNumMeshes; ++k) count += ai->mMeshes[k]->mNumVertices;
  if (count > kMaxVertices) {
    *error = "mesh '" + path + "' has " + std::to_string(count) + " vertices; expected at most 1000000";
    return false;
  }
  Soup soup = Merge(ai, up, scale);
  // a coordinate that is not a number passes every comparison below and breaks qhull
  for (size_t i = 0; i < soup.points.size(); ++i) {
    const Point& p = soup.points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      *error = "mesh '" + path + "': vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number";
      return false;
    }
  }
  // the extents first: a unit mistake is the likeliest problem, and its hint the most useful
  if (soup.points.empty()) {
    *error = "mesh '" + path + "' has no vertices";
    return false;
  }
  Point lo, hi;
  Extents(soup.points, &lo, &hi);
  const Point size = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  const double largest = std::max({size[0], size[1], size[2]}), smallest = std::min({size[0], size[1], size[2]});
  if (soup.points.size() >= 4 && (largest > kMaxExtent || (smallest < kMinExtent && smallest > 1e-9 * largest))) {
    *error = "mesh '" + path + "' " + SizeProblem(largest, smallest);
    return false;
  }
  Centre(&soup.points, lo, hi, &mesh->radius);
  WeldAndCount(soup, std::max(1e-9, 1e-6 * largest), mesh);
  std::vector<std::array<Point, 3>> hull;
  if (const std::string problem = Hull(soup.points, &hull, &mesh->volume); !problem.empty()) {
    *error = "mesh '" + path + "' " + problem;
    return false;
  }
  if (!(mesh->volume >= kMinVolume)) {
    *error = Format("mesh '%s' encloses %.3g m^3 (its hull); expected a solid of at least %.3g m^3", path.c_str(),
                    mesh->volume, kMinVolume);
    return false;
  }
  // stood on the hull face it rests on (a scan a little off its file's axes), then centred again
  if (const Levelling level = RestingFace(hull); level.angle > 1e-9) {
    for (Point& p : soup.points) p = Turned(p, level.axis, level.angle);
    mesh->levelled_deg = level.angle * 180.0 / M_PI;
    Extents(soup.points, &lo, &hi);
    Centre(&soup.points, lo, hi, &mesh->radius);
    hull.clear();
    if (const std::string problem = Hull(soup.points, &hull, &mesh->volume); !problem.empty()) {
      *error = "mesh '" + path + "' " + problem;
      return false;
    }
  }
  mesh->stl = Stl(hull);
  mesh->size_x = hi[0] - lo[0];
  mesh->size_y = hi[1] - lo[1];
  mesh->height = hi[2] - lo[2];
  mesh->hull_triangles = static_cast<int>(hull.size());
  std::map<Point, int> corners;
  for (const auto& t : hull) {
    for (const Point& p : t) corners.emplace(p, 0);
  }
  mesh->hull_vertices = static_cast<int>(corners.size());
  return true;
}

}  // namespace qtree::scene
