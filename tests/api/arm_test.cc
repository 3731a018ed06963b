// Tests for arm.
#include "api/arm.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"
#include "test_util.h"

namespace qtree::api {
namespace {

using qtree::testing::DataPath;
using qtree::testing::ReadText;
using qtree::testing::TempDir;
using qtree::testing::WriteFile;

TEST(CheckArm, MapsEachBundledArmsBandAroundTheReachItsDescriptionStates) {
  for (const std::string arm : {"j2s7s300", "panda"}) {
    const ArmReport r = CheckArm(DataPath("mjcf/" + arm + ".yaml"));
    ASSERT_EQ(r.reach.rows.size(), 15u) << arm;  // 3 heights x 5 headings
    EXPECT_LE(r.reach.lo, r.stated_reach[0]) << arm;
    EXPECT_GE(r.reach.hi, r.stated_reach[1]) << arm;
    for (const sim::ReachBand::Row& row : r.reach.rows) {
      if (row.heading != 0.0) continue;
      // the radial walk ends on the arm itself, out of reach past the band
      EXPECT_FALSE(row.stop_out.empty()) << arm << " " << row.height;
      EXPECT_LT(row.hi, 1.05) << arm << " " << row.height;
    }
  }
  // the arms differ where it was measured: the Panda's band is narrower than the Jaco2's
  const ArmReport jaco = CheckArm(DataPath("mjcf/j2s7s300.yaml")), panda = CheckArm(DataPath("mjcf/panda.yaml"));
  EXPECT_GT(jaco.reach.hi, panda.reach.hi + 0.03);
  EXPECT_LT(jaco.reach.lo, panda.reach.lo);
}

TEST(CheckArm, RefusesAReachPastTheMeasuredBandAtItsLine) {
  const std::string dir = TempDir("arm_reach");
  std::string text = ReadText(DataPath("mjcf/j2s7s300.yaml"));
  text.replace(text.find("mjcf: j2s7s300.xml"), 18, "mjcf: " + DataPath("mjcf/j2s7s300.xml"));
  text.replace(text.find("reach: [0.50, 0.95]"), 19, "reach: [0.50, 1.20]");
  const std::string path = WriteFile(dir + "/far.yaml", text);
  try {
    CheckArm(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, path);
    EXPECT_GT(e.problems()[0].line, 0);
    EXPECT_NE(std::string(e.what()).find("reach: expected within the band measured, 0.48 .. 0.97 m"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace qtree::api
