// Loading and checking YAML scenes.
#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include "common/files.h"
#include "common/format.h"
#include "common/yaml_reader.h"
#include "scene/mesh_import.h"

namespace qtree::scene {

namespace {

namespace fs = std::filesystem;

// Names that the composed model uses itself.
bool IsReservedName(const std::string& name) {
  static const char* kPrefixes[] = {"j2s7s300", "finger", "joint_", "act_", "table", "floor",
                                    "slot_", "world"};
  for (const char* p : kPrefixes) {
    if (name.rfind(p, 0) == 0) return true;
  }
  return false;
}

std::array<double, 4> ReadColor(MapReader& r, std::array<double, 4> fallback) {
  std::vector<double> c = r.Numbers("color", {fallback[0], fallback[1], fallback[2], fallback[3]},
                                    true);
  for (double x : c) {
    if (x < 0.0 || x > 1.0) {
      r.Problem("color", "expected 4 numbers in [0, 1] (r g b a)");
      return fallback;
    }
  }
  return {c[0], c[1], c[2], c[3]};
}

void Positive(MapReader& r, const std::string& key, double value) {
  if (r.Has(key) && !(value > 0.0)) r.Problem(key, "expected a positive number");
}

void InRange(MapReader& r, const std::string& key, double value, double lo, double hi) {
  if (r.Has(key) && !(value >= lo && value <= hi)) {
    r.Problem(key, Format("expected a value in [%g, %g], got %g", lo, hi, value));
  }
}

// The largest mesh file read (bytes).
constexpr uintmax_t kMaxMeshBytes = 64ull << 20;
// The most obstacles, relocation slots and cameras a scene may have: a table in the arm's
// reach holds far fewer, and every count bounds the work before MuJoCo sees the model.
constexpr size_t kMaxObstacles = 60;
constexpr size_t kMaxSlots = 400;
constexpr size_t kMaxCameras = 16;

// A mesh object's file, scale and bound: imported (closed, outward, sized) into `o`.
void ReadMesh(MapReader& r, const fs::path& scene_dir, ObjectSpec* o_ptr) {
  ObjectSpec& o = *o_ptr;
  o.shape = Shape::kMesh;
  const std::string file = r.String("mesh", "");
  o.mesh_scale = r.Number("scale", 1.0, true);
  Positive(r, "scale", o.mesh_scale);
  if (o.mesh_scale > 0.0) InRange(r, "scale", o.mesh_scale, 1e-4, 1e4);
  const std::string up = r.String("up", "z", true);
  if (up != "z" && up != "y" && up != "x") r.Problem("up", "expected z, y or x (the file's up axis)");
  const UpAxis up_axis = up == "y" ? UpAxis::kY : up == "x" ? UpAxis::kX : UpAxis::kZ;
  o.mesh_up = up_axis == UpAxis::kY ? 'y' : up_axis == UpAxis::kX ? 'x' : 'z';
  const std::string bound = r.String("bound", "cylinder", true);
  if (bound != "cylinder" && bound != "box") r.Problem("bound", "expected cylinder or box");
  o.mesh_bound_is_box = bound == "box";
  if (!file.empty() && o.mesh_scale > 0.0) {
    fs::path p = fs::path(file).is_absolute() ? fs::path(file) : scene_dir / file;
    o.mesh_file = fs::absolute(p).lexically_normal().string();
    ImportedMesh mesh;
    std::string error;
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);  // follows links; a loop is an error here
    if (ec || !fs::exists(st)) {
      r.Problem("mesh", "file not found: " + p.string().substr(0, 200));
    } else if (!fs::is_regular_file(st)) {
      r.Problem("mesh", "expected a regular file (not a folder, FIFO or device): " + p.string().substr(0, 200));
    } else if (fs::file_size(p, ec) > kMaxMeshBytes || ec) {
      r.Problem("mesh", "expected a mesh file of at most 64 MB: " + p.string().substr(0, 200));
    } else if (!ImportMesh(p.string(), o.mesh_scale, up_axis, &mesh, &error)) {
      r.Problem("mesh", error);
    } else {
      o.mesh_stl = std::move(mesh.stl);
      o.radius = mesh.radius;
      o.box = {mesh.size_x, mesh.size_y, mesh.height};
      o.height = mesh.height;
      o.mesh_levelled_deg = mesh.levelled_deg;
    }
  }
}

// What an object is in the scene.
enum class Role { kTarget, kObstacle, kFixture };

// Reads one object from its map.
ObjectSpec ReadObject(const YAML::Node& node, const std::string& what, Role role,
                      const fs::path& scene_dir, ProblemList* problems) {
  const bool is_target = role == Role::kTarget;
  ObjectSpec o;
  o.is_target = is_target;
  o.is_fixture = role == Role::kFixture;
  o.line = node.Mark().line + 1;
  MapReader r(node, what, problems);
  if (!r.ok()) return o;
  o.name = r.String("name", is_target ? "target" : "");
  if (!o.name.empty() && !IsValidName(o.name)) {
    r.Problem("name", std::string("expected ") + kNameRule);
  } else if (IsReservedName(o.name)) {
    r.Problem("name", "'" + o.name + "' is reserved for the model's own parts");
  }
  const std::string shape = r.String("shape", "cylinder");
  if (shape == "cylinder") {
    o.shape = Shape::kCylinder;
    o.radius = r.Number("radius", 0.03);
    o.height = r.Number("height", 0.12);
    Positive(r, "radius", o.radius);
    Positive(r, "height", o.height);
    // sizes a hand can take and MuJoCo simulates stably (a huge or tiny one diverges or never
    // compiles)
    if (o.radius > 0.0) InRange(r, "radius", o.radius, 0.005, 0.3);
    if (o.height > 0.0) InRange(r, "height", o.height, 0.01, 1.0);
  } else if (shape == "box") {
    o.shape = Shape::kBox;
    std::vector<double> s = r.Numbers("size", 3);
    for (double x : s) {
      if (!(x >= 0.01 && x <= 1.0)) {
        r.Problem("size", "expected 3 positive sizes of 0.01 to 1 m (x y z, full extents)");
        break;
      }
    }
    o.box = {s[0], s[1], s[2]};
    o.height = s[2];
  } else if (shape == "mesh") {
    ReadMesh(r, scene_dir, &o);
  } else if (r.Has("shape")) {
    r.Problem("shape", "expected cylinder, box or mesh, got '" + shape + "'");
  }
  std::vector<double> xy = r.Numbers("position", 2);
  o.xy = {xy[0], xy[1]};
  o.yaw = r.Number("yaw", 0.0, true);
  // a fixture's default: a heavy thing, as it should stand still when brushed
  o.mass = r.Number("mass", o.is_fixture ? 2.0 : 0.2, true);
  Positive(r, "mass", o.mass);
  InRange(r, "mass", o.mass, 0.001, 5.0);
  o.friction = r.Number("friction", 1.0, true);
  InRange(r, "friction", o.friction, 0.05, 3.0);
  o.rgba = ReadColor(r, is_target ? std::array<double, 4>{0.15, 0.75, 0.2, 1.0}
                     : o.is_fixture ? std::array<double, 4>{0.55, 0.42, 0.3, 1.0}
                                    : std::array<double, 4>{0.8, 0.15, 0.15, 1.0});
  if (!is_target) r.Finish();
  return o;
}

// --- 2D footprints ---------------------------------------------------------------------------

struct Footprint {
  bool is_box = false;
  double cx = 0, cy = 0;     // centre
  double radius = 0;         // circle
  double hx = 0, hy = 0;     // box half extents
  double yaw = 0;
};

Footprint FootprintOf(const ObjectSpec& o, double x, double y) {
  Footprint f;
  f.cx = x;
  f.cy = y;
  f.yaw = o.yaw;
  f.is_box = o.shape == Shape::kBox || (o.shape == Shape::kMesh && o.mesh_bound_is_box);
  if (f.is_box) {
    f.hx = 0.5 * o.box[0];
    f.hy = 0.5 * o.box[1];
  } else {
    f.radius = o.radius;
  }
  return f;
}

Footprint Circle(double x, double y, double r) {
  Footprint f;
  f.cx = x;
  f.cy = y;
  f.radius = r;
  return f;
}

// Signed distance from a point to a box footprint (negative inside).
double PointBoxDistance(const Footprint& b, double px, double py) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double dx = px - b.cx, dy = py - b.cy;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double qx = std::abs(lx) - b.hx, qy = std::abs(ly) - b.hy;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

std::array<std::array<double, 2>, 4> Corners(const Footprint& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  std::array<std::array<double, 2>, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const double lx = sx[i] * b.hx, ly = sy[i] * b.hy;
    out[i] = {b.cx + c * lx - s * ly, b.cy + s * lx + c * ly};
  }
  return out;
}

