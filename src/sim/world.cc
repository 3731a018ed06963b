// World: RAII over mjModel/mjData.
#include "sim/world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <new>

#include "sim/arm_kinematics.h"

namespace qtree::sim {

namespace {

// mjData's stack (mjtNum), a step's scratch (the constraint arrays themselves live in the main
// buffer): by default 5 (njmax + nv)^2, 233 MB a world at 60 obstacles. Measured: 0.96 M at 627
// constraint rows of 2030 and 379 dofs, about rows^2 + 2 rows dofs + dofs^2 there. Sized for a
// full constraint buffer with room to spare: njmax^2 + 4 njmax nv + 4 nv^2, 7.8 M at 60
// obstacles (62 MB). Never above MuJoCo's own size.
int StackSize(const mjModel* m) {
  const long long rows = m->njmax, dofs = m->nv;
  const long long want = rows * rows + 4 * rows * dofs + 4 * dofs * dofs + 20 * rows + 1000;
  return static_cast<int>(std::min<long long>(m->nstack, want));
}

std::mutex g_warning_mutex;
std::string g_last_warning;
int g_warning_count = 0;

// MuJoCo's allocation failure (its mju_malloc) is the process running out of memory, as a
// failed new is: the memory limit's error, not a simulation's.
void OnMujocoError(const char* msg) {
  if (std::strstr(msg, "Could not allocate memory") != nullptr) throw std::bad_alloc();
  throw SimError(std::string("MuJoCo error: ") + msg);
}

void OnMujocoWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  g_last_warning = msg;
  ++g_warning_count;
}

template <typename T>
void CopyOut(std::vector<T>* dst, const T* src, int n) {
  dst->assign(src, src + n);
}

template <typename T>
void CopyIn(T* dst, const std::vector<T>& src, int n) {
  if (static_cast<int>(src.size()) != n) throw SimError("snapshot does not fit this model");
  if (n > 0) std::memcpy(dst, src.data(), sizeof(T) * n);
}

const char* NameOr(const mjModel* m, int type, int id, const char* fallback) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? name : fallback;
}

}  // namespace

namespace {
std::mutex g_hooks_mutex;
int g_hooks_depth = 0;
void (*g_host_error)(const char*) = nullptr;
void (*g_host_warning)(const char*) = nullptr;
}  // namespace

MujocoHooks::MujocoHooks() {
  std::lock_guard<std::mutex> lock(g_hooks_mutex);
  if (g_hooks_depth++ > 0) return;
  g_host_error = mju_user_error;
  g_host_warning = mju_user_warning;
  mju_user_error = OnMujocoError;
  mju_user_warning = OnMujocoWarning;
}

MujocoHooks::~MujocoHooks() {
  std::lock_guard<std::mutex> lock(g_hooks_mutex);
  if (--g_hooks_depth > 0) return;
  mju_user_error = g_host_error;
  mju_user_warning = g_host_warning;
}

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_last_warning;
}

namespace {
std::atomic<uint64_t> next_world_id{1};
}  // namespace

World::World(const scene::ComposedModel& model) : id_(next_world_id++) { Init(model); }

World::World(const scene::SceneSpec& scene) : id_(next_world_id++) { Init(scene::ComposeMjcf(scene)); }

