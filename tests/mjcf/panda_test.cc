// Tests for panda.xml and its description panda.yaml, against Franka's published figures
// (shared/reference/panda.md).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>

#include "common/rng.h"
#include "scene/arm_description.h"
#include "sim/arm_check.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"
#include "test_util.h"

namespace qtree {
namespace {

using qtree::testing::DataPath;
using qtree::testing::ReadText;

// One modified (Craig) DH transform, as Franka's table is written: Rx(alpha) Tx(a) Rz(theta) Tz(d).
Eigen::Matrix4d ModifiedDh(double a, double d, double alpha, double theta) {
  Eigen::Matrix4d rx = Eigen::Matrix4d::Identity(), tx = Eigen::Matrix4d::Identity(),
                  rz = Eigen::Matrix4d::Identity(), tz = Eigen::Matrix4d::Identity();
  rx.block<3, 3>(0, 0) = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tx(0, 3) = a;
  rz.block<3, 3>(0, 0) = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tz(2, 3) = d;
  return rx * tx * rz * tz;
}

// The tool centre from the DH table: the seven joints, the flange 0.107 m out, the hand turned
// -pi/4 about z on it, the tool centre 0.1034 m along the hand's z.
Eigen::Matrix4d DhToolCentre(const double* q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) t = t * ModifiedDh(a[i], d[i], alpha[i], q[i]);
  t = t * ModifiedDh(0, 0.107, 0, 0) * ModifiedDh(0, 0, 0, -M_PI / 4) * ModifiedDh(0, 0.1034, 0, 0);
  return t;
}

class PandaTest : public ::testing::Test {
 protected:
  PandaTest()
      : arm_(std::make_shared<const scene::ArmDescription>(scene::LoadArmDescription(DataPath("mjcf/panda.yaml")))),
        world_(scene::ComposedModel{ReadText(DataPath("mjcf/panda.xml")), {}, {}, arm_}) {}
  std::shared_ptr<const scene::ArmDescription> arm_;
  sim::World world_;
};

TEST_F(PandaTest, ItsDescriptionPassesTheCheckWithFrankasLimitsAndSpeeds) {
  const sim::ArmCheckReport r = sim::CheckArmModel(*arm_);
  ASSERT_EQ(r.joints.size(), 7u);
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(r.joints[k].lo, lo[k], 1e-9) << k;
    EXPECT_NEAR(r.joints[k].hi, hi[k], 1e-9) << k;
    EXPECT_NEAR(r.joints[k].max_speed, k < 4 ? 2.175 : 2.61, 1e-12) << k;
    EXPECT_GE(r.joints[k].capsules, 1) << k;
  }
  EXPECT_NEAR(r.max_width, 0.075, 1e-12);
  EXPECT_EQ(world_.arm().name, "panda");
  EXPECT_EQ(world_.arm_qpos().size(), 7u);  // the world read its joints from the description
}

TEST_F(PandaTest, ToolCentreMatchesTheDhTableToATenthOfAMillimetre) {
  const mjModel* m = world_.model();
  mjData* d = world_.mutable_data();
  sim::ArmKinematics kin(world_);  // the kinematics qtree plans with, on the described arm
  Rng rng(20261224);
  double worst_mm = 0.0, worst_deg = 0.0, worst_kin_mm = 0.0;
  for (int sample = 0; sample < 200; ++sample) {
    double q[7];
    sim::ArmVector v;
    for (int k = 0; k < 7; ++k) {
      q[k] = rng.Uniform(kin.limits().lo[k], kin.limits().hi[k]);
      v[k] = q[k];
      d->qpos[world_.arm_qpos()[k]] = q[k];
    }
    mj_kinematics(m, d);
    const Eigen::Matrix4d t = DhToolCentre(q);
    const int tcp = mj_name2id(m, mjOBJ_SITE, "panda_tcp");
    const Eigen::Vector3d p(d->site_xpos[3 * tcp], d->site_xpos[3 * tcp + 1], d->site_xpos[3 * tcp + 2]);
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) r(a, b) = d->site_xmat[9 * tcp + 3 * a + b];
    }
    worst_mm = std::max(worst_mm, (p - t.block<3, 1>(0, 3)).norm() * 1e3);
    // the site's z is the hand's approach (the DH frame's z); its x the fingers' line (the hand's y)
    worst_deg = std::max(worst_deg, std::acos(std::clamp(r.col(2).dot(t.block<3, 1>(0, 2)), -1.0, 1.0)) * 180 / M_PI);
    worst_deg = std::max(worst_deg, std::acos(std::clamp(r.col(0).dot(t.block<3, 1>(0, 1)), -1.0, 1.0)) * 180 / M_PI);
    kin.SetQ(v);
    worst_kin_mm = std::max(worst_kin_mm, (kin.ToolPosition() - t.block<3, 1>(0, 3)).norm() * 1e3);
  }
  EXPECT_LE(worst_mm, 0.1);
  EXPECT_LE(worst_kin_mm, 0.1);
  EXPECT_LT(worst_deg, 0.01);
}

TEST_F(PandaTest, TheHandOpensEightyMillimetresAndHomeTouchesNothing) {
  const mjModel* m = world_.model();
  const int left = mj_name2id(m, mjOBJ_JOINT, "panda_finger_joint1");
  ASSERT_GE(left, 0);
  EXPECT_NEAR(2 * (m->jnt_range[2 * left + 1] - m->jnt_range[2 * left]), 0.08, 1e-12);
  // the pads' inner faces: 80 mm apart open (0, as the Jaco2's fingers), touching closed
  const int pad_l = mj_name2id(m, mjOBJ_GEOM, "panda_finger_left_col"), pad_r = mj_name2id(m, mjOBJ_GEOM, "panda_finger_right_col");
  const int right = mj_name2id(m, mjOBJ_JOINT, "panda_finger_joint2");
  for (const double q : {0.0, 0.04}) {
    world_.ResetHome();
    world_.mutable_data()->qpos[m->jnt_qposadr[left]] = q;
    world_.mutable_data()->qpos[m->jnt_qposadr[right]] = q;
    mj_kinematics(m, world_.mutable_data());
    const double* a = world_.data()->geom_xpos + 3 * pad_l;
    const double* b = world_.data()->geom_xpos + 3 * pad_r;
    const double gap = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])) -
                       m->geom_size[3 * pad_l] - m->geom_size[3 * pad_r];
    EXPECT_NEAR(gap, 0.08 - 2 * q, 1e-9) << q;
  }
  world_.ResetHome();
  mj_forward(m, world_.mutable_data());
  EXPECT_EQ(world_.data()->ncon, 0);  // home: no part of the arm touches another
  // a second of holding home under gravity: the servos keep it within a degree
  world_.Step(500);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(world_.data()->qpos[world_.arm_qpos()[k]], m->key_qpos[world_.arm_qpos()[k]], 0.02) << k;
  }
}

}  // namespace
}  // namespace qtree
