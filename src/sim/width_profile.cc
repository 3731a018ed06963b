#include "sim/width_profile.h"

#include <algorithm>
#include <cmath>

namespace qtree::sim {
namespace {

Eigen::Vector3d Vec(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

Eigen::Matrix3d Mat(const mjtNum* m) {
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}

// Points of a geom that bound its cross-sections: a mesh's hull vertices and edges, a
// primitive's corners (a cylinder as a polygon of 32 sides, which holds the circle to 0.5 %).
struct GeomPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::pair<int, int>> edges;  // vertical extents are cut at band planes along these
};

GeomPoints PointsOf(const mjModel* m, const mjData* d, int g) {
  GeomPoints out;
  const Eigen::Matrix3d R = Mat(d->geom_xmat + 9 * g);
  const Eigen::Vector3d c = Vec(d->geom_xpos + 3 * g);
  const mjtNum* size = m->geom_size + 3 * g;
  auto ring = [&](double radius, double half) {
    for (int k = 0; k < 32; ++k) {
      const double a = 2.0 * M_PI * k / 32.0;
      for (double z : {-half, half}) {
        out.points.push_back(c + R * Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z));
      }
      out.edges.push_back({2 * k, 2 * k + 1});
    }
  };
  switch (m->geom_type[g]) {
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      const int first = m->mesh_vertadr[mesh];
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
        const float* p = m->mesh_vert + 3 * (first + i);
        out.points.push_back(c + R * Eigen::Vector3d(p[0], p[1], p[2]));
      }
      for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
        const int* face = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
        for (int k = 0; k < 3; ++k) out.edges.push_back({face[k], face[(k + 1) % 3]});
      }
      break;
    }
    case mjGEOM_CYLINDER: ring(size[0], size[1]); break;
    case mjGEOM_CAPSULE: ring(size[0], size[1] + size[0]); break;
    case mjGEOM_SPHERE: ring(size[0], size[0]); break;
    case mjGEOM_BOX:
      for (int k = 0; k < 4; ++k) {
        const double x = (k & 1) ? size[0] : -size[0], y = (k & 2) ? size[1] : -size[1];
        out.points.push_back(c + R * Eigen::Vector3d(x, y, -size[2]));
        out.points.push_back(c + R * Eigen::Vector3d(x, y, size[2]));
        out.edges.push_back({2 * k, 2 * k + 1});
      }
      break;
    default: break;
  }
  return out;
}

}  // namespace

std::vector<WidthBand> WidthProfile(const World& world, const std::string& body, const Eigen::Vector2d& across,
                                    int bands) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int b = world.BodyId(body);
  std::vector<WidthBand> out;
  if (b < 0 || bands < 1) return out;
  std::vector<GeomPoints> geoms;
  double lo = 1e9, hi = -1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != b || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
    geoms.push_back(PointsOf(m, d, g));
    for (const Eigen::Vector3d& p : geoms.back().points) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  }
  if (geoms.empty() || hi <= lo) return out;
  const double step = (hi - lo) / bands;
  for (int k = 0; k < bands; ++k) {
    WidthBand w;
    w.z0 = lo + k * step;
    w.z1 = k + 1 == bands ? hi : w.z0 + step;
    double a = 1e9, z = -1e9;
    auto take = [&](const Eigen::Vector3d& p) {
      const double s = p.x() * across.x() + p.y() * across.y();
      a = std::min(a, s);
      z = std::max(z, s);
    };
    for (const GeomPoints& g : geoms) {
      for (const Eigen::Vector3d& p : g.points) {
        if (p.z() >= w.z0 && p.z() <= w.z1) take(p);
      }
      for (const auto& [i, j] : g.edges) {
        const Eigen::Vector3d& p = g.points[i];
        const Eigen::Vector3d& q = g.points[j];
        for (double h : {w.z0, w.z1}) {
          if ((p.z() - h) * (q.z() - h) < 0.0) take(p + (q - p) * ((h - p.z()) / (q.z() - p.z())));
        }
      }
    }
    if (z >= a) w.width = z - a, w.lo = a, w.hi = z;
    out.push_back(w);
  }
  return out;
}

}  // namespace qtree::sim
