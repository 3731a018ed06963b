// The Q-Tree (the paper's Algorithm 1): a tree of relocation sequences learned with Q-learning.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "common/rng.h"
#include "taskplan/blocker_knowledge.h"
#include "taskplan/object_set.h"
#include "taskplan/oracle.h"

namespace qtree::taskplan {

// Exploration policies of Sect. 3.2.1.
enum class Policy {
  kRnd,    // random exploration, no learning (RndReading); stops the first time the target is relocated
  kLrnd,   // random action among the available ones; Q-learning
  kHlrnd,  // as kLrnd, but the target first wherever it was never tried
  kHeg,    // epsilon-greedy with the target-first heuristic, epsilon per Eq. 9
  // Beyond the paper: kHeg whose exploration and ties prefer the objects that the blockers met
  // so far say the target still waits for (and among them those not known to be blocked).
  kBheg,
  // Not a Q-Tree policy: the blocker-guided planner (taskplan/blocker_search.h), for benches.
  kSearch,
};

const char* PolicyName(Policy policy);
// Parses "rnd", "lrnd", "hlrnd", "heg", "bheg", "search"; throws InputError otherwise.
Policy ParsePolicy(const std::string& name);

// When an episode applies Eq. 5 to the edges it walked.
enum class UpdateOrder {
  kForward,   // at each step, as the episode goes (reward moves back one edge per episode)
  kBackward,  // at the episode's end, from its last edge back to the root
};

// How RND reads the paper's "explores the graph resorting to a Breadth First Search policy by
// randomly choosing actions until the target is reached" (src/taskplan/README.md measures both).
enum class RndReading {
  // a node is taken at random from the frontier (the feasible prefixes not yet expanded) and
  // every action not on its path is asked, in random order, until the target is relocated
  kFrontier,
  // one random action after another from the root, a refused one skipped for another
  kWalk,
};

// Options of a training; defaults are the paper's.
struct QTreeOptions {
  Policy policy = Policy::kHeg;
  double alpha = 0.5;            // learning rate (Eq. 5)
  double gamma = 0.9;            // discount (Eq. 5)
  double reward_relocated = 0.0;  // Eq. 8
  double reward_refused = -1.0;
  double reward_target = 100.0;
  int max_episodes = 5000;       // Ep_max
  double eps0 = 1.0;             // Eq. 9
  double eps_min = 1e-4;
  double beta = 1e-3;            // steady-state threshold on |Qbar(k) - Qbar(k-1)| (Eq. 11)
  int steady_episodes = 100;     // consecutive steady episodes (Eq. 11, no node added) to stop
  // whether a steady episode must also add no node (the text's "no nodes are added"); false:
  // Eq. 11 alone, so an episode that adds an edge of reward 0 (Qbar unchanged) counts as steady
  bool steady_needs_no_new_node = true;
  UpdateOrder update_order = UpdateOrder::kBackward;
  RndReading rnd_reading = RndReading::kFrontier;
  uint64_t seed = 1;

  // Throws InputError naming the first bad field.
  void Validate() const;
};

// What one training produced.
struct TrainingResult {
  Sequence sequence;            // the sequence read off the tree (Eq. 19), target last
  bool found = false;           // the extracted sequence reaches the target
  int episodes = 0;             // episodes run
  int oracle_calls = 0;         // distinct (sequence, object) pairs asked: the paper's MP_call
  bool converged = false;       // stopped at steady state (not at Ep_max)
  std::string stopped;          // the time limit that ended the training early (partial), or ""
  int tree_nodes = 0;           // including the root
  double final_epsilon = 0.0;   // epsilon of the last episode (kHeg)
  // Each episode that first relocated the target along a new branch, with that branch's length.
  std::vector<std::pair<int, int>> target_discoveries;  // (episode, sequence length)
  std::vector<double> qbar;     // Qbar(k) after each episode (Eq. 10)