// Gap between two footprints (negative when they overlap; approximate inside).
double Gap(const Footprint& a, const Footprint& b) {
  if (!a.is_box && !b.is_box) return std::hypot(a.cx - b.cx, a.cy - b.cy) - a.radius - b.radius;
  if (a.is_box && !b.is_box) return PointBoxDistance(a, b.cx, b.cy) - b.radius;
  if (!a.is_box && b.is_box) return PointBoxDistance(b, a.cx, a.cy) - a.radius;
  // two boxes: separating axes first (a cross-shaped overlap has no corner inside)
  for (const Footprint* f : {&a, &b}) {
    const double c = std::cos(f->yaw), sn = std::sin(f->yaw);
    for (const std::array<double, 2>& axis : {std::array<double, 2>{c, sn}, {-sn, c}}) {
      double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
      int k = 0;
      for (const Footprint* g : {&a, &b}) {
        for (const auto& p : Corners(*g)) {
          const double d = p[0] * axis[0] + p[1] * axis[1];
          lo[k] = std::min(lo[k], d);
          hi[k] = std::max(hi[k], d);
        }
        ++k;
      }
      if (hi[0] < lo[1] || hi[1] < lo[0]) {
        // separated: the gap is a corner-to-edge distance
        double gap = std::numeric_limits<double>::max();
        for (const auto& p : Corners(a)) gap = std::min(gap, PointBoxDistance(b, p[0], p[1]));
        for (const auto& p : Corners(b)) gap = std::min(gap, PointBoxDistance(a, p[0], p[1]));
        return gap;
      }
    }
  }
  return -std::min({a.hx, a.hy, b.hx, b.hy});  // overlapping
}

