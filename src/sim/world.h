// World: one MuJoCo model and its data, with snapshots, contacts and MuJoCo errors as C++ errors.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/mjcf_composer.h"
#include "scene/scene_spec.h"

namespace qtree::sim {

// Thrown when MuJoCo reports an error (model compile, fatal engine error).
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// qtree's MuJoCo error and warning hooks (mju_user_error, mju_user_warning) while one of these
// lives: errors become SimError (an allocation failure std::bad_alloc), warnings are counted and
// kept in LastMujocoWarning(). The hooks found when the first one began are put back when the
// last one ends, so that another MuJoCo user in the process (its Python bindings) keeps its
// own. Nested and concurrent scopes share one installation. World's calls into MuJoCo hold one.
class MujocoHooks {
 public:
  MujocoHooks();
  ~MujocoHooks();
  MujocoHooks(const MujocoHooks&) = delete;
  MujocoHooks& operator=(const MujocoHooks&) = delete;
};
// Text of the last MuJoCo warning seen by this process ("" if none).
std::string LastMujocoWarning();

// A contact between two bodies.
struct Contact {
  std::string body1, body2;   // body names (world geoms report "world")
  std::string geom1, geom2;   // geom names ("" when unnamed)
  double distance = 0.0;      // signed distance, negative when penetrating (m)
  double normal_force = 0.0;  // contact normal force (N)
};

// A full copy of the physics state, restorable bit for bit. The vectors are the state proper
// (for comparing and storing); `data` is a copy of mjData's info header and main buffer (every
// array of it, without the scratch stack: a tenth of the size), which Restore uses so that
// every solver cache is the same too (with bias compensation on, restoring the state vectors
// alone differs from an uninterrupted run in the last bits).
struct Snapshot {
  std::shared_ptr<const std::vector<unsigned char>> data;
  double time = 0.0;
  std::vector<mjtNum> qpos, qvel, act, ctrl, qacc_warmstart, qfrc_applied, xfrc_applied;
  std::vector<mjtNum> mocap_pos, mocap_quat;
  std::vector<mjtByte> eq_active;
};

// A collision capsule of the arm's hand (or its last two links, or a finger) as it stands with the
// arm at home and the fingers open, in the level tool frame: x forward along the approach, y to
// its left, z up, from the tool centre (m).
struct HandPart {
  std::string name;  // the geom's
  std::array<double, 3> a = {0.0, 0.0, 0.0}, b = {0.0, 0.0, 0.0};
  double radius = 0.0;
  bool finger = false;
};

// Owns mjModel and mjData (RAII); the only place that steps the physics.
class World {
 public:
  // Compiles a composed model from memory (its mesh files through MuJoCo's VFS) and resets it
  // to the `home` keyframe. Throws SimError with MuJoCo's message when it does not compile.
  explicit World(const scene::ComposedModel& model);
  // Composes and compiles a scene.
  explicit World(const scene::SceneSpec& scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return m_; }
  // Unique among the worlds of this process (for caches keyed by world).
  uint64_t id() const { return id_; }
  const mjData* data() const { return d_; }
  mjData* mutable_data() { return d_; }

  // Resets to the `home` keyframe (arm at home, objects at rest) and runs mj_forward.
  void ResetHome();
  // Advances `steps` physics steps. The arm's joints get gravity and Coriolis compensation
  // (qfrc_applied = qfrc_bias on the arm's dofs) when enabled. Throws SimError if MuJoCo
  // raised a warning (instability, contact buffer full) during the steps.
  void Step(int steps = 1);
  // Called after every physics step (e.g. to record frames); empty to stop.
  // Pairs (this world's qpos address, `from`'s) of the joint coordinates both worlds have
  // (joints matched by name and type).
  std::vector<std::pair<int, int>> QposMap(const World& from) const;
  // Sets the named qpos coordinates and computes the positions of everything (for drawing).
  void SetPositions(const std::vector<int>& index, const std::vector<float>& values);
  void set_step_observer(std::function<void(const World&)> observer) { observer_ = std::move(observer); }

  // Whether the arm's dofs get bias compensation at each step (default on).
  void set_gravity_compensation(bool on) { gravity_compensation_ = on; }

  // MuJoCo's no-slip pass (the model's noslip_iterations) on or off for the steps to come;
  // the world starts with it as the model says. It removes the creep of friction contacts,
  // which a grip needs; off, a step costs less (and friction contacts may creep a little).
  void SetNoSlip(bool on) { m_->opt.noslip_iterations = on ? noslip_iterations_ : 0; }