void World::Init(const scene::ComposedModel& model) {
  const MujocoHooks hooks;
  // the model and its meshes go through a virtual file system: nothing touches the disk
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& name, const std::string& bytes) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(bytes.size())) != 0) {
      mj_deleteVFS(vfs.get());
      throw SimError("cannot add " + name + " to MuJoCo's virtual file system");
    }
    const int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], bytes.data(), bytes.size());
  };
  add("qtree_model.xml", model.xml);
  for (const auto& [name, bytes] : model.files) add(name, bytes);
  char error[1024] = "";
  m_ = mj_loadXML("qtree_model.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m_ == nullptr) throw SimError(std::string("MuJoCo cannot compile the model: ") + error);
  m_->nstack = StackSize(m_);
  noslip_iterations_ = m_->opt.noslip_iterations;
  d_ = mj_makeData(m_);
  if (d_ == nullptr) {
    mj_deleteModel(m_);
    throw SimError("MuJoCo cannot allocate mjData");
  }
  arm_ = model.arm ? model.arm : scene::BundledArmShared();
  home_key_ = mj_name2id(m_, mjOBJ_KEY, arm_->home_key.c_str());
  // the arm: its joints in chain order, and every non-free dof of the model
  for (size_t k = 0; k < arm_->joints.size(); ++k) {
    const std::string& joint = arm_->joints[k];
    const int j = mj_name2id(m_, mjOBJ_JOINT, joint.c_str());
    if (j < 0) throw SimError("the model has no " + joint);
    arm_qpos_.push_back(m_->jnt_qposadr[j]);
    arm_joint_dofs_.push_back(m_->jnt_dofadr[j]);
    const int a = mj_name2id(m_, mjOBJ_ACTUATOR, arm_->actuators[k].c_str());
    if (a < 0) throw SimError("the model has no " + arm_->actuators[k]);
    arm_actuators_.push_back(a);
  }
  for (const std::string& finger : arm_->finger_actuators) {
    const int a = mj_name2id(m_, mjOBJ_ACTUATOR, finger.c_str());
    if (a >= 0) {
      finger_actuators_.push_back(a);
      finger_servos_.push_back({m_->actuator_gainprm[a * mjNGAIN], m_->actuator_forcerange[2 * a],
                                m_->actuator_forcerange[2 * a + 1]});
    }
  }
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] == mjJNT_FREE) continue;
    arm_dofs_.push_back(m_->jnt_dofadr[j]);
  }
  ResetHome();
  hand_parts_ = HandPartsAtHome(m_, d_, *arm_);
}

World::~World() {
  const MujocoHooks hooks;
  if (d_ != nullptr) mj_deleteData(d_);
  if (m_ != nullptr) mj_deleteModel(m_);
}

void World::ResetHome() {
  const MujocoHooks hooks;
  if (home_key_ >= 0) {
    mj_resetDataKeyframe(m_, d_, home_key_);
  } else {
    mj_resetData(m_, d_);
  }
  mj_forward(m_, d_);
}

void World::Step(int steps) {
  const MujocoHooks hooks;
  for (int i = 0; i < steps; ++i) {
    // step1 computes positions, velocities and qfrc_bias; compensate before step2 integrates
    mj_step1(m_, d_);
    if (gravity_compensation_) {
      for (int dof : arm_dofs_) d_->qfrc_applied[dof] = d_->qfrc_bias[dof];
    }
    mj_step2(m_, d_);
    if (observer_) observer_(*this);
  }
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d_->warning[w].number > 0) {
      const int count = d_->warning[w].number;
      d_->warning[w].number = 0;
      throw SimError("MuJoCo warning during simulation (" + std::to_string(count) +
                     " times): " + LastMujocoWarning());
    }
  }
}

Snapshot World::Save() const {
  Snapshot s = SaveState();
  // the info header (sizes, statistics, time: everything before the buffer pointer), then the
  // main buffer that all of mjData's arrays point into; the stack is scratch between steps
  const size_t header = offsetof(mjData, buffer);
  auto raw = std::make_shared<std::vector<unsigned char>>(header + static_cast<size_t>(d_->nbuffer));
  std::memcpy(raw->data(), d_, header);
  std::memcpy(raw->data() + header, d_->buffer, static_cast<size_t>(d_->nbuffer));
  s.data = std::move(raw);
  return s;
}

