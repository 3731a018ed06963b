// Random cluttered scenes.
#include "scene/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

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
  } else if (o.shape == Shape::kMesh) {
    y << indent << "mesh: " << o.mesh_file << "\n";
    if (o.mesh_scale != 1.0) y << indent << "scale: " << F(o.mesh_scale) << "\n";
    if (o.mesh_up != 'z') y << indent << "up: " << o.mesh_up << "\n";
    if (o.mesh_bound_is_box) y << indent << "bound: box\n";
  } else {
    y << indent << "radius: " << F(o.radius) << "\n" << indent << "height: " << F(o.height) << "\n";
  }
  y << indent << "position: [" << F(o.xy[0]) << ", " << F(o.xy[1]) << "]\n";
  if (o.yaw != 0.0) y << indent << "yaw: " << F(o.yaw) << "\n";
  y << indent << "mass: " << F(o.mass) << "\n";
  y << indent << "friction: " << F(o.friction) << "\n";
  y << indent << "color: " << Color(o.rgba) << "\n";
}

// A list of objects under `key`, each a map.
void WriteObjectList(std::ostringstream& y, const char* key, const std::vector<ObjectSpec>& objects) {
  y << key << ":\n";
  for (const ObjectSpec& o : objects) {
    std::ostringstream one;
    WriteObject(one, o, "    ");
    std::string text = one.str();
    text.replace(0, 4, "  - ");
    y << text;
  }
}

}  // namespace

namespace {

// The scene's arm by a bundled arm's name ("" and "jaco2": the default, written as nothing).
void SetArm(const std::string& name, SceneSpec* s) {
  if (name.empty() || name == "jaco2") return;
  const std::string file = BundledArmFile(name);
  if (file.empty()) throw InputError("--arm: no bundled arm '" + name + "' (expected " + BundledArmNames() + ")");
  s->arm = LoadArmDescriptionShared(file);
  s->arm_name = name;
}

}  // namespace

