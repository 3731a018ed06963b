// Tests for oracle.
#include "taskplan/oracle.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_util.h"

namespace qtree::taskplan {
namespace {

// A scripted oracle that counts how often the motion layer would really run.
class CountingOracle : public FeasibilityOracle {
 public:
  explicit CountingOracle(std::string hash = "h1") : hash_(std::move(hash)) {}
  std::vector<std::string> Obstacles() const override { return {"A", "B"}; }
  std::string Target() const override { return "T"; }
  std::string ContentHash() const override { return hash_; }
  int do_calls = 0;

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override {
    ++do_calls;
    Answer a;
    a.feasible = object == "A" || !relocated.empty();
    if (!a.feasible) {
      a.reason = "occluded";
      a.blockers = {{"A"}};
    }
    return a;
  }

 private:
  std::string hash_;
};

TEST(Oracle, CallsTheMotionLayerOncePerDistinctQuestion) {
  CountingOracle o;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(o.Ask({}, "A").feasible);
    EXPECT_FALSE(o.Ask({}, "B").feasible);
    EXPECT_TRUE(o.Ask({"A"}, "B").feasible);
  }
  EXPECT_EQ(o.do_calls, 3);
  EXPECT_EQ(o.computed_calls(), 3);
  EXPECT_EQ(o.distinct_queries(), 3);
  // the order of the sequence is part of the question
  o.Ask({"A", "B"}, "T");
  o.Ask({"B", "A"}, "T");
  EXPECT_EQ(o.do_calls, 5);
}

TEST(Oracle, PersistentCacheIsSharedAndStaleOnesAreRebuilt) {
  const std::string path = qtree::testing::TempDir("cache") + "/cache.json";
  {
    CountingOracle first;
    first.Ask({}, "B");
    first.Ask({"A"}, "B");
    first.SaveCache(path);
  }
  CountingOracle second;
  EXPECT_EQ(second.LoadCache(path), 2);
  const Answer b = second.Ask({}, "B");
  EXPECT_FALSE(b.feasible);
  EXPECT_EQ(b.blockers, (std::vector<std::vector<std::string>>{{"A"}}));
  second.Ask({"A"}, "B");
  EXPECT_EQ(second.do_calls, 0);  // both answered from the file
  // other content: ignored
  CountingOracle other("h2");
  EXPECT_EQ(other.LoadCache(path), 0);
  // corrupt: ignored, never trusted
  std::ofstream(path) << "{\"format\": \"qtree-oracle-cache\", \"version\": 1, \"content_hash\": \"h1\", \"answers\": [{\"seq";
  CountingOracle third;
  EXPECT_EQ(third.LoadCache(path), 0);
  third.Ask({}, "B");
  EXPECT_EQ(third.do_calls, 1);
}

}  // namespace
}  // namespace qtree::taskplan