// Whether a footprint lies inside the table top with a margin.
bool OnTable(const TableSpec& t, const Footprint& f, double margin) {
  const double x0 = t.center[0] - 0.5 * t.size[0] + margin, x1 = t.center[0] + 0.5 * t.size[0] - margin;
  const double y0 = t.center[1] - 0.5 * t.size[1] + margin, y1 = t.center[1] + 0.5 * t.size[1] - margin;
  if (!f.is_box) {
    return f.cx - f.radius >= x0 && f.cx + f.radius <= x1 && f.cy - f.radius >= y0 &&
           f.cy + f.radius <= y1;
  }
  for (const auto& p : Corners(f)) {
    if (p[0] < x0 || p[0] > x1 || p[1] < y0 || p[1] > y1) return false;
  }
  return true;
}

std::string Fmt(double x) { return Format("%.3f", x); }

// Where the layout checks record a problem: the 1-based line, the message.
using AddProblem = std::function<void(int, const std::string&)>;

// Each object on the table, in the arm's side-grasp band (its description's, within what qtree
// arm check measures; a fixture anywhere), clear of the base and of the others; returns the
// largest obstacle's footprint radius.
double CheckObjects(const SceneSpec& s, const Footprint& base, const AddProblem& add) {
  const std::vector<const ObjectSpec*> objects = s.Objects();
  const double reach_lo = s.Arm().reach_min, reach_hi = s.Arm().reach_max;
  double largest_obstacle = 0.0;
  for (const ObjectSpec* o : objects) {
    if (!o->is_target && !o->is_fixture) largest_obstacle = std::max(largest_obstacle, o->FootprintRadius());
    const Footprint f = FootprintOf(*o, o->xy[0], o->xy[1]);
    if (!OnTable(s.table, f, 0.0)) add(o->line, "object '" + o->name + "' is off the table top");
    const double reach = std::hypot(o->xy[0] - s.robot_xy[0], o->xy[1] - s.robot_xy[1]);
    // a fixture is never grasped: it may stand anywhere on the table
    if (!o->is_fixture && (reach > reach_hi || reach < reach_lo)) {
      add(o->line, "object '" + o->name + "' is " + Fmt(reach) +
                       " m from the arm base; expected " + Fmt(reach_lo) + " to " +
                       Fmt(reach_hi) + " m (the arm's side-grasp reach)");
    }
    if (Gap(f, base) < kMinGap) add(o->line, "object '" + o->name + "' overlaps the arm base");
  }
  for (size_t i = 0; i < objects.size(); ++i) {
    for (size_t j = i + 1; j < objects.size(); ++j) {
      const ObjectSpec &a = *objects[i], &b = *objects[j];
      const double gap = Gap(FootprintOf(a, a.xy[0], a.xy[1]), FootprintOf(b, b.xy[0], b.xy[1]));
      if (gap < kMinGap) {
        add(b.line, "objects '" + a.name + "' and '" + b.name + "' overlap (gap " + Fmt(gap) +
                        " m, expected at least " + Fmt(kMinGap) + " m)");
      }
    }
  }

  return largest_obstacle;
}

