// Tests for export.
// A plan's moves executed again and sampled: the rate held, the phases in order, the joints in
// their ranges and following their targets, the fingers closed on the object while carrying, the arm home at
// each move's end; the CSV and the JSON the same numbers; the same bytes twice; bad rates refused.
#include "api/export.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "api/plan.h"
#include "common/error.h"
#include "common/files.h"
#include "motion/relocation.h"
#include "sim/world.h"
#include "test_util.h"

namespace qtree::api {
namespace {

namespace fs = std::filesystem;
using qtree::testing::DataPath;
using qtree::testing::TempDir;

// The position of a phase in a move.
int PhaseOrder(const std::string& name) {
  const std::vector<std::string> order = {"approach", "grasp", "lift", "carry", "place", "retreat", "home"};
  return static_cast<int>(std::find(order.begin(), order.end(), name) - order.begin());
}

TEST(Export, EachMoveIsSampledAtTheRateWithItsPhasesJointsAndFingers) {
  const std::string scene_path = DataPath("scenes/free_test.yaml");
  const Scene scene = Scene::Load(scene_path);
  PlanOptions po;
  po.quiet = true;
  const PlanResult plan = Plan(Problem::OfScene(scene), po);
  ASSERT_TRUE(plan.found);
  const std::string dir = TempDir("export");
  WriteText(dir + "/plan.json", plan.ToJson());
  TrajectoryOptions options;
  options.rate = 50;
  options.quiet = true;
  const TrajectoryResult r = ExportTrajectory(scene, dir + "/plan.json", dir + "/out", options);
  EXPECT_EQ(r.moves, static_cast<int>(plan.sequence.size()));
  const auto json = nlohmann::json::parse(ReadFile(r.json));
  ASSERT_EQ(json.at("moves").size(), plan.sequence.size());
  EXPECT_EQ(json.at("sequence").get<std::vector<std::string>>(), plan.sequence);

  const sim::World world(scene.spec());
  const mjModel* m = world.model();
  const scene::ArmDescription& arm = world.arm();
  const std::vector<std::string> joints = json.at("joints");
  ASSERT_EQ(joints, arm.joints);
  const std::vector<double> home = world.ArmQ();  // the scene starts at the arm's home
  int samples = 0;
  for (size_t k = 0; k < plan.sequence.size(); ++k) {
    const auto& move = json.at("moves")[k];
    EXPECT_EQ(move.at("object"), plan.sequence[k]);
    const auto& s = move.at("samples");
    ASSERT_GT(s.size(), 100u);
    samples += static_cast<int>(s.size());
    int phase = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      const double t = s[i].at("t");
      if (i > 0) {
        // one sample every 1/50 s, each at the first physics step at or after its time
        EXPECT_NEAR(t - s[i - 1].at("t").get<double>(), 0.02, 0.0021) << "move " << k << " sample " << i;
      }
      const int p = PhaseOrder(s[i].at("phase"));
      EXPECT_GE(p, phase) << "the phases in order";
      phase = p;
      const std::vector<double> q = s[i].at("q"), target = s[i].at("target");
      const std::vector<double> finger_target = s[i].at("finger_target");
      for (size_t j = 0; j < joints.size(); ++j) {
        const int id = mj_name2id(m, mjOBJ_JOINT, joints[j].c_str());
        if (m->jnt_limited[id]) {
          EXPECT_GE(q[j], m->jnt_range[2 * id] - 1e-3);
          EXPECT_LE(q[j], m->jnt_range[2 * id + 1] + 1e-3);
        }
        EXPECT_NEAR(q[j], target[j], 0.1) << "the servo follows its target";
      }
      const std::string name = s[i].at("phase");
      if (name == "approach") EXPECT_EQ(finger_target[0], 0.0);
      if (name == "carry") {
        // closed on the object (the drives held where they met it, short of fully closed)
        EXPECT_GT(finger_target[0], 0.1);
        EXPECT_LE(finger_target[0], arm.finger_close + 1e-6);
      }
    }
    EXPECT_EQ(s.back().at("phase"), "home");
    const std::vector<double> q_end = s.back().at("q");
    for (size_t j = 0; j < joints.size(); ++j) EXPECT_NEAR(q_end[j], home[j], 0.05) << "home after move " << k;
  }
  EXPECT_EQ(r.samples, samples);

  // the CSV: a header and a row per sample, the JSON's numbers
  std::istringstream csv(ReadFile(r.csv));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header.rfind("move,object,phase,t,q_" + joints[0] + ",", 0), 0u);
  int rows = 1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, samples);
  const auto& s0 = json.at("moves")[0].at("samples")[0];
  std::ostringstream expected;
  expected << "1," << plan.sequence[0] << "," << s0.at("phase").get<std::string>() << ",";
  EXPECT_EQ(first.rfind(expected.str(), 0), 0u) << first;
  const double q0 = std::stod(first.substr(first.find(',', expected.str().size()) + 1));
  EXPECT_NEAR(q0, s0.at("q")[0].get<double>(), 1e-6);

  // the same plan and rate: the same bytes
  const TrajectoryResult again = ExportTrajectory(scene, dir + "/plan.json", dir + "/again", options);
  EXPECT_EQ(ReadFile(again.json), ReadFile(r.json));
  EXPECT_EQ(ReadFile(again.csv), ReadFile(r.csv));
}

TEST(Export, ABadRateIsRefusedAndNothingWritten) {
  const Scene scene = Scene::Load(DataPath("scenes/free_test.yaml"));
  const std::string dir = TempDir("export_bad");
  TrajectoryOptions options;
  for (const double rate : {0.0, -5.0, 1000.0}) {
    options.rate = rate;
    try {
      ExportTrajectory(scene, dir + "/no_plan.json", dir + "/out", options);
      ADD_FAILURE() << "rate " << rate << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--rate"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

}  // namespace
}  // namespace qtree::api
