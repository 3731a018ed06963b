// Random cluttered scenes.
#include "scene/scene_generator.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "common/rng.h"
#include "scene/scene_loader.h"

namespace qtree::scene {

namespace {

std::string F(double x) { return Format("%.6g", x); }

std::string Color(const std::array<double, 4>& c) {
  return "[" + F(c[0]) + ", " + F(c[1]) + ", " + F(c[2]) + ", " + F(c[3]) + "]";
}

void WriteObject(std::ostringstream& y, const ObjectSpec& o, const std::string& indent) {
  y << indent << "name: " << o.name << "\n";
  y << indent << "shape: " << ShapeName(o.shape) << "\n";
  if (o.shape == Shape::kBox) {
    y << indent << "size: [" << F(o.box[0]) << ", " << F(o.box[1]) << ", " << F(o.box[2]) << "]\n";
  } else {
    y << indent << "radius: " << F(o.radius) << "\n" << indent << "height: " << F(o.height) << "\n";
  }
  y << indent << "position: [" << F(o.xy[0]) << ", " << F(o.xy[1]) << "]\n";
  if (o.yaw != 0.0) y << indent << "yaw: " << F(o.yaw) << "\n";
  y << indent << "mass: " << F(o.mass) << "\n";
  y << indent << "friction: " << F(o.friction) << "\n";
  y << indent << "color: " << Color(o.rgba) << "\n";
}

}  // namespace

SceneSpec GenerateScene(int n, uint64_t seed) {
  if (n < 1 || n > 16) throw InputError("--obstacles: expected 1 to 16, got " + std::to_string(n));
  Rng rng(seed);
  SceneSpec s;
  s.name = "generated_n" + std::to_string(n) + "_s" + std::to_string(seed);
  s.table.size = {1.1, 1.8};
  s.table.center = {0.45, 0.0};
  s.table.height = 0.7;
  s.robot_xy = {0.0, 0.0};
  s.target.name = "target";
  s.target.is_target = true;
  s.target.radius = 0.03;
  s.target.height = 0.12;
  s.target.rgba = {0.15, 0.75, 0.2, 1.0};
  // everything in the arm's side-grasp band, the clutter around the target's bearing
  auto polar = [](double r, double b) { return std::array<double, 2>{r * std::cos(b), r * std::sin(b)}; };
  s.target.xy = polar(rng.Uniform(0.74, 0.78), rng.Uniform(-0.1, 0.1));
  s.target_place = polar(0.66, -0.64);
  // slots 0.19 m apart on the 0.76 m ring, right side first (where the arm works best); a grid
  // of single moves showed that the inner part of the band never takes a set-down
  for (double b : {0.85, 1.10, 1.35, 1.60}) {
    for (int side : {-1, 1}) s.zone.slots.push_back(polar(0.76, side * b));
  }
  // rejection sampling around the target, checked with the loader's own layout rules
  int placed = 0, tries = 0;
  while (placed < n) {
    if (++tries > 20000) throw InputError("scene generator: could not place the obstacles");
    ObjectSpec o;
    o.name = "O" + std::to_string(placed + 1);
    o.line = 0;
    if (rng.Uniform01() < 0.7) {
      o.shape = Shape::kCylinder;
      o.radius = rng.Uniform(0.025, 0.04);
      o.height = rng.Uniform(0.1, 0.18);
    } else {
      o.shape = Shape::kBox;
      o.box = {rng.Uniform(0.04, 0.07), rng.Uniform(0.04, 0.07), rng.Uniform(0.1, 0.18)};
      o.height = o.box[2];
      o.yaw = rng.Uniform(-0.6, 0.6);
    }
    o.xy = polar(rng.Uniform(kArmMinReach + 0.01, kArmReach - 0.01), rng.Uniform(-0.5, 0.5));
    o.mass = rng.Uniform(0.15, 0.4);
    o.friction = 1.0;
    o.rgba = {rng.Uniform(0.6, 0.9), rng.Uniform(0.1, 0.3), rng.Uniform(0.1, 0.3), 1.0};
    s.obstacles.push_back(o);
    try {
      CheckLayout(s);
      ++placed;
    } catch (const InputError&) {
      s.obstacles.pop_back();
    }
  }
  s.zone.slots.resize(std::min<size_t>(n, s.zone.slots.size()));
  CheckLayout(s);
  return s;
}

std::string SceneToYaml(const SceneSpec& s, const std::string& header_comment) {
  std::ostringstream y;
  std::istringstream header(header_comment);
  for (std::string line; std::getline(header, line);) y << "# " << line << "\n";
  y << "name: " << s.name << "\n";
  y << "table:\n  size: [" << F(s.table.size[0]) << ", " << F(s.table.size[1]) << "]\n"
    << "  center: [" << F(s.table.center[0]) << ", " << F(s.table.center[1]) << "]\n"
    << "  height: " << F(s.table.height) << "\n";
  y << "robot:\n  base: [" << F(s.robot_xy[0]) << ", " << F(s.robot_xy[1]) << "]\n";
  y << "target:\n";
  WriteObject(y, s.target, "  ");
  y << "  place: [" << F(s.target_place[0]) << ", " << F(s.target_place[1]) << "]\n";
  y << "obstacles:\n";
  for (const ObjectSpec& o : s.obstacles) {
    std::ostringstream one;
    WriteObject(one, o, "    ");
    std::string text = one.str();
    text.replace(0, 4, "  - ");
    y << text;
  }
  y << "relocation_zone:\n  slots:\n";
  for (const auto& p : s.zone.slots) y << "    - [" << F(p[0]) << ", " << F(p[1]) << "]\n";
  return y.str();
}

}  // namespace qtree::scene