// Each relocation slot on the table, in reach, holding the largest obstacle clear of every object
// and slot; returns the slots' footprints.
std::vector<Footprint> CheckSlots(const SceneSpec& s, double largest_obstacle, const AddProblem& add) {
  const std::vector<const ObjectSpec*> objects = s.Objects();
  const double reach_lo = s.Arm().reach_min, reach_hi = s.Arm().reach_max;
  // relocation slots: each must hold the largest obstacle clear of everything else
  // (a zone may hold fewer objects than the scene has: a move with no free slot left is refused)
  if (s.zone.slots.empty() && !s.obstacles.empty()) {
    add(s.zone.line, "relocation_zone has no slots; expected at least one");
  }
  std::vector<Footprint> slot_prints;
  for (size_t k = 0; k < s.zone.slots.size(); ++k) {
    const auto& p = s.zone.slots[k];
    Footprint f = Circle(p[0], p[1], largest_obstacle);
    const std::string what = "relocation slot " + std::to_string(k + 1);
    const int sl = k < s.zone.slot_lines.size() ? s.zone.slot_lines[k] : s.zone.line;
    if (!OnTable(s.table, f, 0.0)) add(sl, what + " is off the table top");
    const double reach = std::hypot(p[0] - s.robot_xy[0], p[1] - s.robot_xy[1]);
    if (reach > reach_hi || reach < reach_lo) add(sl, what + " is out of the arm's reach");
    for (const ObjectSpec* o : objects) {
      if (Gap(f, FootprintOf(*o, o->xy[0], o->xy[1])) < kMinGap) {
        add(sl, what + " overlaps object '" + o->name + "'");
      }
    }
    for (size_t m = 0; m < slot_prints.size(); ++m) {
      if (Gap(f, slot_prints[m]) < kMinGap) {
        add(sl, what + " overlaps relocation slot " + std::to_string(m + 1));
      }
    }
    slot_prints.push_back(f);
  }

  return slot_prints;
}

// The target's final place: on the table, in reach, clear of the objects, the slots and the base.
void CheckTargetPlace(const SceneSpec& s, const Footprint& base, const std::vector<Footprint>& slot_prints,
                      const AddProblem& add) {
  const std::vector<const ObjectSpec*> objects = s.Objects();
  const double reach_lo = s.Arm().reach_min, reach_hi = s.Arm().reach_max;
  // the final place of the target: on the table, in reach, clear of obstacles and slots
  const Footprint place = FootprintOf(s.target, s.target_place[0], s.target_place[1]);
  const int tl = s.target_place_line > 0 ? s.target_place_line : s.target.line;
  if (!OnTable(s.table, place, 0.0)) add(tl, "target place p_t,f is off the table top");
  const double reach =
      std::hypot(s.target_place[0] - s.robot_xy[0], s.target_place[1] - s.robot_xy[1]);
  if (reach > reach_hi || reach < reach_lo) add(tl, "target place p_t,f is out of reach");
  for (const ObjectSpec* o : objects) {
    if (!o->is_target && Gap(place, FootprintOf(*o, o->xy[0], o->xy[1])) < kMinGap) {
      add(tl, std::string("target place p_t,f collides with ") + (o->is_fixture ? "fixture" : "obstacle") +
                  " '" + o->name + "'");
    }
  }
  for (size_t k = 0; k < slot_prints.size(); ++k) {
    if (Gap(place, slot_prints[k]) < kMinGap) {
      add(tl, "target place p_t,f collides with relocation slot " + std::to_string(k + 1));
    }
  }
  if (Gap(place, base) < kMinGap) add(tl, "target place p_t,f collides with the arm base");
}

}  // namespace

