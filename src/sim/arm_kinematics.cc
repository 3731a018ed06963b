// Kinematics of the arm on a scratch mjData.
#include "sim/arm_kinematics.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstring>

namespace qtree::sim {

namespace {

Eigen::Matrix3d Mat(const mjtNum* m9) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m9[3 * i + j];
  }
  return r;
}

Eigen::Vector3d Vec(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

ArmKinematics::ArmKinematics(const World& world) : m_(world.model()) {
  const MujocoHooks hooks;
  d_ = mj_makeData(m_);
  if (d_ == nullptr) throw SimError("cannot allocate mjData for kinematics");
  mj_copyData(d_, m_, world.data());
  // the arm's description: its joints in chain order, the tool, the published speeds
  const scene::ArmDescription& arm = world.arm();
  dof_ = static_cast<int>(arm.joints.size());
  if (dof_ != 6 && dof_ != kArmDof) {
    throw SimError("arm " + arm.name + ": " + std::to_string(dof_) + " joints (qtree plans arms of 6 or 7)");
  }
  tcp_site_ = mj_name2id(m_, mjOBJ_SITE, arm.tool_site.c_str());
  if (tcp_site_ < 0) throw SimError("the model has no tool site " + arm.tool_site);
  for (int k = dof_; k < kArmDof; ++k) {  // the joint that is not there
    limits_.lo[k] = limits_.hi[k] = 0.0;
    limits_.max_speed[k] = 1.0;
  }
  for (int k = 0; k < dof_; ++k) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, arm.joints[k].c_str());
    if (j < 0) throw SimError("the model has no joint " + arm.joints[k]);
    if (k == 0) base_body_ = m_->body_parentid[m_->jnt_bodyid[j]];
    qpos_.push_back(m_->jnt_qposadr[j]);
    dofs_.push_back(m_->jnt_dofadr[j]);
    limits_.lo[k] = m_->jnt_range[2 * j];
    limits_.hi[k] = m_->jnt_range[2 * j + 1];
    limits_.max_speed[k] = arm.max_speed[k];
  }
  const int home = mj_name2id(m_, mjOBJ_KEY, arm.home_key.c_str());
  for (int k = 0; k < dof_; ++k) {
    home_[k] = home >= 0 ? m_->key_qpos[home * m_->nq + qpos_[k]] : m_->qpos0[qpos_[k]];
  }
  capsules_ = ArmCapsules(m_, arm);
  jac_.resize(3 * m_->nv);
  jac_rot_.resize(3 * m_->nv);
  SetQ(home_);
}

std::vector<ArmCapsule> ArmCapsules(const mjModel* m, const scene::ArmDescription& arm) {
  const int dof = static_cast<int>(arm.joints.size());
  std::vector<ArmCapsule> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const int body = m->geom_bodyid[g];
    const char* bname = mj_id2name(m, mjOBJ_BODY, body);
    if (bname == nullptr) continue;
    const std::string b(bname);
    int link = 0;
    const auto chain = std::find(arm.links.begin(), arm.links.end(), b);
    if (chain != arm.links.end()) {
      link = 1 + static_cast<int>(chain - arm.links.begin());  // 1..7 in chain order
    } else if (b.rfind(arm.finger_prefix, 0) == 0) {
      link = dof + 1;
    } else if (b == arm.hand) {
      link = dof;  // the hand turns with the last link
    } else {
      continue;  // the base is static; objects are not the arm
    }
    if (m->geom_type[g] != mjGEOM_CAPSULE && m->geom_type[g] != mjGEOM_CYLINDER) continue;
    ArmCapsule c;
    c.body = body;
    c.link = link;
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    c.name = gname ? gname : b;
    c.radius = m->geom_size[3 * g];
    // a cylinder becomes a capsule whose rounded ends reach half a radius past its flat ends
    const double half = m->geom_type[g] == mjGEOM_CYLINDER
                            ? std::max(0.0, m->geom_size[3 * g + 1] - 0.5 * c.radius)
                            : m->geom_size[3 * g + 1];
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    const Eigen::Vector3d axis(mat[2], mat[5], mat[8]);
    const Eigen::Vector3d centre = Vec(m->geom_pos + 3 * g);
    c.a_B = centre - half * axis;
    c.b_B = centre + half * axis;
    out.push_back(c);
  }
  return out;
}