  // The whole state, mjData's buffer included, so that a restored world steps on exactly as
  // the saved one would.
  Snapshot Save() const;
  // The state vectors alone (a few kB): restored, the world is recomputed from them
  // (mj_forward). Enough where nothing steps the physics after it (the kinematic layer).
  Snapshot SaveState() const;
  void Restore(const Snapshot& snapshot);

  // Every active contact, named by body and geom.
  std::vector<Contact> Contacts() const;

  // Ids; -1 when absent.
  int BodyId(const std::string& name) const;
  // World position and orientation (w x y z) of a body.
  std::array<double, 3> BodyPosition(int body) const;
  std::array<double, 4> BodyQuat(int body) const;
  // Tilt of a body's z axis from the world vertical (rad).
  double BodyTilt(int body) const;

  // The 7 arm joints' positions and velocities.
  std::vector<double> ArmQ() const;
  std::vector<double> ArmQdot() const;
  // Sets the arm servos' targets (ctrl of the description's actuators, clamped to their ranges).
  void SetArmTargets(const std::vector<double>& q_ref);
  // Sets the 3 finger servos' targets (rad, 0 open .. 1.51 closed): all, or finger k (0..2).
  void SetFingerTargets(double q);
  void SetFingerTarget(int k, double q);
  // The 3 finger servos' joint positions (rad).
  std::vector<double> FingerQ() const;
  // The servos' targets as set (ctrl): the arm's (chain order) and the fingers'.
  std::vector<double> ArmTargets() const;
  std::vector<double> FingerTargets() const;
  // Holds finger k (0..2) where it is: its servo's target set just past its position so that
  // it presses with its force limit, its gain raised to `stiffness` (N m/rad) and its force
  // range widened tenfold, so that a push back meets a stiff joint (a non-backdrivable drive).
  void HoldFinger(int k, double stiffness);
  // Gives every finger servo back its gain and force range as loaded.
  void ReleaseFingers();
  // Puts a free body at rest at a position, upright (its free joint's qpos, zero velocity),
  // then recomputes the kinematics. For planning without physics.
  void PlaceBody(const std::string& body, const std::array<double, 3>& position);

  // Takes the state of every joint, actuator and weld this world shares with `from` (matched
  // by name: positions, velocities, warm start, applied forces, controls), and the time; then
  // recomputes the kinematics. For moving a state between models of one scene composed with
  // different objects fixed (scene::ObjectSpec::fixed).
  void CopyStateFrom(const World& from);

  // The observer called after every step (empty when none).
  const std::function<void(const World&)>& step_observer() const { return observer_; }

  // Activates (with the current relative pose) or releases the weld `hold_<object>` between the
  // hand and an object. Returns false when the model has no such weld.
  bool SetWeld(const std::string& object, bool on);
  // Whether the model has the weld that holds `object` (physics.grasp: weld).
  bool HasWeld(const std::string& object) const;

  // Position gain and joint damping of each arm servo (N m/rad, N m s/rad).
  std::vector<double> ArmServoGains() const;
  std::vector<double> ArmDamping() const;

  // The arm the model holds: its description (names of joints, links, hand, tool, fingers).
  const scene::ArmDescription& arm() const { return *arm_; }
  // The arm's joints (qpos addresses, chain order) and its dofs (arm and fingers).
  const std::vector<int>& arm_qpos() const { return arm_qpos_; }
  const std::vector<int>& arm_dofs() const { return arm_dofs_; }
  // The hand's, the last link's, the wrist link's (the one before) and the fingers' capsules at
  // home, measured when the world was made.
  const std::vector<HandPart>& hand_parts() const { return hand_parts_; }

 private:
  void Init(const scene::ComposedModel& model);
  void SetFingerServo(int actuator, double kp, double force_low, double force_high);

  mjModel* m_ = nullptr;
  int noslip_iterations_ = 0;  // the model's
  mjData* d_ = nullptr;
  uint64_t id_ = 0;
  int home_key_ = -1;
  bool gravity_compensation_ = true;
  std::function<void(const World&)> observer_;
  std::shared_ptr<const scene::ArmDescription> arm_;
  std::vector<HandPart> hand_parts_;
  std::vector<int> arm_qpos_;
  std::vector<int> arm_dofs_;
  std::vector<int> arm_joint_dofs_;   // dof addresses of the arm's joints
  std::vector<int> arm_actuators_;    // the description's actuators
  std::vector<int> finger_actuators_;  // act_finger_1..3
  std::vector<std::array<double, 3>> finger_servos_;  // kp, force low, force high as loaded
};

// MuJoCo's version as "major.minor.patch" (mj_version: 222 is 2.2.2).
std::string MujocoVersion();

}  // namespace qtree::sim