void CheckLayout(const SceneSpec& s) {
  ProblemList problems(s.source_file);
  const AddProblem add = [&](int line, const std::string& msg) { problems.Add(line - 1, -1, msg); };
  const Footprint base = Circle(s.robot_xy[0], s.robot_xy[1], kBaseRadius);
  if (!OnTable(s.table, base, 0.0)) add(0, "robot base is not on the table top");
  const double largest_obstacle = CheckObjects(s, base, add);
  const std::vector<Footprint> slot_prints = CheckSlots(s, largest_obstacle, add);
  CheckTargetPlace(s, base, slot_prints, add);
  problems.ThrowIfAny();
}

// The table.
void ReadTable(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("table", true); n.IsDefined()) {
    MapReader t(n, "table", problems);
    std::vector<double> size = t.Numbers("size", 2);
    if (t.Has("size") && !(size[0] > 0.2 && size[1] > 0.2 && size[0] < 5 && size[1] < 5)) {
      t.Problem("size", "expected two sizes between 0.2 and 5 m");
    }
    s->table.size = {size[0], size[1]};
    std::vector<double> c = t.Numbers("center", {0.5, 0.0}, true);
    s->table.center = {c[0], c[1]};
    s->table.height = t.Number("height", 0.7);
    InRange(t, "height", s->table.height, 0.2, 1.5);
    s->table.friction = t.Number("friction", 1.0, true);
    InRange(t, "friction", s->table.friction, 0.05, 3.0);
    t.Finish();
  }
}

// The arm's base.
void ReadRobot(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("robot", true); n.IsDefined()) {
    MapReader rb(n, "robot", problems);
    std::vector<double> b = rb.Numbers("base", 2);
    s->robot_xy = {b[0], b[1]};
    s->robot_yaw = rb.Number("yaw", 0.0, true);
    // the arm: a bundled one by name, or a user's description beside the scene
    s->arm_name = rb.String("arm", "", true);
    s->arm_description = rb.String("description", "", true);
    if (!s->arm_name.empty() && !s->arm_description.empty()) {
      rb.Problem("description", "give arm (a bundled arm) or description (your own), not both");
    } else if (!s->arm_name.empty()) {
      const std::string file = BundledArmFile(s->arm_name);
      if (file.empty()) {
        rb.Problem("arm", "no bundled arm '" + s->arm_name.substr(0, 64) + "' (expected " + BundledArmNames() +
                              "; or robot.description: your arm's description)");
      } else if (s->arm_name != "jaco2") {
        s->arm = LoadArmDescriptionShared(file);
      }
    } else if (!s->arm_description.empty()) {
      const fs::path path = fs::path(s->source_file).parent_path() / s->arm_description;
      s->arm = LoadArmDescriptionShared(path.string());  // its own problems name its own file
    }
    rb.Finish();
  }
}

// The target and its final place.
void ReadTarget(MapReader& r, ProblemList* problems, const fs::path& dir, SceneSpec* s) {
  if (YAML::Node n = r.Child("target", true); n.IsDefined()) {
    s->target = ReadObject(n, "target", Role::kTarget, dir, problems);
    MapReader t(n, "target", problems);
    if (t.ok()) {
      for (const char* k : {"name", "shape", "radius", "height", "size", "mesh", "scale", "up", "bound",
                            "position", "yaw", "mass", "friction", "color"}) {
        t.Child(k, false);
      }
      std::vector<double> p = t.Numbers("place", 2);
      s->target_place = {p[0], p[1]};
      if (t.Has("place")) s->target_place_line = t.node()["place"].Mark().line + 1;
      t.Finish();
    }
  }
}

