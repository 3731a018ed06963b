// Tests for physics_oracle.
#include "oracle/physics_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene_loader.h"
#include "taskplan/exact_solver.h"
#include "test_util.h"

namespace qtree::oracle {
namespace {

// The relocation options of the physics oracle, physics on or off.
motion::RelocationOptions OptionsOf(bool no_physics) {
  motion::RelocationOptions o;
  o.physics = !no_physics;
  return o;
}


using qtree::testing::DataPath;

// A batch answered on two worlds gives the same answers, records and counts as on one, even
// when a question needs a prefix that another question of the batch is computing.
TEST(PhysicsOracle, ABatchOnTwoWorldsAnswersAsOnOne) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  const std::vector<taskplan::Question> batch = {
      {{}, "B"}, {{}, "target"}, {{"B"}, "target"}, {{}, "B"}};
  std::vector<std::vector<taskplan::Answer>> answers;
  std::vector<std::vector<std::string>> outcomes;
  for (int threads : {1, 2}) {
    PhysicsOracle oracle(s, OptionsOf(/*no_physics=*/false), threads);
    answers.push_back(oracle.AskMany(batch));
    EXPECT_EQ(oracle.computed_calls(), 3) << threads;  // the repeated question is asked once
    std::vector<std::string> o;
    for (const auto& c : oracle.calls()) o.push_back(c.OutcomeName());
    outcomes.push_back(o);
    // the states reached agree: the world after B shows B at its slot in both
    std::string why;
    ASSERT_TRUE(oracle.ShowStateAfter({"B"}, &why)) << why;
  }
  ASSERT_EQ(answers[0].size(), 4u);
  EXPECT_EQ(answers[0], answers[1]);
  EXPECT_EQ(outcomes[0], outcomes[1]);
  EXPECT_TRUE(answers[0][0].feasible);   // B is free
  EXPECT_FALSE(answers[0][1].feasible);  // the target waits for B
  const auto& blockers = answers[0][1].blockers;
  EXPECT_NE(std::find(blockers.begin(), blockers.end(), std::vector<std::string>{"B"}), blockers.end());
  EXPECT_TRUE(answers[0][2].feasible);   // and is free after it
  EXPECT_EQ(answers[0][3], answers[0][0]);
}

}  // namespace
}  // namespace qtree::oracle

namespace qtree::oracle {
namespace {

// What the blocker-guided search assumes of the motion layer, tested where the bundled scenes
// reach (planning and STPIK check): monotonicity, one object at a time. At every feasible
// prefix P, is an object feasible after P still feasible after P and any other object feasible
// there? The old arc layout of scenario 2 (arc_n10) has two free objects beside its chain (O9
// and O10), and it is not: once O5 or O9 is set down in its slot, the carry of O10 to the next
// free slot runs into it, and O9's once O10 and O5 are; and a free object set down first in the
// slot the chain's O4 or O5 reaches round the base (on the left, 80 deg from them) leaves it only
// slots it cannot reach (O4 after O6, O3, O5, O9: O9 in that slot, O4 refused).
TEST(PhysicsOracle, TheArcLayoutBreaksMonotonicityWhereASetDownBlocksACarry) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/arc_n10.yaml"));
  PhysicsOracle oracle(s, OptionsOf(/*no_physics=*/true), 2);
  std::vector<std::string> objects = oracle.Obstacles();
  objects.push_back(oracle.Target());
  std::vector<std::string> broken;
  int checked = 0;
  std::function<void(const taskplan::Sequence&)> visit = [&](const taskplan::Sequence& prefix) {
    std::vector<taskplan::Question> batch;
    for (const std::string& x : objects) {
      if (std::find(prefix.begin(), prefix.end(), x) == prefix.end()) batch.push_back({prefix, x});
    }
    const std::vector<taskplan::Answer> here = oracle.AskMany(batch);
    for (size_t y = 0; y < batch.size(); ++y) {
      if (!here[y].feasible || batch[y].object == oracle.Target()) continue;
      taskplan::Sequence next = prefix;
      next.push_back(batch[y].object);
      for (size_t x = 0; x < batch.size(); ++x) {
        if (x == y || !here[x].feasible) continue;
        ++checked;
        if (!oracle.Ask(next, batch[x].object).feasible) {
          std::string p;
          for (const std::string& n : next) p += n + " ";
          broken.push_back(batch[x].object + " after " + p);
        }
      }
      visit(next);
    }
  };
  visit({});
  EXPECT_GT(checked, 5);
  EXPECT_EQ(broken, (std::vector<std::string>{"O10 after O6 O3 O5 ", "O9 after O6 O3 O5 O4 ", "O4 after O6 O3 O5 O9 ",
                                              "O10 after O6 O3 O9 ", "O9 after O6 O3 O10 O5 O4 ",
                                              "O4 after O6 O3 O10 O5 O9 ", "O10 after O6 O9 O3 O5 ",
                                              "O9 after O6 O10 O3 O5 ", "O5 after O6 O10 O3 O9 ",
                                              "O10 after O9 O6 O3 O5 ", "O9 after O10 O6 O3 O5 ",
                                              "O5 after O10 O6 O3 O9 "}));
}

}  // namespace
}  // namespace qtree::oracle

