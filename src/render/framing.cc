#include "render/framing.h"

#include <algorithm>

#include <cmath>
#include <cstring>

namespace qtree::render {
namespace {

using Point = std::array<double, 3>;

// Every body of the arm (base, links, fingers) where the world has them now.
void AddArm(const sim::World& w, std::vector<Point>* points) {
  const mjModel* m = w.model();
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name == nullptr || std::string(name).rfind(w.arm().body_prefix, 0) != 0) continue;
    const mjtNum* x = w.data()->xpos + 3 * b;
    points->push_back({x[0], x[1], x[2]});
  }
}

// A body's centre with its top and foot (objects are at most a few decimetres tall).
void AddBody(const sim::World& w, const std::string& body, std::vector<Point>* points) {
  const int b = w.BodyId(body);
  if (b < 0) return;
  const mjtNum* x = w.data()->xpos + 3 * b;
  points->push_back({x[0], x[1], x[2] + 0.1});
  points->push_back({x[0], x[1], std::max(0.0, x[2] - 0.1)});
}

// Every object (a body with a free joint) where the world has it now.
void AddObjects(const sim::World& w, std::vector<Point>* points) {
  const mjModel* m = w.model();
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_jntnum[b] < 1 || m->jnt_type[m->body_jntadr[b]] != mjJNT_FREE) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name != nullptr) AddBody(w, name, points);
  }
}

// Links are up to a decimetre from their bodies' origins; the caption takes the top left.
constexpr double kMargin = 0.2, kPad = 0.08;

}  // namespace

FreeView Framing::OfScene(const sim::World& w) const {
  std::vector<Point> points;
  AddArm(w, &points);
  AddObjects(w, &points);
  return FrameView(points, azimuth, elevation, fovy, aspect, kMargin, kPad);
}

FreeView Framing::OfMoveFrame(size_t k, size_t index, size_t count, const FreeView& start) const {
  const FreeView& from = k == 0 ? start : moves[k - 1];
  const double ease = std::max<double>(1.0, std::min<double>(30.0, 0.2 * static_cast<double>(count)));
  return BlendViews(from, moves[k], static_cast<double>(index) / ease);
}

Framing FrameMoves(const scene::SceneSpec& s, sim::World& w, const std::vector<motion::MotionRecord>& moves,
                   const std::vector<std::string>& sequence, int width, int height,
                   const std::function<void(size_t, const motion::RecordedFrame*)>& pose) {
  Framing f;
  // the direction: the scene's first camera's, else the composed default's (see the composer)
  Point off = {1.3, -1.1, 1.0};
  if (!s.cameras.empty()) {
    const scene::CameraSpec& c = s.cameras.front();
    off = {c.position[0] - c.lookat[0], c.position[1] - c.lookat[1], c.position[2] - c.lookat[2]};
  }
  const double n = std::max(1e-9, std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]));
  f.azimuth = std::atan2(-off[1], -off[0]) * 180.0 / M_PI;
  f.elevation = std::asin(std::clamp(-off[2] / n, -1.0, 1.0)) * 180.0 / M_PI;
  f.fovy = w.model()->vis.global.fovy;
  f.aspect = static_cast<double>(width) / std::max(1, height);
  for (size_t k = 0; k < moves.size(); ++k) {
    std::vector<Point> points;
    pose(k, nullptr);
    AddArm(w, &points);
    AddObjects(w, &points);  // the clutter the move starts from stays in view
    const size_t stride = std::max<size_t>(1, moves[k].frames.size() / 60);
    for (size_t i = 0; i < moves[k].frames.size(); i += stride) {
      pose(k, &moves[k].frames[i]);
      AddArm(w, &points);
      AddBody(w, sequence[k], &points);
    }
    pose(k + 1, nullptr);
    AddBody(w, sequence[k], &points);
    f.moves.push_back(FrameView(points, f.azimuth, f.elevation, f.fovy, f.aspect, kMargin, kPad));
  }
  return f;
}

}  // namespace qtree::render