// A list of objects (`key`: obstacles or fixtures), their names unique among all objects
// (`names`: the ones read before, with their lines).
void ReadObjectList(MapReader& r, const char* key, Role role, bool required, ProblemList* problems,
                    const fs::path& dir, std::map<std::string, int>* names, std::vector<ObjectSpec>* out) {
  if (YAML::Node n = r.Child(key, required); n.IsDefined()) {
    if (!n.IsSequence() || n.size() == 0) {
      r.ProblemAt(n, std::string(key) + ": expected a non-empty list of objects");
    } else if (n.size() > kMaxObstacles) {
      r.ProblemAt(n, Format("%s: %zu objects; expected at most %zu", key, n.size(), kMaxObstacles));
    } else {
      for (size_t i = 0; i < n.size(); ++i) {
        ObjectSpec o = ReadObject(n[i], std::string(key) + "[" + std::to_string(i) + "]", role, dir, problems);
        if (!o.name.empty()) {
          auto [it, fresh] = names->emplace(o.name, o.line);
          if (!fresh) {
            problems->Add(o.line - 1, -1, "duplicate object name '" + o.name +
                                             "' (first used on line " +
                                             std::to_string(it->second) + ")");
          }
        }
        out->push_back(std::move(o));
      }
    }
  }
}

// The obstacles and the fixtures (optional), their names unique (the target's included).
void ReadObstaclesAndFixtures(MapReader& r, ProblemList* problems, const fs::path& dir, SceneSpec* s) {
  std::map<std::string, int> names;
  if (!s->target.name.empty()) names[s->target.name] = s->target.line;
  ReadObjectList(r, "obstacles", Role::kObstacle, true, problems, dir, &names, &s->obstacles);
  ReadObjectList(r, "fixtures", Role::kFixture, false, problems, dir, &names, &s->fixtures);
}

// The relocation zone: explicit slots, or a region filled with a grid of slots.
void ReadZone(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("relocation_zone", true); n.IsDefined()) {
    MapReader z(n, "relocation_zone", problems);
    s->zone.line = n.Mark().line + 1;
    if (z.Has("slots")) {
      YAML::Node slots = z.Child("slots", true);
      if (!slots.IsSequence()) {
        z.ProblemAt(slots, "relocation_zone.slots: expected a list of [x, y]");
      } else if (slots.size() > kMaxSlots) {
        z.ProblemAt(slots, Format("relocation_zone.slots: %zu slots; expected at most %zu", slots.size(), kMaxSlots));
      } else {
        for (const YAML::Node& p : slots) {
          double x, y;
          if (!p.IsSequence() || p.size() != 2 || !YAML::convert<double>::decode(p[0], x) ||
              !YAML::convert<double>::decode(p[1], y) || !std::isfinite(x) || !std::isfinite(y)) {
            z.ProblemAt(p, "relocation_zone.slots: expected [x, y] with finite numbers");
          } else {
            s->zone.slots.push_back({x, y});
            s->zone.slot_lines.push_back(p.Mark().line + 1);
          }
        }
      }
    } else if (z.Has("region")) {
      MapReader g(z.Child("region", true), "relocation_zone.region", problems);
      std::vector<double> lo = g.Numbers("min", 2), hi = g.Numbers("max", 2);
      const double pitch = g.Number("pitch", 0.1, true);
      InRange(g, "pitch", pitch, 0.01, 1.0);
      bool bounded = g.ok() && pitch >= 0.01 && pitch <= 1.0;
      for (const auto& [key, corner] : {std::pair{"min", lo}, std::pair{"max", hi}}) {
        if (g.ok() && !(std::abs(corner[0]) <= 10.0 && std::abs(corner[1]) <= 10.0)) {
          g.Problem(key, "expected a corner within 10 m of the origin");
          bounded = false;
        }
      }
      // the grid's size before it is made
      const double columns = bounded ? std::floor((hi[0] - lo[0]) / pitch + 1e-9) + 1.0 : 0.0;
      const double rows = bounded ? std::floor((hi[1] - lo[1]) / pitch + 1e-9) + 1.0 : 0.0;
      if (columns * rows > static_cast<double>(kMaxSlots)) {
        g.Problem("pitch", Format("the region makes %.0f slots; expected at most %zu (a larger pitch or a smaller region)",
                                  columns * rows, kMaxSlots));
        bounded = false;
      }
      g.Finish();
      if (bounded && hi[0] >= lo[0] && hi[1] >= lo[1]) {
        for (double x = lo[0]; x <= hi[0] + 1e-9; x += pitch) {
          for (double y = lo[1]; y <= hi[1] + 1e-9; y += pitch) {
            s->zone.slots.push_back({x, y});
            s->zone.slot_lines.push_back(s->zone.line);
          }
        }
      } else if (bounded) {
        z.Problem("region", "expected min <= max");
      }
    } else {
      z.Problem("slots", "missing: give 'slots' (a list of [x, y]) or 'region'");
    }
    const std::string placement = z.String("placement", "first_come", true);
    if (placement != "first_come" && placement != "keep_ways") z.Problem("placement", "expected first_come or keep_ways");
    s->zone.keep_ways = placement == "keep_ways";
    z.Finish();
  }
}