namespace qtree::oracle {
namespace {

scene::SceneSpec Scene(const char* name) {
  return scene::LoadScene(DataPath(std::string("scenes/") + name + ".yaml"));
}

// One change to a value, whatever its type.
void Change(double& x) { x = x * 1.5 + 0.01; }
void Change(int& x) { x += 1; }
void Change(uint64_t& x) { x += 1; }
void Change(bool& x) { x = !x; }
void Change(Eigen::Vector3d& x) { x.x() += 0.01; }
void Change(std::set<std::string>& x) { x.insert("B"); }

using Changes = std::vector<std::pair<std::string, std::function<void(motion::RelocationOptions&)>>>;

// One change per field the relocation options list (Fields), each field of a nested struct its
// own, named by its path ("stpik.rate").
template <class S>
struct ChangeEach {
  std::function<S&(motion::RelocationOptions&)> get;
  Changes* out;
  std::string prefix;
  template <class T>
  void operator()(const char* name, T S::*member, const char* /*help*/) {
    auto outer = get;
    if constexpr (std::is_class_v<T> && !std::is_same_v<T, Eigen::Vector3d> && !std::is_same_v<T, std::set<std::string>>) {
      ChangeEach<T> inner{[outer, member](motion::RelocationOptions& o) -> T& { return outer(o).*member; }, out,
                          prefix + name + "."};
      T::Fields(inner);
    } else {
      out->push_back({prefix + name, [outer, member](motion::RelocationOptions& o) { Change(outer(o).*member); }});
    }
  }
};

// The cache key covers every option: changing any one the options list, nested or not, gives
// another key (recording frames, which changes no answer, excepted), and a cache written under
// one set of options is not read under another.
TEST(PhysicsOracle, ACacheKeyChangesWithEveryOption) {
  const scene::SceneSpec s = Scene("free_test");
  const motion::RelocationOptions base = OptionsOf(/*no_physics=*/true);
  Changes changes;
  ChangeEach<motion::RelocationOptions> each{[](motion::RelocationOptions& o) -> motion::RelocationOptions& { return o; },
                                             &changes, ""};
  motion::RelocationOptions::Fields(each);
  // every field of the four structs, nested ones each on its own (the planner's hand is the
  // arm's description's, keyed with it)
  ASSERT_GE(changes.size(), 68u);
  const std::string key = PhysicsOracle(s, base).ContentHash();
  EXPECT_EQ(PhysicsOracle(s, base, 2).ContentHash(), key);  // threads change no answer
  std::map<std::string, std::string> by_key = {{key, "(the defaults)"}};
  for (const auto& [name, change] : changes) {
    motion::RelocationOptions o = base;
    change(o);
    const std::string changed = PhysicsOracle(s, o).ContentHash();
    if (name == "record_fps") {
      EXPECT_EQ(changed, key) << name;
      continue;
    }
    const auto [at, inserted] = by_key.insert({changed, name});
    EXPECT_TRUE(inserted) << name << " gives the key of " << at->second;
  }
  EXPECT_EQ(by_key.size(), changes.size());  // every change but record_fps its own key
  // the bands' step counts only while adjudication is on
  motion::RelocationOptions off = base, off_finer = base;
  off.adjudicate_band = 0.0;
  off_finer.adjudicate_band = 0.0;
  off_finer.reference_timestep = 0.00025;
  EXPECT_EQ(PhysicsOracle(s, off).ContentHash(), PhysicsOracle(s, off_finer).ContentHash());
  EXPECT_NE(PhysicsOracle(s, off).ContentHash(), key);

  const std::string path = qtree::testing::TempDir("oracle_cache") + "/cache.json";
  {
    PhysicsOracle first(s, base);
    first.Ask({}, "B");
    first.SaveCache(path);
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));  // written in place atomically
  PhysicsOracle same(s, base);
  EXPECT_EQ(same.LoadCache(path), 1);
  same.Ask({}, "B");
  EXPECT_EQ(same.computed_calls(), 0);
  motion::RelocationOptions stricter = base;
  stricter.stpik.obstacle_threshold = 0.035;
  PhysicsOracle stale(s, stricter);
  EXPECT_EQ(stale.LoadCache(path), 0);
}

// The key covers what the loaded scene holds beyond its file: a changed physics default (the
// integrator, the timestep) or object property gives another key with the file unchanged.
TEST(PhysicsOracle, ACacheKeyChangesWithTheSceneDefaults) {
  const scene::SceneSpec s = Scene("free_test");
  const motion::RelocationOptions o = OptionsOf(/*no_physics=*/true);
  const std::string key = PhysicsOracle(s, o).ContentHash();
  scene::SceneSpec integrator = s, timestep = s, friction = s;
  integrator.physics.integrator = s.physics.integrator == "Euler" ? "implicit" : "Euler";
  timestep.physics.timestep = 0.5 * s.physics.timestep;
  friction.obstacles.front().friction += 0.1;
  EXPECT_NE(PhysicsOracle(integrator, o).ContentHash(), key);
  EXPECT_NE(PhysicsOracle(timestep, o).ContentHash(), key);
  EXPECT_NE(PhysicsOracle(friction, o).ContentHash(), key);
}

// The key is the scene's content, not its file's bytes: a comment edited keeps it, an object
// moved by a millimetre changes it.
TEST(PhysicsOracle, ACacheKeyIgnoresTheScenesComments) {
  const std::string dir = qtree::testing::TempDir("key");
  std::ifstream in(DataPath("scenes/free_test.yaml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const motion::RelocationOptions o = OptionsOf(/*no_physics=*/true);
  const auto key_of = [&](const std::string& name, const std::string& t) {
    return PhysicsOracle(scene::LoadScene(qtree::testing::WriteFile(dir + "/" + name, t)), o).ContentHash();
  };
  const std::string key = key_of("a.yaml", text);
  EXPECT_EQ(key_of("b.yaml", "# measured: a new figure\n" + text), key);
  std::string moved = text;
  const size_t at = moved.find("0.62, 0.38");
  ASSERT_NE(at, std::string::npos);
  moved.replace(at, 10, "0.621, 0.38");
  EXPECT_NE(key_of("c.yaml", moved), key);
}

// Scenario 1 with two slots first in its list before its chain: first come, O3 is set down
// before the target, which is then refused after O3, O5 and O4; with keep_ways O3 goes to a
// slot behind the arm and the chain's optimum holds. The placement is part of the cache key.
TEST(PhysicsOracle, KeepWaysSetsAnObjectDownOutOfTheWaysStillNeeded) {
  scene::SceneSpec s = Scene("scenario1");
  s.zone.slots.insert(s.zone.slots.begin(), {{0.54, -0.05}, {0.53, -0.17}});
  s.zone.slot_lines.insert(s.zone.slot_lines.begin(), 2, 0);
  const std::vector<taskplan::Question> chain = {
      {{}, "O3"}, {{"O3"}, "O5"}, {{"O3", "O5"}, "O4"}, {{"O3", "O5", "O4"}, "target"}};
  PhysicsOracle first(s, OptionsOf(/*no_physics=*/true));
  for (size_t i = 0; i + 1 < chain.size(); ++i) EXPECT_TRUE(first.Ask(chain[i].relocated, chain[i].object).feasible);
  EXPECT_FALSE(first.Ask(chain.back().relocated, chain.back().object).feasible);
  s.zone.keep_ways = true;
  PhysicsOracle keep(s, OptionsOf(/*no_physics=*/true));
  for (const taskplan::Question& q : chain) EXPECT_TRUE(keep.Ask(q.relocated, q.object).feasible) << q.object;
  EXPECT_NE(keep.ContentHash(), first.ContentHash());
}

// A prefix is relocated once: its state is kept for every later question after it.
TEST(PhysicsOracle, PrefixStatesAreReused) {
  const scene::SceneSpec s = Scene("scenario1");
  PhysicsOracle o(s, OptionsOf(/*no_physics=*/true));
  EXPECT_TRUE(o.Ask({}, "O3").feasible);
  EXPECT_TRUE(o.Ask({"O3"}, "O5").feasible);
  EXPECT_EQ(o.prefix_relocations(), 0);  // the state after O3 came from O3's own answer
  PhysicsOracle cold(s, OptionsOf(/*no_physics=*/true));
  cold.Ask({"O3", "O5"}, "O4");
  EXPECT_EQ(cold.prefix_relocations(), 2);
  cold.Ask({"O3", "O5"}, "target");
  cold.Ask({"O3"}, "O4");
  EXPECT_EQ(cold.prefix_relocations(), 2);
  EXPECT_EQ(cold.computed_calls(), 3);
}

// The budget of kept prefix states counts what a state holds: with physics mjData's main buffer
// (its constraint arrays, njmax squared), which the model's own buffer is not; on the kinematic
// layer only the state vectors.
TEST(PhysicsOracle, AKeptStateIsCountedAtItsSize) {
  const scene::SceneSpec s = Scene("scenario1");
  PhysicsOracle physics(s, OptionsOf(/*no_physics=*/false));
  const mjData* d = physics.world().data();
  EXPECT_GE(physics.snapshot_bytes(), static_cast<size_t>(d->nbuffer));
  EXPECT_GT(static_cast<size_t>(d->nbuffer), 2 * static_cast<size_t>(physics.world().model()->nbuffer));
  PhysicsOracle kinematic(s, OptionsOf(/*no_physics=*/true));
  EXPECT_LT(kinematic.snapshot_bytes(), 100000u);
}

// With room for no prefix state but the start's, every prefix is relocated again when it is
// needed, and every answer is the same as with the states kept.
TEST(PhysicsOracle, ATightSnapshotBudgetReplaysPrefixesToTheSameAnswers) {
  const scene::SceneSpec s = Scene("scenario1");
  const std::vector<taskplan::Question> chain = {{{}, "O3"}, {{"O3"}, "O5"}, {{"O3", "O5"}, "O4"},
                                                 {{"O3", "O5", "O4"}, "target"}, {{"O3"}, "target"}};
  PhysicsOracle kept(s, OptionsOf(/*no_physics=*/false));
  PhysicsOracle tight(s, OptionsOf(/*no_physics=*/false));
  tight.set_snapshot_budget(0);
  for (const taskplan::Question& q : chain) {
    EXPECT_EQ(kept.Ask(q.relocated, q.object), tight.Ask(q.relocated, q.object)) << q.object;
  }
  EXPECT_EQ(kept.prefix_relocations(), 0);
  EXPECT_GT(tight.prefix_relocations(), 0);
  // the states reached agree to the last bit
  std::string why;
  ASSERT_TRUE(kept.ShowStateAfter({"O3", "O5", "O4", "target"}, &why)) << why;
  ASSERT_TRUE(tight.ShowStateAfter({"O3", "O5", "O4", "target"}, &why)) << why;
  EXPECT_EQ(kept.world().Save().qpos, tight.world().Save().qpos);
}

// Each computed call is recorded with the stage that refused it, from the typed result.
TEST(PhysicsOracle, CallsAreRecordedByTheStageThatRefused) {
  const scene::SceneSpec s = Scene("arc_n15");
  PhysicsOracle o(s, OptionsOf(/*no_physics=*/true));
  o.Ask({}, "O8");      // every approach blocked: planning
  o.Ask({}, "target");  // clear approaches held off in the check
  o.Ask({}, "O7");      // feasible
  ASSERT_EQ(o.calls().size(), 3u);
  EXPECT_EQ(o.calls()[0].refused_at, motion::Stage::kPlanning);
  EXPECT_EQ(o.last().refused_at, motion::Stage::kNone);
  EXPECT_TRUE(o.calls()[2].feasible);
  EXPECT_EQ(o.calls()[1].refused_at, motion::Stage::kCheck);
  EXPECT_EQ(o.calls()[1].OutcomeName(), "refused_in_check");
}

}  // namespace
}  // namespace qtree::oracle

namespace qtree::oracle {
namespace {

// The analysis of every sequence of scenario 1 on the kinematic layer, with every STPIK check
// solved anew (QTREE_CHECK_MEMO_MB=0) and with the memo (the default): the same answers to every
// question, most checks remembered.
TEST(PhysicsOracle, TheCheckMemoChangesNoAnswer) {
  const scene::SceneSpec s = Scene("scenario1");
  ::setenv("QTREE_CHECK_MEMO_MB", "0", 1);
  PhysicsOracle plain(s, OptionsOf(/*no_physics=*/true));
  ::unsetenv("QTREE_CHECK_MEMO_MB");
  PhysicsOracle memo(s, OptionsOf(/*no_physics=*/true));
  const taskplan::ScenarioAnalysis a = taskplan::AnalyzeExhaustive(&plain);
  const taskplan::ScenarioAnalysis b = taskplan::AnalyzeExhaustive(&memo);
  EXPECT_EQ(a.feasible_count, b.feasible_count);
  EXPECT_EQ(a.optimal, b.optimal);
  EXPECT_EQ(a.oracle_calls, b.oracle_calls);
  EXPECT_EQ(a.monotonicity_violations, b.monotonicity_violations);
  ASSERT_EQ(plain.calls().size(), memo.calls().size());
  for (size_t i = 0; i < plain.calls().size(); ++i) {
    EXPECT_EQ(plain.calls()[i].OutcomeName(), memo.calls()[i].OutcomeName()) << "call " << i;
  }
  // every question asked again of the other oracle (from its cache): the same answer
  const std::string file = ::testing::TempDir() + "/memo_cache.json";
  memo.SaveCache(file);
  std::ifstream in(file);
  const nlohmann::json cache = nlohmann::json::parse(in);
  int compared = 0;
  for (const auto& q : cache["answers"]) {
    const taskplan::Sequence after = q["sequence"].get<taskplan::Sequence>();
    const std::string object = q["object"].get<std::string>();
    EXPECT_EQ(plain.Ask(after, object), memo.Ask(after, object)) << object;
    ++compared;
  }
  EXPECT_EQ(compared, a.oracle_calls);
  EXPECT_EQ(plain.checks_remembered(), 0);
  EXPECT_GT(memo.checks_remembered(), memo.checks_solved());
  std::printf("scenario1: %lld checks remembered, %lld solved\n", static_cast<long long>(memo.checks_remembered()),
              static_cast<long long>(memo.checks_solved()));
}

}  // namespace
}  // namespace qtree::oracle

