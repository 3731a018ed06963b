// Random synthetic problems.
#include "taskplan/synthetic_generator.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/rng.h"
#include "taskplan/blocker_knowledge.h"

namespace qtree::taskplan {

namespace {

// One random draw: a chain c1 -> ... -> c(L-1) -> T (each step needs the one before), decoy
// alternatives on the chain and the target, and layered clutter around it.
SyntheticProblem Draw(int n, int level, Rng& rng) {
  SyntheticProblem p;
  for (int i = 1; i <= n; ++i) p.objects.push_back("O" + std::to_string(i));
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.UniformIndex(i + 1)]);
  const int chain = level - 1;
  // depth of each object: the chain's i-th member i, the clutter 0 .. level + 1 at random
  std::vector<int> depth(n);
  for (int i = 0; i < n; ++i) {
    depth[order[i]] = i < chain ? i : static_cast<int>(rng.UniformIndex(level + 2));
  }
  auto pick_below = [&](int d) {  // an object of lower depth, or -1
    std::vector<int> c;
    for (int i = 0; i < n; ++i) {
      if (depth[i] < d) c.push_back(i);
    }
    return c.empty() ? -1 : c[rng.UniformIndex(c.size())];
  };
  auto pick_deep = [&](int exclude) {  // a clutter object at depth >= level - 1
    std::vector<int> c;
    for (int i = chain; i < n; ++i) {
      if (depth[order[i]] >= level - 1 && order[i] != exclude) c.push_back(order[i]);
    }
    return c.empty() ? -1 : c[rng.UniformIndex(c.size())];
  };
  auto name = [&](int i) { return p.objects[i]; };
  auto decoy = [&]() {  // two deep clutter objects, or nothing
    const int a = pick_deep(-1);
    const int b = pick_deep(a);
    std::vector<std::string> set;
    if (a >= 0) set.push_back(name(a));
    if (b >= 0 && b != a) set.push_back(name(b));
    return set;
  };
  for (int i = 0; i < chain; ++i) {
    std::vector<std::vector<std::string>> sets = {i == 0 ? std::vector<std::string>{}
                                                         : std::vector<std::string>{name(order[i - 1])}};
    if (i > 0 && rng.Uniform01() < 0.5) {
      if (std::vector<std::string> d = decoy(); !d.empty()) sets.push_back(d);
    }
    p.access[name(order[i])] = sets;
  }
  std::vector<std::vector<std::string>> target_sets = {{name(order[chain - 1])}};
  for (int d = 1 + static_cast<int>(rng.UniformIndex(2)); d > 0; --d) {
    if (std::vector<std::string> set = decoy(); !set.empty()) target_sets.push_back(set);
  }
  p.access[p.target] = target_sets;
  for (int i = chain; i < n; ++i) {
    const int x = order[i];
    if (depth[x] == 0 || rng.Uniform01() < 0.3) {
      p.access[name(x)] = {{}};
      continue;
    }
    std::vector<std::vector<std::string>> sets;
    for (int s = 1 + static_cast<int>(rng.UniformIndex(2)); s > 0; --s) {
      std::vector<std::string> set;
      for (int m = 1 + static_cast<int>(rng.UniformIndex(2)); m > 0; --m) {
        const int y = pick_below(depth[x]);
        if (y >= 0 && std::find(set.begin(), set.end(), name(y)) == set.end()) set.push_back(name(y));
      }
      sets.push_back(set);
    }
    p.access[name(x)] = sets;
  }
  for (auto& [object, sets] : p.access) {
    std::sort(sets.begin(), sets.end());
    sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
    for (auto& set : sets) std::sort(set.begin(), set.end());
  }
  return p;
}

// The unique optimum of `p`, or an empty sequence when its optimum is not unique or not at
// `level`: the access sets read as exact requirements, the shortest sets, their orders.
Sequence UniqueOptimum(const SyntheticProblem& p, int level) {
  std::vector<std::string> names = p.objects;
  names.push_back(p.target);
  std::map<std::string, int> index;
  for (size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i);
  BlockerKnowledge k(names);
  for (size_t i = 0; i < names.size(); ++i) {
    auto it = p.access.find(names[i]);
    std::vector<ObjectSet> alternatives;
    bool free = false;
    for (const auto& set : it == p.access.end() ? std::vector<std::vector<std::string>>{} : it->second) {
      ObjectSet s = k.EmptySet();
      for (const std::string& m : set) s.Insert(index.at(m));
      free = free || s.Empty();
      alternatives.push_back(s);
    }
    if (!free) k.AddRefusal(k.EmptySet(), static_cast<int>(i), alternatives);
  }
  bool exhausted = false;
  const std::vector<ObjectSet> sets = k.ShortestSets(k.EmptySet(), 2, 200000, &exhausted);
  if (exhausted || sets.size() != 1 || sets.front().Count() != level) return {};
  // one order only: at every step exactly one member may come next
  ObjectSet placed = k.EmptySet();
  ObjectSet rest = sets.front();
  Sequence optimum;
  while (!rest.Empty()) {
    std::vector<int> ready;
    for (int x : rest.Members()) {
      if (k.Allowed(placed, x) && (x != k.target() || rest.Count() == 1)) ready.push_back(x);
    }
    if (ready.size() != 1) return {};
    optimum.push_back(names[ready.front()]);
    placed.Insert(ready.front());
    rest.Erase(ready.front());
  }
  return optimum;
}

}  // namespace

SyntheticProblem GenerateSynthetic(int objects, int level, uint64_t seed) {
  if (objects < 1 || objects > static_cast<int>(kMaxSyntheticObjects)) {
    throw InputError("--objects: expected 1 to " + std::to_string(kMaxSyntheticObjects));
  }
  if (level < 2 || level > std::min(objects + 1, 60)) {
    throw InputError("--level: expected 2 to " + std::to_string(std::min(objects + 1, 60)) +
                     " for " + std::to_string(objects) + " objects");
  }
  Rng rng(seed);
  for (int tries = 1; tries <= 10000; ++tries) {
    SyntheticProblem p = Draw(objects, level, rng);
    p.optimum = UniqueOptimum(p, level);
    if (p.optimum.empty()) continue;
    p.tries = tries;
    return p;
  }
  throw InputError("synth generate: no problem with a unique optimum at level " + std::to_string(level) +
                   " in 10000 draws; try another seed or level");
}

SyntheticOracle OracleOf(const SyntheticProblem& p) {
  std::map<std::string, std::vector<std::set<std::string>>> access;
  for (const auto& [name, sets] : p.access) {
    for (const auto& set : sets) access[name].push_back(std::set<std::string>(set.begin(), set.end()));
  }
  return SyntheticOracle(p.target, p.objects, access, "generated");
}

std::string SyntheticToYaml(const SyntheticProblem& p, const std::string& comment) {
  std::ostringstream y;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) y << "# " << line << "\n";
  y << "target: " << p.target << "\nobjects: [";
  for (size_t i = 0; i < p.objects.size(); ++i) y << (i ? ", " : "") << p.objects[i];
  y << "]\naccess:\n";
  std::vector<std::string> listed = p.objects;
  listed.push_back(p.target);
  for (const std::string& name : listed) {
    auto it = p.access.find(name);
    if (it == p.access.end()) continue;
    y << "  " << name << ": [";
    for (size_t s = 0; s < it->second.size(); ++s) {
      y << (s ? ", " : "") << "[";
      for (size_t m = 0; m < it->second[s].size(); ++m) y << (m ? ", " : "") << it->second[s][m];
      y << "]";
    }
    y << "]\n";
  }
  return y.str();
}

}  // namespace qtree::taskplan