// The cameras (optional).
void ReadCameras(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("cameras", false); n.IsDefined()) {
    if (!n.IsSequence()) {
      r.ProblemAt(n, "cameras: expected a list of cameras");
    } else if (n.size() > kMaxCameras) {
      r.ProblemAt(n, Format("cameras: %zu cameras; expected at most %zu", n.size(), kMaxCameras));
    } else {
      std::set<std::string> camera_names;
      for (size_t i = 0; i < n.size(); ++i) {
        MapReader c(n[i], "cameras[" + std::to_string(i) + "]", problems);
        CameraSpec cam;
        cam.name = c.String("name");
        if (c.Has("name") && !IsValidName(cam.name)) c.Problem("name", std::string("expected ") + kNameRule);
        std::vector<double> p = c.Numbers("position", 3), l = c.Numbers("lookat", 3);
        cam.position = {p[0], p[1], p[2]};
        cam.lookat = {l[0], l[1], l[2]};
        cam.fovy = c.Number("fovy", 45.0, true);
        InRange(c, "fovy", cam.fovy, 5.0, 150.0);
        if (c.ok() && std::hypot(p[0] - l[0], p[1] - l[1], p[2] - l[2]) < 1e-6) {
          c.Problem("lookat", "expected a point different from the camera's position");
        }
        if (!cam.name.empty() && !camera_names.insert(cam.name).second) {
          c.Problem("name", "duplicate camera name '" + cam.name + "'");
        }
        c.Finish();
        s->cameras.push_back(cam);
      }
    }
  }
}

// Physics options (optional).
void ReadPhysics(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("physics", false); n.IsDefined()) {
    MapReader p(n, "physics", problems);
    s->physics.timestep = p.Number("timestep", s->physics.timestep, true);
    InRange(p, "timestep", s->physics.timestep, 1e-4, 0.01);
    s->physics.integrator = p.String("integrator", s->physics.integrator, true);
    if (s->physics.integrator != "implicit" && s->physics.integrator != "Euler" &&
        s->physics.integrator != "RK4") {
      p.Problem("integrator", "expected implicit, Euler or RK4 (MuJoCo 2.2)");
    }
    s->physics.impratio = p.Number("impratio", s->physics.impratio, true);
    InRange(p, "impratio", s->physics.impratio, 1.0, 100.0);
    s->physics.noslip_iterations = p.Integer("noslip_iterations", s->physics.noslip_iterations, true);
    if (s->physics.noslip_iterations < 0 || s->physics.noslip_iterations > 50) {
      p.Problem("noslip_iterations", "expected an integer in [0, 50]");
    }
    s->physics.gravity = p.Number("gravity", s->physics.gravity, true);
    InRange(p, "gravity", s->physics.gravity, -20.0, 0.0);
    s->physics.contact_time_scale = p.Number("contact_time_scale", s->physics.contact_time_scale, true);
    InRange(p, "contact_time_scale", s->physics.contact_time_scale, 0.5, 2.0);
    const std::string grasp = p.String("grasp", "friction", true);
    if (grasp != "friction" && grasp != "weld") p.Problem("grasp", "expected friction or weld");
    s->physics.weld_grasp = grasp == "weld";
    p.Finish();
  }
}