std::vector<HandPart> HandPartsAtHome(const mjModel* m, const mjData* d, const scene::ArmDescription& arm) {
  std::vector<HandPart> parts;
  const int tool = mj_name2id(m, mjOBJ_SITE, arm.tool_site.c_str());
  if (tool < 0) return parts;
  const Eigen::Vector3d p(d->site_xpos[3 * tool], d->site_xpos[3 * tool + 1], d->site_xpos[3 * tool + 2]);
  // the approach (the site's z) turned level
  Eigen::Vector3d forward(d->site_xmat[9 * tool + 2], d->site_xmat[9 * tool + 5], 0.0);
  if (forward.norm() < 1e-6) return parts;
  forward.normalize();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), left = up.cross(forward);
  const int dof = static_cast<int>(arm.joints.size());
  for (const ArmCapsule& c : ArmCapsules(m, arm)) {
    if (c.link < dof - 1) continue;
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * c.body);
    const Eigen::Vector3d origin(d->xpos[3 * c.body], d->xpos[3 * c.body + 1], d->xpos[3 * c.body + 2]);
    auto in_tool = [&](const Eigen::Vector3d& x_B) {
      const Eigen::Vector3d r = origin + R * x_B - p;
      return std::array<double, 3>{r.dot(forward), r.dot(left), r.dot(up)};
    };
    parts.push_back({c.name, in_tool(c.a_B), in_tool(c.b_B), c.radius, c.link > dof});
  }
  return parts;
}

ArmVector ToArmVector(const std::vector<double>& q) {
  ArmVector v = ArmVector::Zero();
  for (size_t k = 0; k < q.size() && k < static_cast<size_t>(kArmDof); ++k) v[static_cast<int>(k)] = q[k];
  return v;
}

ArmKinematics::~ArmKinematics() {
  if (d_ != nullptr) mj_deleteData(d_);
}

void ArmKinematics::SyncPositions(const World& world) {
  std::copy(world.data()->qpos, world.data()->qpos + m_->nq, d_->qpos);
  for (int k = 0; k < dof_; ++k) d_->qpos[qpos_[k]] = q_[k];
}

std::vector<double> ArmKinematics::HandPositions() const {
  std::vector<double> out;
  for (int j = 0; j < m_->njnt; ++j) {
    const int adr = m_->jnt_qposadr[j];
    if (m_->jnt_type[j] == mjJNT_FREE || m_->jnt_type[j] == mjJNT_BALL) continue;
    if (std::find(qpos_.begin(), qpos_.end(), adr) != qpos_.end()) continue;
    out.push_back(d_->qpos[adr]);
  }
  return out;
}

void ArmKinematics::SetQ(const ArmVector& q) {
  q_ = q;
  for (int k = 0; k < dof_; ++k) d_->qpos[qpos_[k]] = q[k];
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
}

Eigen::Vector3d ArmKinematics::ToolPosition() const { return Vec(d_->site_xpos + 3 * tcp_site_); }

Eigen::Matrix3d ArmKinematics::ToolRotation() const { return Mat(d_->site_xmat + 9 * tcp_site_); }

Eigen::Vector3d ArmKinematics::BasePosition() const { return Vec(d_->xpos + 3 * base_body_); }

Eigen::Matrix<double, 6, kArmDof> ArmKinematics::ToolJacobian() const {
  std::vector<mjtNum>& jr = jac_rot_;
  mj_jacSite(m_, d_, jac_.data(), jr.data(), tcp_site_);
  Eigen::Matrix<double, 6, kArmDof> j = Eigen::Matrix<double, 6, kArmDof>::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < dof_; ++k) {
      j(r, k) = jac_[r * m_->nv + dofs_[k]];
      j(r + 3, k) = jr[r * m_->nv + dofs_[k]];
    }
  }
  return j;
}