SceneSpec GenerateScene(int n, uint64_t seed, const std::string& arm) {
  if (n < 1 || n > 60) throw InputError("--obstacles: expected 1 to 60, got " + std::to_string(n));
  Rng rng(seed);
  SceneSpec s;
  SetArm(arm, &s);
  s.name = "generated_n" + std::to_string(n) + "_s" + std::to_string(seed);
  // up to 16 obstacles around the target's bearing (+-0.5 rad); past that the clutter widens to
  // +-1.4 rad (80 deg) at 60, on a table wide enough for it
  const double spread = n <= 16 ? 0.5 : 0.5 + 0.9 * (n - 16) / 44.0;
  s.table.size = {1.1, n <= 16 ? 1.8 : 2.0};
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
    if (++tries > (n <= 16 ? 20000 : 400000)) throw InputError("scene generator: could not place the obstacles");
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
    o.xy = polar(rng.Uniform(s.Arm().reach_min + 0.01, s.Arm().reach_max - 0.01), rng.Uniform(-spread, spread));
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

namespace {

// A cylinder (7 in 10) or a box of about the target's size at (r, bearing), boxes facing the base.
ObjectSpec DrawObstacle(Rng& rng, double r, double bearing) {
  ObjectSpec o;
  const double height = rng.Uniform(0.12, 0.17);
  if (rng.Uniform01() < 0.7) {
    o.shape = Shape::kCylinder;
    o.radius = rng.Uniform(0.027, 0.033);
  } else {
    o.shape = Shape::kBox;
    const double side = rng.Uniform(0.045, 0.055);
    o.box = {side, side, height};
    o.yaw = bearing;
  }
  o.height = height;
  o.xy = {r * std::cos(bearing), r * std::sin(bearing)};
  o.mass = rng.Uniform(0.15, 0.3);
  o.rgba = {rng.Uniform(0.6, 0.9), rng.Uniform(0.1, 0.3), rng.Uniform(0.1, 0.3), 1.0};
  return o;
}

// The obstacles past the arcs, appended to *placed until it holds n (fewer when they do not
// fit): true when one row at the ring's spacing held them, false when packed rows were needed.
bool PlaceRest(Rng& rng, int n, int chain, double ring, double spacing, double b0, double reach_max,
               std::vector<ObjectSpec>* out) {
  std::vector<ObjectSpec>& placed = *out;
  // the rest behind the left arc, then behind and past the chain's end, never behind the target
  // or its neighbours (there they would close the target's side approaches): one row 0.11 m
  // behind at the ring's spacing while it holds them (within 1.2 rad of the target)
  const size_t arcs = placed.size();
  const double row = std::min(ring + 0.11, reach_max - 0.015);  // inside the band (the Jaco2: always ring + 0.11)
  for (int k = 2; static_cast<int>(placed.size()) < n; ++k) {
    const double along = k * spacing;
    if (along / row > 1.2) break;
    placed.push_back(DrawObstacle(rng, row, b0 + along / row));
    if (static_cast<int>(placed.size()) < n && k > chain + 1) placed.push_back(DrawObstacle(rng, row, b0 - along / row));
  }
  if (static_cast<int>(placed.size()) >= n) return true;
  // more: rows packed closer, the first as above, the second at the back of the arm's reach
  // behind everything but the target and its neighbours, the third in front of the left arc
  // past the target's neighbour (it closes no move the optimum needs and makes the left way
  // longer), all within kMaxRowBearing of the front
  struct Row {
    double radius, spacing;
    int left_from;         // the first step on the left
    double right_below;    // bearings on the right only below this one
  };
  // as far past the chain's end as the row above sits (0.13 rad), so that the end comes free
  const double past_end = b0 - (chain * spacing + 0.015) / ring - 0.13;
  const Row rows[] = {{row, 0.09, 2, past_end},
                      {std::min(ring + 0.205, reach_max - 0.015), 0.078, 2, b0 - 0.01},
                      {ring - 0.115, 0.078, 3, -10.0}};
  placed.resize(arcs);
  for (const Row& r : rows) {
    for (int k = 2; static_cast<int>(placed.size()) < n; ++k) {
      const double left_b = b0 + k * r.spacing / r.radius, right_b = b0 - k * r.spacing / r.radius;
      if (left_b > kMaxRowBearing && right_b < -kMaxRightRowBearing) break;
      if (k >= r.left_from && left_b <= kMaxRowBearing) placed.push_back(DrawObstacle(rng, r.radius, left_b));
      if (static_cast<int>(placed.size()) < n && right_b <= r.right_below && right_b >= -kMaxRightRowBearing) {
        placed.push_back(DrawObstacle(rng, r.radius, right_b));
      }
    }
  }
  return false;
}

// The relocation slots at the sides and behind the arm, past everything in *s (`margin` rad),
// alternating right and left; InputError when fewer than the optimum's level fit.
void AddSlots(int n, int level, double margin, SceneSpec* out) {
  SceneSpec& s = *out;
  auto polar = [](double r, double b) { return std::array<double, 2>{r * std::cos(b), r * std::sin(b)}; };
  // as many as relocations can use (at least the optimum's)
  double lowest = std::atan2(s.target_place[1], s.target_place[0]), highest = std::atan2(s.target.xy[1], s.target.xy[0]);
  for (const ObjectSpec& o : s.obstacles) {
    lowest = std::min(lowest, std::atan2(o.xy[1], o.xy[0]));
    highest = std::max(highest, std::atan2(o.xy[1], o.xy[0]));
  }
  const double right_from = std::max(1.3, margin - lowest), left_from = std::max(1.3, highest + margin);
  const int wanted = std::min(12, std::max(n, std::max(level, 4)));
  for (int i = 0; static_cast<int>(s.zone.slots.size()) < wanted && i < 2 * wanted; ++i) {
    const double b = (i % 2 == 0 ? right_from : left_from) + 0.25 * (i / 2);
    if (b <= M_PI - 0.15) s.zone.slots.push_back(polar(0.74, i % 2 == 0 ? -b : b));
  }
  if (static_cast<int>(s.zone.slots.size()) < std::max(level, 4)) {
    throw InputError("--obstacles: " + std::to_string(n) + " and --level " + std::to_string(level) +
                     " leave no room for the relocation slots");
  }
}

}  // namespace

void CheckChainCounts(int n, int level) {
  if (level < 1 || level > kMaxChainLevel) {
    throw InputError("--level: expected 1 to " + std::to_string(kMaxChainLevel) + ", got " + std::to_string(level));
  }
  if (n < level - 1 || n > kMaxChainObstacles) {
    throw InputError("--obstacles: expected " + std::to_string(std::max(level - 1, 1)) + " to " +
                     std::to_string(kMaxChainObstacles) + " for level " + std::to_string(level) + ", got " +
                     std::to_string(n));
  }
}

SceneSpec GenerateChainScene(int n, int level, uint64_t seed, const std::string& arm) {
  CheckChainCounts(n, level);
  Rng rng(seed);
  SceneSpec s;
  SetArm(arm, &s);
  s.name = "generated_n" + std::to_string(n) + "_l" + std::to_string(level) + "_s" + std::to_string(seed);
  s.table.size = {2.0, 2.0};  // round the arm: slots at the sides and behind
  s.table.center = {0.0, 0.0};
  s.table.height = 0.7;
  s.robot_xy = {0.0, 0.0};
  // the ring: where a grid of single moves showed the arm's side grasps surest (0.70-0.745 m);
  // neighbours 0.102-0.11 m apart block each other's approaches, an arc's end is free
  const double ring = rng.Uniform(0.70, 0.745);
  const double spacing = rng.Uniform(0.102, 0.11);
  // the target's bearing: a long chain (to the right) starts left of the front, so that it ends
  // where the arm still reaches without turning
  const double b0 = rng.Uniform(-0.25, 0.25) + std::max(0, level - 4) * 0.5 * spacing / ring;
  auto polar = [](double r, double b) { return std::array<double, 2>{r * std::cos(b), r * std::sin(b)}; };
  s.target.name = "target";
  s.target.is_target = true;
  s.target.radius = 0.03;
  s.target.height = 0.14;
  s.target.xy = polar(ring, b0);
  s.target.rgba = {0.15, 0.75, 0.2, 1.0};
  const int chain = level - 1;
  const int left = std::min(level, n - chain);
  // the chain to the right (negative bearings: the side the arm's home elbow serves), its end a
  // little apart and inside the ring so that it comes free
  std::vector<ObjectSpec> placed;
  for (int i = 1; i <= chain; ++i) {
    const bool end = i == chain;
    const double along = i * spacing + (end ? 0.015 : 0.0);
    placed.push_back(DrawObstacle(rng, ring - (end ? 0.015 : 0.0), b0 - along / ring));
  }
  for (int i = 1; i <= left; ++i) placed.push_back(DrawObstacle(rng, ring, b0 + i * spacing / ring));
  const bool one_row = PlaceRest(rng, n, chain, ring, spacing, b0, s.Arm().reach_max, &placed);
  if (static_cast<int>(placed.size()) < n) {
    throw InputError("--obstacles: " + std::to_string(n) + " do not fit a level-" + std::to_string(level) +
                     " layout (at most " + std::to_string(placed.size()) + ")");
  }
  // names shuffled, so that the optimum is not read off them; listed by name
  std::vector<int> names(n);
  for (int i = 0; i < n; ++i) names[i] = i + 1;
  for (int i = n - 1; i > 0; --i) std::swap(names[i], names[rng.UniformIndex(i + 1)]);
  s.obstacles.resize(n);
  for (int i = 0; i < n; ++i) {
    placed[i].name = "O" + std::to_string(names[i]);
    s.obstacles[names[i] - 1] = placed[i];
  }
  s.target_place = polar(0.64, b0 - (chain + 1) * spacing / ring);
  AddSlots(n, level, one_row ? 0.3 : 0.2, &s);  // packed rows reach further round: slots closer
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
  if (s.table.friction != 1.0) y << "  friction: " << F(s.table.friction) << "\n";
  y << "robot:\n  base: [" << F(s.robot_xy[0]) << ", " << F(s.robot_xy[1]) << "]\n";
  if (s.robot_yaw != 0.0) y << "  yaw: " << F(s.robot_yaw) << "\n";
  if (!s.arm_name.empty()) y << "  arm: " << s.arm_name << "\n";
  if (!s.arm_description.empty()) y << "  description: " << s.arm_description << "\n";
  y << "target:\n";
  WriteObject(y, s.target, "  ");
  y << "  place: [" << F(s.target_place[0]) << ", " << F(s.target_place[1]) << "]\n";
  WriteObjectList(y, "obstacles", s.obstacles);
  if (!s.fixtures.empty()) WriteObjectList(y, "fixtures", s.fixtures);
  y << "relocation_zone:\n";
  if (s.zone.keep_ways) y << "  placement: keep_ways\n";
  y << "  slots:\n";
  for (const auto& p : s.zone.slots) y << "    - [" << F(p[0]) << ", " << F(p[1]) << "]\n";
  if (!s.cameras.empty()) {
    y << "cameras:\n";
    for (const CameraSpec& c : s.cameras) {
      y << "  - name: " << c.name << "\n    position: [" << F(c.position[0]) << ", " << F(c.position[1]) << ", "
        << F(c.position[2]) << "]\n    lookat: [" << F(c.lookat[0]) << ", " << F(c.lookat[1]) << ", " << F(c.lookat[2])
        << "]\n    fovy: " << F(c.fovy) << "\n";
    }
  }
  // the physics and render options that differ from the defaults
  const PhysicsSpec d;
  std::ostringstream physics;
  if (s.physics.timestep != d.timestep) physics << "  timestep: " << F(s.physics.timestep) << "\n";
  if (s.physics.integrator != d.integrator) physics << "  integrator: " << s.physics.integrator << "\n";
  if (s.physics.impratio != d.impratio) physics << "  impratio: " << F(s.physics.impratio) << "\n";
  if (s.physics.noslip_iterations != d.noslip_iterations) {
    physics << "  noslip_iterations: " << s.physics.noslip_iterations << "\n";
  }
  if (s.physics.gravity != d.gravity) physics << "  gravity: " << F(s.physics.gravity) << "\n";
  if (s.physics.weld_grasp) physics << "  grasp: weld\n";
  if (s.physics.contact_time_scale != d.contact_time_scale) {
    physics << "  contact_time_scale: " << Format("%.17g", s.physics.contact_time_scale) << "\n";
  }
  if (!physics.str().empty()) y << "physics:\n" << physics.str();
  const SceneSpec defaults;
  if (s.uncertainty.given) {
    const UncertaintySpec& u = s.uncertainty;
    y << "uncertainty:\n  friction: [" << F(u.friction[0]) << ", " << F(u.friction[1]) << "]\n  mass: [" << F(u.mass[0])
      << ", " << F(u.mass[1]) << "]\n  position_mm: " << F(u.position * 1e3) << "\n  yaw_deg: " << F(u.yaw * 180.0 / M_PI)
      << "\n  table_height_mm: " << F(u.table_height * 1e3) << "\n  contact: " << F(u.contact) << "\n";
  }
  if (s.render_width != defaults.render_width || s.render_height != defaults.render_height) {
    y << "render:\n  width: " << s.render_width << "\n  height: " << s.render_height << "\n";
  }
  return y.str();
}

SceneSpec WithMeshes(const SceneSpec& layout, const std::string& assets, uint64_t seed) {
  // the household set's upright ones that stand where a drawn cylinder stood (3.2-3.3 cm radius)
  static const char* kMeshes[] = {"can.obj", "scan_can.stl", "bottle.obj"};
  Rng rng(seed ^ 0x6d657368ULL);
  SceneSpec s = layout;
  bool changed = false;
  for (ObjectSpec& o : s.obstacles) {
    if (o.shape != Shape::kCylinder || rng.Uniform01() >= 0.5) continue;
    o.shape = Shape::kMesh;
    o.mesh_file = assets + "/" + kMeshes[rng.UniformIndex(3)];
    o.mesh_scale = 1.0;
    changed = true;
  }
  if (!changed) return layout;
  // the loader imports the meshes and checks the layout again (a mesh a little wider than the
  // cylinder it replaces may stand too close to a neighbour: then the layout stays as drawn)
  try {
    return LoadSceneText(SceneToYaml(s, ""), s.name + ".yaml", assets);
  } catch (const InputError&) {
    return layout;
  }
}

}  // namespace qtree::scene