// How far the world may be from the file (optional): the ranges perturbed worlds are drawn from.
void ReadUncertainty(MapReader& r, ProblemList* problems, SceneSpec* s) {
  YAML::Node n = r.Child("uncertainty", false);
  if (!n.IsDefined()) return;
  MapReader u(n, "uncertainty", problems);
  UncertaintySpec& x = s->uncertainty;
  x.given = true;
  for (const auto& [key, range] : {std::pair{"friction", &x.friction}, std::pair{"mass", &x.mass}}) {
    const std::vector<double> v = u.Numbers(key, {(*range)[0], (*range)[1]}, true);
    if (v.size() == 2) *range = {v[0], v[1]};
    if (!(v.size() == 2 && v[0] > 0.0 && v[0] <= 1.0 && v[1] >= 1.0 && v[1] <= 3.0)) {
      u.Problem(key, "expected [lo, hi] factors with 0 < lo <= 1 <= hi <= 3");
    }
  }
  x.position = u.Number("position_mm", x.position * 1e3, true) * 1e-3;
  InRange(u, "position_mm", x.position * 1e3, 0.0, 50.0);
  x.yaw = u.Number("yaw_deg", x.yaw * 180.0 / M_PI, true) * M_PI / 180.0;
  InRange(u, "yaw_deg", x.yaw * 180.0 / M_PI, 0.0, 30.0);
  x.table_height = u.Number("table_height_mm", x.table_height * 1e3, true) * 1e-3;
  InRange(u, "table_height_mm", x.table_height * 1e3, 0.0, 20.0);
  x.contact = u.Number("contact", x.contact, true);
  InRange(u, "contact", x.contact, 0.0, 0.5);
  u.Finish();
}

// The render buffer (optional).
void ReadRender(MapReader& r, ProblemList* problems, SceneSpec* s) {
  if (YAML::Node n = r.Child("render", false); n.IsDefined()) {
    MapReader p(n, "render", problems);
    s->render_width = p.Integer("width", s->render_width, true);
    s->render_height = p.Integer("height", s->render_height, true);
    if (s->render_width < 16 || s->render_width > 4096) p.Problem("width", "expected 16 to 4096");
    if (s->render_height < 16 || s->render_height > 4096) p.Problem("height", "expected 16 to 4096");
    p.Finish();
  }
}

SceneSpec LoadScene(const std::string& path) {
  return LoadSceneText(ReadFile(path), path, fs::path(path).parent_path().string());
}

SceneSpec LoadSceneText(const std::string& text, const std::string& path, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({InputProblem{path, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg}});
  }
  ProblemList problems(path);
  SceneSpec s;
  s.source_file = path;
  const fs::path dir = base_dir;
  MapReader r(root, "scene", &problems);
  if (!r.ok()) problems.ThrowIfAny();

  // the name becomes a folder under renders/: the same rule as object names; the default, the
  // file's stem, made to fit it
  std::string stem = fs::path(path).stem().string().substr(0, kMaxNameLength);
  for (char& c : stem) {
    if (!IsValidName(std::string("a") + c)) c = '_';
  }
  if (stem.empty() || !IsValidName(stem)) stem = "scene_" + stem;
  s.name = r.String("name", stem.substr(0, kMaxNameLength), true);
  if (r.Has("name") && !IsValidName(s.name)) r.Problem("name", std::string("expected ") + kNameRule);

  ReadTable(r, &problems, &s);
  ReadRobot(r, &problems, &s);
  ReadTarget(r, &problems, dir, &s);
  ReadObstaclesAndFixtures(r, &problems, dir, &s);
  if (s.arm) {
    // another arm's parts are named its own way: an object may not take their names
    for (const ObjectSpec* o : s.Objects()) {
      if (s.arm->IsArmBody(o->name)) {
        problems.Add(o->line - 1, -1, "object '" + o->name + "': names starting with '" + s.arm->body_prefix +
                                          "' or '" + s.arm->finger_prefix + "' are the arm's (" + s.arm->name + ")");
      }
    }
  }
  ReadZone(r, &problems, &s);
  ReadCameras(r, &problems, &s);
  ReadPhysics(r, &problems, &s);
  ReadUncertainty(r, &problems, &s);
  ReadRender(r, &problems, &s);
  r.Finish();

  // layout checks only make sense on a structurally sound file
  problems.ThrowIfAny();
  CheckLayout(s);
  return s;
}

}  // namespace qtree::scene