ArmJacobian ArmKinematics::PointJacobian(int body, const Eigen::Vector3d& p_W) const {
  const mjtNum point[3] = {p_W.x(), p_W.y(), p_W.z()};
  mj_jac(m_, d_, jac_.data(), nullptr, point, body);
  ArmJacobian j = ArmJacobian::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < dof_; ++k) j(r, k) = jac_[r * m_->nv + dofs_[k]];
  }
  return j;
}

void ArmKinematics::CapsuleWorld(const ArmCapsule& c, Eigen::Vector3d* a_W,
                                 Eigen::Vector3d* b_W) const {
  const Eigen::Matrix3d R = Mat(d_->xmat + 9 * c.body);
  const Eigen::Vector3d p = Vec(d_->xpos + 3 * c.body);
  *a_W = p + R * c.a_B;
  *b_W = p + R * c.b_B;
}

namespace {

// The area of the convex hull of the points' horizontal positions (monotone chain).
double HullArea(std::vector<Eigen::Vector3d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector3d> h(2 * p.size() + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) area += h[i].x() * h[i + 1].y() - h[i + 1].x() * h[i].y();
  return 0.5 * std::abs(area);
}

// The upright box of least area (turned every 3 degrees) about a band's points, from z0 to z1,
// when it fits the section closely (within a tenth of its area) and is smaller than the
// capsule of radius r: a scanned box, not a mug's body and handle, whose box corners reach where
// neither is.
std::optional<ObstacleShape> TightBox(const std::vector<Eigen::Vector3d>& in, double r, double z0, double z1) {
  double best_area = 1e18, best_angle = 0.0;
  Eigen::Vector4d best_extent = Eigen::Vector4d::Zero();  // u0, u1, v0, v1
  for (int k = 0; k < 30; ++k) {
    const double a = 0.5 * M_PI * k / 30.0;
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), w(-std::sin(a), std::cos(a));
    Eigen::Vector4d e(1e9, -1e9, 1e9, -1e9);
    for (const Eigen::Vector3d& p : in) {
      const double pu = u.dot(p.head<2>()), pw = w.dot(p.head<2>());
      e = Eigen::Vector4d(std::min(e[0], pu), std::max(e[1], pu), std::min(e[2], pw), std::max(e[3], pw));
    }
    const double area = (e[1] - e[0]) * (e[3] - e[2]);
    if (area < best_area - 1e-12) best_area = area, best_angle = a, best_extent = e;
  }
  if (best_area >= M_PI * r * r || best_area > 1.1 * HullArea(in)) return std::nullopt;
  const Eigen::Vector2d u(std::cos(best_angle), std::sin(best_angle));
  const Eigen::Vector2d w(-std::sin(best_angle), std::cos(best_angle));
  const Eigen::Vector2d mid =
      0.5 * (best_extent[0] + best_extent[1]) * u + 0.5 * (best_extent[2] + best_extent[3]) * w;
  ObstacleShape box;
  box.kind = ObstacleShape::Kind::kBox;
  box.a_W = Eigen::Vector3d(mid.x(), mid.y(), 0.5 * (z0 + z1));
  box.R_WB = Eigen::Matrix3d::Identity();
  box.R_WB.col(0) << u.x(), u.y(), 0.0;
  box.R_WB.col(1) << w.x(), w.y(), 0.0;
  box.half = Eigen::Vector3d(0.5 * (best_extent[1] - best_extent[0]), 0.5 * (best_extent[3] - best_extent[2]),
                             0.5 * (z1 - z0));
  return box;
}