Snapshot World::SaveState() const {
  Snapshot s;
  s.time = d_->time;
  CopyOut(&s.qpos, d_->qpos, m_->nq);
  CopyOut(&s.qvel, d_->qvel, m_->nv);
  CopyOut(&s.act, d_->act, m_->na);
  CopyOut(&s.ctrl, d_->ctrl, m_->nu);
  CopyOut(&s.qacc_warmstart, d_->qacc_warmstart, m_->nv);
  CopyOut(&s.qfrc_applied, d_->qfrc_applied, m_->nv);
  CopyOut(&s.xfrc_applied, d_->xfrc_applied, 6 * m_->nbody);
  CopyOut(&s.mocap_pos, d_->mocap_pos, 3 * m_->nmocap);
  CopyOut(&s.mocap_quat, d_->mocap_quat, 4 * m_->nmocap);
  CopyOut(&s.eq_active, m_->eq_active, m_->neq);
  return s;
}

void World::Restore(const Snapshot& s) {
  const MujocoHooks hooks;
  CopyIn(m_->eq_active, s.eq_active, m_->neq);
  if (s.data != nullptr) {
    if (s.qpos.size() != static_cast<size_t>(m_->nq) || s.qvel.size() != static_cast<size_t>(m_->nv)) {
      throw SimError("snapshot does not fit this model");
    }
    const size_t header = offsetof(mjData, buffer);
    if (s.data->size() != header + static_cast<size_t>(d_->nbuffer)) throw SimError("snapshot does not fit this model");
    std::memcpy(static_cast<void*>(d_), s.data->data(), header);
    std::memcpy(d_->buffer, s.data->data() + header, static_cast<size_t>(d_->nbuffer));
    return;
  }
  d_->time = s.time;
  CopyIn(d_->qpos, s.qpos, m_->nq);
  CopyIn(d_->qvel, s.qvel, m_->nv);
  CopyIn(d_->act, s.act, m_->na);
  CopyIn(d_->ctrl, s.ctrl, m_->nu);
  CopyIn(d_->qacc_warmstart, s.qacc_warmstart, m_->nv);
  CopyIn(d_->qfrc_applied, s.qfrc_applied, m_->nv);
  CopyIn(d_->xfrc_applied, s.xfrc_applied, 6 * m_->nbody);
  CopyIn(d_->mocap_pos, s.mocap_pos, 3 * m_->nmocap);
  CopyIn(d_->mocap_quat, s.mocap_quat, 4 * m_->nmocap);
  mj_forward(m_, d_);
}

std::vector<Contact> World::Contacts() const {
  std::vector<Contact> out;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    Contact k;
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    k.body1 = NameOr(m_, mjOBJ_BODY, b1, "world");
    k.body2 = NameOr(m_, mjOBJ_BODY, b2, "world");
    k.geom1 = NameOr(m_, mjOBJ_GEOM, c.geom1, "");
    k.geom2 = NameOr(m_, mjOBJ_GEOM, c.geom2, "");
    k.distance = c.dist;
    mjtNum force[6];
    mj_contactForce(m_, d_, i, force);
    k.normal_force = force[0];
    out.push_back(k);
  }
  return out;
}

std::vector<double> World::ArmQ() const {
  std::vector<double> q;
  for (int a : arm_qpos_) q.push_back(d_->qpos[a]);
  return q;
}

std::vector<double> World::ArmQdot() const {
  std::vector<double> v;
  for (int a : arm_joint_dofs_) v.push_back(d_->qvel[a]);
  return v;
}

