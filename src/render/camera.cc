#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace qtree::render {

namespace {

// The camera's axes for a view: forward, right and up (MuJoCo's free camera).
struct Axes {
  std::array<double, 3> forward, right, up;
};

Axes AxesOf(double azimuth, double elevation) {
  const double a = azimuth * M_PI / 180.0, e = elevation * M_PI / 180.0;
  Axes x;
  x.forward = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  x.up = {-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
  x.right = {x.forward[1] * x.up[2] - x.forward[2] * x.up[1], x.forward[2] * x.up[0] - x.forward[0] * x.up[2],
             x.forward[0] * x.up[1] - x.forward[1] * x.up[0]};
  return x;
}

double Dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

std::array<double, 2> Project(const FreeView& view, const std::array<double, 3>& point, double fovy, double aspect,
                              bool* in_front) {
  const Axes x = AxesOf(view.azimuth, view.elevation);
  const std::array<double, 3> q = {point[0] - view.lookat[0], point[1] - view.lookat[1], point[2] - view.lookat[2]};
  const double depth = view.distance + Dot(q, x.forward);
  if (in_front != nullptr) *in_front = depth > 1e-6;
  const double ty = std::tan(0.5 * fovy * M_PI / 180.0), tx = ty * aspect;
  const double d = std::max(depth, 1e-6);
  return {Dot(q, x.right) / (d * tx), Dot(q, x.up) / (d * ty)};
}

namespace {

// The distance from `c` along -forward at which every point lies inside the picture's
// half-extents tx, ty (tangents of the half fields of view, less the margin).
double FitDistance(const std::vector<std::array<double, 3>>& points, const std::array<double, 3>& c, const Axes& x,
                   double tx, double ty, double pad) {
  double distance = 0.3;
  for (const auto& p : points) {
    const std::array<double, 3> q = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    const double z = Dot(q, x.forward);
    distance = std::max({distance, (std::abs(Dot(q, x.right)) + pad) / tx - z + pad,
                         (std::abs(Dot(q, x.up)) + pad) / ty - z + pad});
  }
  return distance;
}

}  // namespace

FreeView FrameView(const std::vector<std::array<double, 3>>& points, double azimuth, double elevation, double fovy,
                   double aspect, double margin, double pad) {
  FreeView v;
  v.azimuth = azimuth;
  v.elevation = elevation;
  if (points.empty()) return v;
  const Axes x = AxesOf(azimuth, elevation);
  const double half_y = std::tan(0.5 * fovy * M_PI / 180.0), half_x = half_y * aspect;
  const double ty = half_y * (1.0 - margin), tx = half_x * (1.0 - margin);
  std::array<double, 3> c = {0, 0, 0};
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(points.size());
  }
  // centre the points' projected extent, then fit the distance; a few rounds, since the
  // perspective moves the extent as the camera moves
  for (int round = 0; round < 4; ++round) {
    v.lookat = c;
    v.distance = FitDistance(points, c, x, tx, ty, pad);
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const auto& p : points) {
      const std::array<double, 2> s = Project(v, p, fovy, aspect);
      lo_x = std::min(lo_x, s[0]);
      hi_x = std::max(hi_x, s[0]);
      lo_y = std::min(lo_y, s[1]);
      hi_y = std::max(hi_y, s[1]);
    }
    const double mx = 0.5 * (lo_x + hi_x) * half_x * v.distance, my = 0.5 * (lo_y + hi_y) * half_y * v.distance;
    for (int k = 0; k < 3; ++k) c[k] += mx * x.right[k] + my * x.up[k];
  }
  v.lookat = c;
  v.distance = FitDistance(points, c, x, tx, ty, pad);
  return v;
}

FreeView BlendViews(const FreeView& a, const FreeView& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double s = t * t * (3.0 - 2.0 * t);  // smoothstep: still at both ends
  FreeView v;
  for (int k = 0; k < 3; ++k) v.lookat[k] = a.lookat[k] + s * (b.lookat[k] - a.lookat[k]);
  v.distance = a.distance + s * (b.distance - a.distance);
  v.azimuth = a.azimuth + s * (b.azimuth - a.azimuth);
  v.elevation = a.elevation + s * (b.elevation - a.elevation);
  return v;
}

}  // namespace qtree::render