// A mesh geom (its vertices: the hull the scene loader exported) as a stack of vertical
// shapes, one per height band, each holding the hull's cross-sections in its band: a capsule
// (its axis at the centre of the band's horizontal extent, its radius the farthest point from
// that axis, the segment spanning the band; its caps reach beyond) or the band's TightBox. A
// bottle becomes a wide body and a thin neck, a scanned box a box, not the ball of MuJoCo's
// bounding sphere.
std::vector<ObstacleShape> MeshSlices(const mjModel* m, int g, const Eigen::Matrix3d& R, const Eigen::Vector3d& c,
                                      const std::string& name) {
  constexpr int kBands = 6;
  const int mesh = m->geom_dataid[g];
  const int first = m->mesh_vertadr[mesh], count = m->mesh_vertnum[mesh];
  std::vector<Eigen::Vector3d> v;
  v.reserve(count);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < count; ++i) {
    const float* p = m->mesh_vert + 3 * (first + i);
    v.push_back(c + R * Eigen::Vector3d(p[0], p[1], p[2]));
    lo = std::min(lo, v.back().z());
    hi = std::max(hi, v.back().z());
  }
  const double band = std::max(1e-6, (hi - lo) / kBands);
  std::vector<ObstacleShape> out;
  for (int b = 0; b < kBands; ++b) {
    const double z0 = lo + b * band, z1 = b + 1 == kBands ? hi : z0 + band;
    // the hull's extreme points in the band: its vertices there, and where its edges cross
    // the band's two planes
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    std::vector<Eigen::Vector3d> in;
    auto take = [&](const Eigen::Vector3d& p) {
      in.push_back(p);
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    };
    for (const Eigen::Vector3d& p : v) {
      if (p.z() >= z0 && p.z() <= z1) take(p);
    }
    for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
      const int* face = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = v[face[k]];
        const Eigen::Vector3d& q = v[face[(k + 1) % 3]];
        for (double z : {z0, z1}) {
          if ((p.z() - z) * (q.z() - z) < 0.0) take(p + (q - p) * ((z - p.z()) / (q.z() - p.z())));
        }
      }
    }
    if (in.empty()) continue;
    const double ax = 0.5 * (x0 + x1), ay = 0.5 * (y0 + y1);
    double r = 0.0;
    for (const Eigen::Vector3d& p : in) r = std::max(r, std::hypot(p.x() - ax, p.y() - ay));
    std::optional<ObstacleShape> s = TightBox(in, r, z0, z1);
    if (!s) {
      s.emplace();
      s->kind = ObstacleShape::Kind::kCapsule;
      s->radius = r;
      s->a_W = Eigen::Vector3d(ax, ay, z0);
      s->b_W = Eigen::Vector3d(ax, ay, z1);
    }
    s->name = name;
    out.push_back(*s);
  }
  return out;
}

}  // namespace

std::vector<ObstacleShape> ArmKinematics::Obstacles(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::vector<ObstacleShape> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const int body = m->geom_bodyid[g];
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    ObstacleShape s;
    s.name = gname ? gname : "";
    if (m->geom_type[g] == mjGEOM_PLANE && body == 0) {
      s.kind = ObstacleShape::Kind::kPlane;
      s.height = d->geom_xpos[3 * g + 2];
      out.push_back(s);
      continue;
    }
    // movable objects only: bodies with a free joint
    const int jnt = m->body_jntadr[body];
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) continue;
    const Eigen::Matrix3d R = Mat(d->geom_xmat + 9 * g);
    const Eigen::Vector3d c = Vec(d->geom_xpos + 3 * g);
    const double* size = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        s.kind = ObstacleShape::Kind::kBox;
        s.a_W = c;
        s.R_WB = R;
        s.half = Eigen::Vector3d(size[0], size[1], size[2]);
        break;
      case mjGEOM_CYLINDER:
      case mjGEOM_CAPSULE:
        s.kind = ObstacleShape::Kind::kCapsule;
        s.radius = size[0];
        s.a_W = c - size[1] * R.col(2);
        s.b_W = c + size[1] * R.col(2);
        break;
      case mjGEOM_MESH:
        // a mesh by its shape: vertical capsules fitted to its cross-section by height
        for (const ObstacleShape& slice : MeshSlices(m, g, R, c, s.name)) out.push_back(slice);
        continue;
      default: {
        // others: MuJoCo's bounding sphere
        s.kind = ObstacleShape::Kind::kCapsule;
        s.radius = m->geom_rbound[g];
        s.a_W = c;
        s.b_W = c;
      }
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace qtree::sim