void World::SetArmTargets(const std::vector<double>& q_ref) {
  for (size_t k = 0; k < arm_actuators_.size() && k < q_ref.size(); ++k) {
    const int a = arm_actuators_[k];
    d_->ctrl[a] = std::clamp(q_ref[k], m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
  }
}

void World::SetFingerTargets(double q) {
  for (int a : finger_actuators_) {
    d_->ctrl[a] = std::clamp(q, m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
  }
}

void World::SetFingerTarget(int k, double q) {
  const int a = finger_actuators_.at(k);
  d_->ctrl[a] = std::clamp(q, m_->actuator_ctrlrange[2 * a], m_->actuator_ctrlrange[2 * a + 1]);
}

std::vector<double> World::FingerQ() const {
  std::vector<double> q;
  for (int a : finger_actuators_) q.push_back(d_->qpos[m_->jnt_qposadr[m_->actuator_trnid[2 * a]]]);
  return q;
}

std::vector<double> World::ArmTargets() const {
  std::vector<double> q;
  for (int a : arm_actuators_) q.push_back(d_->ctrl[a]);
  return q;
}

std::vector<double> World::FingerTargets() const {
  std::vector<double> q;
  for (int a : finger_actuators_) q.push_back(d_->ctrl[a]);
  return q;
}

void World::SetFingerServo(int a, double kp, double force_low, double force_high) {
  m_->actuator_gainprm[a * mjNGAIN] = kp;
  m_->actuator_biasprm[a * mjNBIAS + 1] = -kp;
  m_->actuator_forcerange[2 * a] = force_low;
  m_->actuator_forcerange[2 * a + 1] = force_high;
}

void World::HoldFinger(int k, double stiffness) {
  const int a = finger_actuators_.at(k);
  const auto [kp, low, high] = finger_servos_[k];
  d_->ctrl[a] = FingerQ()[k] + high / stiffness;
  SetFingerServo(a, stiffness, 10.0 * low, 10.0 * high);
}

void World::ReleaseFingers() {
  for (size_t k = 0; k < finger_actuators_.size(); ++k) {
    const auto [kp, low, high] = finger_servos_[k];
    SetFingerServo(finger_actuators_[k], kp, low, high);
  }
}

void World::CopyStateFrom(const World& from) {
  const MujocoHooks hooks;
  const mjModel* fm = from.m_;
  const mjData* fd = from.d_;
  // the id in `from` of this model's element of that type and id (-1 when unnamed or absent)
  auto match = [&](int type, int id) {
    const char* name = mj_id2name(m_, type, id);
    return name == nullptr ? -1 : mj_name2id(fm, type, name);
  };
  d_->time = fd->time;
  for (int j = 0; j < m_->njnt; ++j) {
    const int k = match(mjOBJ_JOINT, j);
    if (k < 0 || fm->jnt_type[k] != m_->jnt_type[j]) continue;
    const int type = m_->jnt_type[j];
    const int nq = type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1;
    const int nv = type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1;
    for (int i = 0; i < nq; ++i) d_->qpos[m_->jnt_qposadr[j] + i] = fd->qpos[fm->jnt_qposadr[k] + i];
    for (int i = 0; i < nv; ++i) {
      const int to = m_->jnt_dofadr[j] + i, at = fm->jnt_dofadr[k] + i;
      d_->qvel[to] = fd->qvel[at];
      d_->qacc_warmstart[to] = fd->qacc_warmstart[at];
      d_->qfrc_applied[to] = fd->qfrc_applied[at];
    }
  }
  for (int a = 0; a < m_->nu; ++a) {
    const int k = match(mjOBJ_ACTUATOR, a);
    if (k < 0) continue;
    d_->ctrl[a] = fd->ctrl[k];
  }
  // activations (MuJoCo 2.2: those of the last na actuators) when both models have the same
  if (m_->na == fm->na && m_->nu == fm->nu) {
    for (int i = 0; i < m_->na; ++i) d_->act[i] = fd->act[i];
  }
  for (int e = 0; e < m_->neq; ++e) {
    const int k = match(mjOBJ_EQUALITY, e);
    if (k < 0) continue;
    m_->eq_active[e] = fm->eq_active[k];
    for (int i = 0; i < mjNEQDATA; ++i) m_->eq_data[e * mjNEQDATA + i] = fm->eq_data[k * mjNEQDATA + i];
  }
  mj_forward(m_, d_);
}

std::vector<std::pair<int, int>> World::QposMap(const World& from) const {
  std::vector<std::pair<int, int>> out;
  for (int j = 0; j < m_->njnt; ++j) {
    const char* name = mj_id2name(m_, mjOBJ_JOINT, j);
    const int k = name == nullptr ? -1 : mj_name2id(from.m_, mjOBJ_JOINT, name);
    if (k < 0 || from.m_->jnt_type[k] != m_->jnt_type[j]) continue;
    const int type = m_->jnt_type[j];
    const int nq = type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1;
    for (int i = 0; i < nq; ++i) out.emplace_back(m_->jnt_qposadr[j] + i, from.m_->jnt_qposadr[k] + i);
  }
  return out;
}

void World::SetPositions(const std::vector<int>& index, const std::vector<float>& values) {
  const MujocoHooks hooks;
  for (size_t i = 0; i < index.size() && i < values.size(); ++i) {
    if (index[i] >= 0 && index[i] < m_->nq) d_->qpos[index[i]] = values[i];
  }
  mj_kinematics(m_, d_);
  mj_camlight(m_, d_);
}

void World::PlaceBody(const std::string& body, const std::array<double, 3>& position) {
  const MujocoHooks hooks;
  const int b = BodyId(body);
  if (b < 0 || m_->body_jntnum[b] < 1 || m_->jnt_type[m_->body_jntadr[b]] != mjJNT_FREE) {
    throw SimError("no free body named '" + body + "'");
  }
  const int j = m_->body_jntadr[b];
  mjtNum* q = d_->qpos + m_->jnt_qposadr[j];
  q[0] = position[0];
  q[1] = position[1];
  q[2] = position[2];
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  for (int k = 0; k < 6; ++k) d_->qvel[m_->jnt_dofadr[j] + k] = 0.0;
  mj_forward(m_, d_);
}

bool World::HasWeld(const std::string& object) const {
  return mj_name2id(m_, mjOBJ_EQUALITY, ("hold_" + object).c_str()) >= 0;
}

bool World::SetWeld(const std::string& object, bool on) {
  const int eq = mj_name2id(m_, mjOBJ_EQUALITY, ("hold_" + object).c_str());
  if (eq < 0) return false;
  if (on) {
    // relpose: body2's pose in body1's frame (anchor at body2's origin)
    const int b1 = m_->eq_obj1id[eq], b2 = m_->eq_obj2id[eq];
    mjtNum* data = m_->eq_data + eq * mjNEQDATA;
    mjtNum diff[3], inv1[4];
    mju_sub3(diff, d_->xpos + 3 * b2, d_->xpos + 3 * b1);
    mju_mulMatTVec(data + 3, d_->xmat + 9 * b1, diff, 3, 3);
    mju_negQuat(inv1, d_->xquat + 4 * b1);
    mju_mulQuat(data + 6, inv1, d_->xquat + 4 * b2);
    data[0] = data[1] = data[2] = 0.0;
    data[10] = 1.0;  // torque scale
  }
  m_->eq_active[eq] = on ? 1 : 0;
  return true;
}

std::vector<double> World::ArmServoGains() const {
  std::vector<double> kp;
  for (int a : arm_actuators_) kp.push_back(m_->actuator_gainprm[a * mjNGAIN]);
  return kp;
}

std::vector<double> World::ArmDamping() const {
  std::vector<double> b;
  for (int dof : arm_joint_dofs_) b.push_back(m_->dof_damping[dof]);
  return b;
}

int World::BodyId(const std::string& name) const { return mj_name2id(m_, mjOBJ_BODY, name.c_str()); }

std::array<double, 3> World::BodyPosition(int b) const {
  return {d_->xpos[3 * b], d_->xpos[3 * b + 1], d_->xpos[3 * b + 2]};
}

std::array<double, 4> World::BodyQuat(int b) const {
  return {d_->xquat[4 * b], d_->xquat[4 * b + 1], d_->xquat[4 * b + 2], d_->xquat[4 * b + 3]};
}

double World::BodyTilt(int b) const {
  // the z axis of the body is the third column of xmat
  const double zz = d_->xmat[9 * b + 8];
  return std::acos(std::min(1.0, std::max(-1.0, zz)));
}

std::string MujocoVersion() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

}  // namespace qtree::sim