  // The first episode that reached the target with a sequence of `optimal_length`, or -1.
  int FirstOptimalEpisode(int optimal_length) const;
};

// One progress report, sent every few episodes.
struct Progress {
  int episode = 0;
  int oracle_calls = 0;
  double epsilon = 0.0;
  double qbar = 0.0;
};

// An edge of the tree: action, child node, Q value and the reward it was created with.
struct Edge {
  int action = -1;     // index into the action list (obstacles, then the target last)
  int child = -1;      // node index
  double q = 0.0;
  double reward = 0.0;
};

// A node: the sequence of actions from the root.
struct Node {
  int parent = -1;
  int action = -1;          // the action of the edge from the parent (-1 at the root)
  int depth = 0;
  std::vector<Edge> edges;  // in creation order
  bool terminal = false;    // refused or target node
};

// The Q-Tree over an oracle. The oracle is asked only for edges never tried before.
class QTree {
 public:
  QTree(FeasibilityOracle* oracle, QTreeOptions options);

  // Trains until steady state or Ep_max; `progress` (optional) is called every 100 episodes
  // and at the end.
  TrainingResult Train(const std::function<void(const Progress&)>& progress = nullptr);

  // Eq. 19: from the root follow the edge of highest Q until a terminal node.
  Sequence Extract(bool* reaches_target) const;

  // Eq. 9.
  static double Epsilon(const QTreeOptions& o, int episode);

  // Sum of |Q| over all edges (Eq. 10).
  double QBar() const;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::string>& actions() const { return actions_; }
  int target_action() const { return static_cast<int>(actions_.size()) - 1; }
  // Builds a tree by hand (for tests of the update and extraction rules).
  int AddEdgeForTest(int node, int action, double q, double reward, bool terminal);

 private:
  // Runs one episode; returns whether a node was added.
  bool Episode(int k, TrainingResult* result);
  // Runs one RND walk; returns the node where the target was relocated, or -1 when stuck.
  int RandomWalk(TrainingResult* result);
  // Expands one RND frontier node (an episode); returns the node where the target was
  // relocated, -1 to go on, -2 when the frontier is empty.
  int ExpandFrontier(TrainingResult* result);
  // Which actions the path from the root to `node` has taken.
  std::vector<bool> TakenOnPath(int node) const;
  ObjectSet TakenSet(int node) const;  // the same as a set
  std::vector<int> Untaken(int node) const;  // the other actions, in order
  Sequence SequenceOf(int node) const;
  const Edge* FindEdge(int node, int action) const;
  Edge* FindEdge(int node, int action);
  // Creates the edge by asking the oracle.
  Edge* Expand(int node, int action, TrainingResult* result);
  double MaxQ(int node) const;
  // Eq. 5 on one known edge.
  void Update(Edge* edge);
  // Actions not yet relocated on the path and not refused at this node.
  std::vector<int> Available(int node) const;
  int Choose(int node);
  // The highest value among `available` (an edge's Q; an untried action 0; `bonus` raises
  // the value of its action to at least its value), ties to the preferred actions, then at
  // random.
  int Greedy(int node, const std::vector<int>& available, const std::vector<int>& preferred,
             std::pair<int, double> bonus = {-1, 0.0});
  // kBheg: the first step of the shortest sequence the blockers met so far still allow after
  // the path to `node`, and the Q that sequence would earn (optimistic: an upper bound while
  // the blockers are sound); {-1, 0} when none.
  std::pair<int, double> Heuristic(int node);
  // kBheg: the actions the target waits for after the objects relocated on the path to `node`
  // (by the blockers met so far), those not known to be blocked there first.
  std::vector<int> Demanded(int node, const std::vector<int>& available);

  FeasibilityOracle* oracle_;  // not owned
  QTreeOptions options_;
  std::vector<std::string> actions_;
  std::vector<Node> nodes_;
  Rng rng_;
  bool episode_explores_ = false;
  // kBheg: per action, the blocker alternatives of every refusal met (action sets); what the
  // answers prove (blocker_knowledge.h), its revision, and the heuristic per node and revision
  std::vector<std::vector<std::vector<ObjectSet>>> refusals_;
  std::unique_ptr<BlockerKnowledge> knowledge_;
  int knowledge_revision_ = 0;
  std::vector<std::tuple<int, int, double>> heuristic_;  // per node: revision, action, value
  int oracle_calls_ = 0;
  std::vector<int> frontier_ = {0};  // kRnd, kFrontier: feasible nodes not expanded yet
};

}  // namespace qtree::taskplan
