// Tests for j2s7s300.xml.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <fstream>
#include <sstream>

#include "common/rng.h"
#include "sim/world.h"
#include "test_util.h"

namespace qtree {
namespace {

// One classic DH transform: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Matrix4d Dh(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
               sa = std::sin(alpha);
  Eigen::Matrix4d t;
  t << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return t;
}

// Forward kinematics of the tool centre from the controller's published DH table (jaco2.md):
// base Rx(pi), d = [-D1, 0, -(D2+D3), -e2, -(D4+D5), 0, -(D6+D7)], alpha = pi/2 ... pi,
// theta = s * q_DH with s = [-1, 1, ...] and q_DH = [pi - q1, q2, ..., q7]. The end-effector
// frame is DH frame 7 turned by Rz(pi/2) (joint 7's offset); the tool centre is 17.5 mm
// further along its approach axis (the model's `tcp` site, between the fingertips).
Eigen::Matrix4d DhToolCentre(const double* q) {
  const double D1 = 0.2755, D2 = 0.205, D3 = 0.205, D4 = 0.2073, D5 = 0.1038, D6 = 0.1038,
               D7 = 0.160, e2 = 0.0098;
  const double d[7] = {-D1, 0, -(D2 + D3), -e2, -(D4 + D5), 0, -(D6 + D7)};
  const double alpha[7] = {M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2, M_PI};
  const double s[7] = {-1, 1, 1, 1, 1, 1, 1};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int i = 0; i < 7; ++i) {
    const double q_dh = i == 0 ? M_PI - q[0] : q[i];
    t = t * Dh(s[i] * q_dh, d[i], 0.0, alpha[i]);
  }
  Eigen::Matrix4d tool = Eigen::Matrix4d::Identity();
  tool.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tool(2, 3) = 0.0175;
  return t * tool;
}

using qtree::testing::ReadText;

class ArmModelTest : public ::testing::Test {
 protected:
  ArmModelTest() : world_(scene::ComposedModel{ReadText(scene::ArmModelPath()), {}, {}}) {}
  sim::World world_;
};

TEST_F(ArmModelTest, HasSevenLimitedJointsWithPublishedRanges) {
  const mjModel* m = world_.model();
  const double lo[7] = {-2 * M_PI, 0.8203, -2 * M_PI, 0.5236, -2 * M_PI, 1.1345, -2 * M_PI};
  const double hi[7] = {2 * M_PI, 5.4629, 2 * M_PI, 5.7596, 2 * M_PI, 5.1487, 2 * M_PI};
  for (int k = 0; k < 7; ++k) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(k + 1)).c_str());
    ASSERT_GE(j, 0);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j], lo[k], 1e-4) << "joint " << k + 1;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], hi[k], 1e-4) << "joint " << k + 1;
  }
  EXPECT_EQ(m->nu, 10);  // 7 arm servos and 3 finger servos
}

TEST_F(ArmModelTest, TotalMassMatchesPublishedFigure) {
  const mjModel* m = world_.model();
  double total = 0.0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  EXPECT_NEAR(total, 5.56, 0.05);
}

TEST_F(ArmModelTest, ToolCentreMatchesIndependentDhKinematics) {
  const mjModel* m = world_.model();
  mjData* d = world_.mutable_data();
  const int tcp = mj_name2id(m, mjOBJ_SITE, "tcp");
  ASSERT_GE(tcp, 0);
  Rng rng(20261213);
  double worst_mm = 0.0, worst_deg = 0.0;
  for (int sample = 0; sample < 200; ++sample) {
    double q[7];
    for (int k = 0; k < 7; ++k) {
      q[k] = rng.Uniform(m->jnt_range[2 * k], m->jnt_range[2 * k + 1]);
      d->qpos[world_.arm_qpos()[k]] = q[k];
    }
    mj_kinematics(m, d);
    const Eigen::Matrix4d t = DhToolCentre(q);
    const Eigen::Vector3d p(d->site_xpos[3 * tcp], d->site_xpos[3 * tcp + 1],
                            d->site_xpos[3 * tcp + 2]);
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) r(a, b) = d->site_xmat[9 * tcp + 3 * a + b];
    }
    const double err_mm = (p - t.block<3, 1>(0, 3)).norm() * 1e3;
    const double err_deg =
        Eigen::AngleAxisd(t.block<3, 3>(0, 0).transpose() * r).angle() * 180.0 / M_PI;
    worst_mm = std::max(worst_mm, err_mm);
    worst_deg = std::max(worst_deg, err_deg);
  }
  EXPECT_LT(worst_mm, 1.0);
  EXPECT_LT(worst_deg, 0.5);
}

TEST_F(ArmModelTest, HomeIsClearOfTableAndSelf) {
  world_.ResetHome();
  const mjData* d = world_.data();
  const mjModel* m = world_.model();
  // every link above the base's top (raised clear of a table at the base's height)
  for (int b = 2; b < m->nbody; ++b) EXPECT_GT(d->xpos[3 * b + 2], 0.15) << mj_id2name(m, mjOBJ_BODY, b);
  EXPECT_EQ(d->ncon, 0);
  // and the servos hold it: after 2 s with bias compensation, within 0.01 rad of home
  world_.Step(1000);
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(d->qpos[world_.arm_qpos()[k]], m->key_qpos[world_.arm_qpos()[k]], 0.01);
  }
}

}  // namespace
}  // namespace qtree
