// SceneSpec: a checked description of a cluttered-table scene (units: m, kg, rad).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "scene/arm_description.h"

namespace qtree::scene {

// Shape of an object as planning sees it; meshes keep a bounding cylinder or box.
enum class Shape { kCylinder, kBox, kMesh };

const char* ShapeName(Shape shape);

// An object on the table: the target, an obstacle (movable), or a fixture (never relocated).
struct ObjectSpec {
  std::string name;
  Shape shape = Shape::kCylinder;
  double radius = 0.0;                  // cylinder (or mesh bound) radius (m)
  std::array<double, 3> box = {0, 0, 0};  // box full sizes x, y, z (m)
  double height = 0.0;                  // full height (m), all shapes
  std::string mesh_file;                // mesh source file (absolute), kMesh only
  std::string mesh_stl;                 // binary STL bytes (written as <name>.stl), kMesh only
  double mesh_scale = 1.0;              // factor applied to the mesh's vertices
  bool mesh_bound_is_box = false;       // kMesh: planning bound is a box (else a cylinder)
  char mesh_up = 'z';                   // kMesh: the file's up axis (z, y or x)
  double mesh_z_offset = 0.0;           // kMesh: mesh-frame z of the mesh's lowest point (m)
  double mesh_levelled_deg = 0.0;       // kMesh: the file's down turned to the hull face it rests on
  std::array<double, 2> xy = {0, 0};    // position of the axis on the table, world frame (m)
  double yaw = 0.0;                     // rotation about the vertical (rad)
  double mass = 0.2;                    // kg
  double friction = 1.0;                // sliding friction of its surface (paired: SurfaceFriction)
  std::array<double, 4> rgba = {0.8, 0.2, 0.2, 1.0};
  bool is_target = false;
  // A fixture (a wall, a bolted stand, a crate too heavy to lift) is simulated and planned
  // around like any object, but never relocated: no sequence moves it, and an approach it is in
  // the way of stays closed.
  bool is_fixture = false;
  int line = 0;                         // 1-based line in the scene file, for messages
  // Composed without a free joint, at `fixed_pose` (position x, y, z and quaternion w, x, y,
  // z of its body): for a physics world that simulates only what a move can touch.
  bool fixed = false;
  std::array<double, 7> fixed_pose = {0, 0, 0, 1, 0, 0, 0};

  // Radius of the smallest vertical cylinder about the axis that holds the object (m).
  double FootprintRadius() const;
};

// The table; its top is a plane at z = height.
struct TableSpec {
  std::array<double, 2> size = {1.0, 1.2};    // full extents x, y (m)
  std::array<double, 2> center = {0.5, 0.0};  // centre x, y in world (m)
  double height = 0.7;                        // top above the floor (m)
  double friction = 1.0;                      // sliding friction of the top's surface
};

// A named camera looking at a point.
struct CameraSpec {
  std::string name;
  std::array<double, 3> position = {0, 0, 0};
  std::array<double, 3> lookat = {0, 0, 0};
  double fovy = 45.0;  // vertical field of view (deg)
};

// Physics options passed to MuJoCo.
struct PhysicsSpec {
  double timestep = 0.002;       // s
  std::string integrator = "Euler";
  double impratio = 10.0;
  int noslip_iterations = 3;
  double tolerance = 1e-8;       // the constraint solver's (MuJoCo's default; a fidelity study tightens it)
  double gravity = -9.81;        // m/s^2 along z
  // How the hand holds what it grasps: by the fingers' contacts alone (friction, the default),
  // or, as an explicit choice, also by a weld switched on once two fingers touch the object
  // (the composed model has weld equalities only then).
  bool weld_grasp = false;
  // The contacts' time constants (solref) times this: 1 in a scene as written; a perturbed world
  // (scene/perturb.h) draws it.
  double contact_time_scale = 1.0;

  // This physics at the reference fidelity of a step: the solver's tolerance tightened to 1e-10
  // and twice the no-slip iterations (at least 2). The fidelity study's last rung and the
  // oracle's second judgement of a move that came close to a limit.
  PhysicsSpec AtReference(double step) const {
    PhysicsSpec out = *this;
    out.timestep = step;
    out.noslip_iterations = 2 * std::max(1, noslip_iterations);
    out.tolerance = 1e-10;
    return out;
  }
};

// How far the world may be from the file (the scene's `uncertainty:`): the ranges a perturbed
// world is drawn from (scene/perturb.h). Multiplicative factors [lo, hi]; offsets +- the value.
struct UncertaintySpec {
  std::array<double, 2> friction = {0.7, 1.3};  // each object's and the table's sliding friction
  std::array<double, 2> mass = {0.8, 1.2};      // each object's mass
  double position = 0.003;                      // m: each object's x and y
  double yaw = 2.0 * M_PI / 180.0;              // rad: each object's yaw
  double table_height = 0.002;                  // m
  double contact = 0.1;                         // share: the contacts' time constants
  bool given = false;                           // the scene states it (else these defaults)
};

// Where relocated obstacles are put down.
struct RelocationZoneSpec {
  std::vector<std::array<double, 2>> slots;  // slots x, y (m), tried in this order
  std::vector<int> slot_lines;               // 1-based line of each slot in the file (0: none)
  int line = 0;                              // 1-based line of relocation_zone in the file
  // placement: keep_ways (the free slots that close the fewest ways of the objects not yet
  // moved first) or first_come (the default: the slots in order)
  bool keep_ways = false;
};

// A whole scene as loaded and checked.
struct SceneSpec {
  // The scene's arm (the bundled Jaco2 unless robot names another).
  const ArmDescription& Arm() const;
  std::string name;
  std::string source_file;              // the YAML file it came from
  TableSpec table;
  std::array<double, 2> robot_xy = {0, 0};  // arm base on the table top (m)
  double robot_yaw = 0.0;                   // rad
  // the arm (robot.arm: a bundled one by name; robot.description: a user's); null: the Jaco2
  std::shared_ptr<const ArmDescription> arm;
  std::string arm_name;                     // as the scene named it ("": the default, jaco2)
  std::string arm_description;              // robot.description as written ("": none)
  ObjectSpec target;
  std::array<double, 2> target_place = {0, 0};  // final place p_t,f on the table (m)
  int target_place_line = 0;                    // 1-based line of p_t,f in the file
  std::vector<ObjectSpec> obstacles;
  std::vector<ObjectSpec> fixtures;
  RelocationZoneSpec zone;
  std::vector<CameraSpec> cameras;
  PhysicsSpec physics;
  UncertaintySpec uncertainty;
  int render_width = 640;   // off-screen buffer size composed into the model (px)
  int render_height = 480;

  // Target, obstacles, then fixtures, in file order.
  std::vector<const ObjectSpec*> Objects() const;
  std::vector<ObjectSpec*> MutableObjects();
  // The object of that name, or nullptr.
  const ObjectSpec* Find(const std::string& name) const;
  // World position of an object's centre when resting on the table.
  std::array<double, 3> RestingCenter(const ObjectSpec& object) const;
};

// Radius of the arm base on the table (m).
constexpr double kBaseRadius = 0.06;
// Smallest gap allowed between footprints of objects at rest (m).
constexpr double kMinGap = 0.004;

}  // namespace qtree::scene
