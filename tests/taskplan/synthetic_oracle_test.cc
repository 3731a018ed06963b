// Tests for synthetic_oracle.
#include "taskplan/synthetic_oracle.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

using qtree::testing::TempDir;
using qtree::testing::WriteFile;

const char* kIssueExample = R"(target: T
objects: [O1, O2, O3, O4, O5]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2], [O4, O5]]
  T:  [[O3]]
)";

SyntheticOracle Load(const std::string& text) {
  return SyntheticOracle::FromFile(WriteFile(TempDir("synth") + "/s.yaml", text));
}

TEST(SyntheticOracle, AnswersFromAccessSets) {
  SyntheticOracle o = Load(kIssueExample);
  EXPECT_TRUE(o.Ask({}, "O1").feasible);
  EXPECT_FALSE(o.Ask({}, "O2").feasible);
  EXPECT_TRUE(o.Ask({"O1"}, "O2").feasible);
  EXPECT_TRUE(o.Ask({"O1", "O2"}, "O3").feasible);
  EXPECT_TRUE(o.Ask({"O1", "O2", "O3"}, "T").feasible);
  // feasibility depends on the set, not the order
  EXPECT_EQ(o.Ask({"O2", "O1"}, "O3").feasible, o.Ask({"O1", "O2"}, "O3").feasible);
}

TEST(SyntheticOracle, BlockersAreTheMissingMembersOfEachSet) {
  SyntheticOracle o = Load(kIssueExample);
  const Answer a = o.Ask({"O4"}, "O3");
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(a.reason, "occluded");
  const std::vector<std::vector<std::string>> expected = {{"O2"}, {"O5"}};
  EXPECT_EQ(a.blockers, expected);
  // an object never listed in access can never be relocated: no blockers
  const Answer never = o.Ask({}, "O4");
  EXPECT_FALSE(never.feasible);
  EXPECT_EQ(never.reason, "never_relocatable");
  EXPECT_TRUE(never.blockers.empty());
}

TEST(SyntheticOracle, RefusesUnknownNamesAndAMissingTargetWithLines) {
  try {
    Load("target: T\nobjects: [A, B]\naccess:\n  A: [[]]\n  B: [[Z]]\n");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_EQ(e.problems()[0].line, 5);
    EXPECT_NE(e.problems()[0].message.find("unknown object 'Z'"), std::string::npos);
    EXPECT_NE(e.problems()[1].message.find("target 'T' is missing"), std::string::npos);
  }
  EXPECT_THROW(Load("target: T\nobjects: [A, A]\naccess:\n  T: [[A]]\n"), InputError);
  EXPECT_THROW(Load("target: T\nobjects: [A]\naccess:\n  T: [[A]]\n  Q: [[]]\n"), InputError);
  EXPECT_THROW(Load("target: T\nobjects: [A\n"), InputError);
}

TEST(SyntheticOracle, AcceptsCycles) {
  SyntheticOracle o = Load("target: T\nobjects: [A, B]\naccess:\n  A: [[B]]\n  B: [[A]]\n  T: [[A]]\n");
  EXPECT_FALSE(o.Ask({}, "A").feasible);
  EXPECT_FALSE(o.Ask({}, "T").feasible);
}

}  // namespace
}  // namespace qtree::taskplan
