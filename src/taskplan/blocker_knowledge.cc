// What the answers prove, and the shortest sequences they allow.
#include "taskplan/blocker_knowledge.h"

#include <queue>
#include <tuple>
#include <unordered_set>

namespace qtree::taskplan {

BlockerKnowledge::BlockerKnowledge(std::vector<std::string> names)
    : names_(std::move(names)), facts_(names_.size()) {
  for (size_t i = 0; i < names_.size(); ++i) index_[names_[i]] = static_cast<int>(i);
}

std::vector<ObjectSet> BlockerKnowledge::Alternatives(const std::vector<std::vector<std::string>>& blockers) const {
  std::vector<ObjectSet> out;
  for (const std::vector<std::string>& alternative : blockers) {
    ObjectSet s = EmptySet();
    bool known = true;
    for (const std::string& name : alternative) {
      auto it = index_.find(name);
      known = known && it != index_.end();
      if (known) s.Insert(it->second);
    }
    if (known) out.push_back(s);
  }
  return out;
}

std::string BlockerKnowledge::Text(const ObjectSet& s) const {
  std::string out = "{";
  for (int m : s.Members()) out += (out.size() > 1 ? ", " : "") + names_[m];
  return out + "}";
}

bool BlockerKnowledge::Meets(const Requirement& r, const ObjectSet& before) const {
  for (const ObjectSet& a : r.alternatives) {
    if (a.SubsetOf(before)) return true;
  }
  return false;
}

bool BlockerKnowledge::Allowed(const ObjectSet& before, int object) const {
  for (const Requirement& r : facts_[object].requirements) {
    if (!Meets(r, before)) return false;
  }
  return true;
}

bool BlockerKnowledge::KnownFeasible(const ObjectSet& before, int object) const {
  for (const ObjectSet& f : facts_[object].feasible_after) {
    if (f.SubsetOf(before)) return true;
  }
  return false;
}

std::string BlockerKnowledge::AddFeasible(const ObjectSet& after, int object) {
  std::string violation;
  for (const Requirement& r : facts_[object].requirements) {
    if (Meets(r, after)) continue;
    violation = names_[object] +
                (after.SubsetOf(r.after)
                     ? ": monotonicity: relocated after " + Text(after) + " but refused after " + Text(r.after)
                     : ": relocated after " + Text(after) + " without any alternative of its refusal after " +
                           Text(r.after));
    break;
  }
  facts_[object].feasible_after.push_back(after);
  return violation;
}

std::string BlockerKnowledge::AddRefusal(const ObjectSet& after, int object,
                                         const std::vector<ObjectSet>& alternatives) {
  Requirement r{after, {}};
  for (const ObjectSet& a : alternatives) {
    if (a.Contains(target())) continue;  // the target ends every sequence: never before another
    const ObjectSet rest = a.Minus(after);
    if (rest.Empty()) {
      return names_[object] + ": sound blockers: refused after " + Text(after) + " although its alternative " + Text(a) +
             " was relocated";
    }
    r.alternatives.push_back(rest);
  }
  for (const ObjectSet& f : facts_[object].feasible_after) {
    if (f.SubsetOf(after)) {
      return names_[object] + ": monotonicity: refused after " + Text(after) + " but relocated after its subset " + Text(f);
    }
    if (!Meets(r, f)) {
      return names_[object] + ": refused after " + Text(after) + " with alternatives that " + Text(f) +
             ", where it was relocated, does not hold";
    }
  }
  facts_[object].requirements.push_back(r);
  return "";
}

ObjectSet BlockerKnowledge::Orderable(const ObjectSet& set, const ObjectSet& given) const {
  ObjectSet placed = given;
  const std::vector<int> members = set.Members();
  for (bool grew = true; grew;) {
    grew = false;
    for (int x : members) {
      if (!placed.Contains(x) && Allowed(placed, x)) {
        placed.Insert(x);
        grew = true;
      }
    }
  }
  return placed;
}

int BlockerKnowledge::Unknowns(const ObjectSet& set) const {
  int n = 0;
  for (int x : set.Members()) {
    ObjectSet rest = set;
    rest.Erase(x);
    if (!KnownFeasible(rest, x)) ++n;
  }
  return n;
}

std::vector<ObjectSet> BlockerKnowledge::ShortestSets(const ObjectSet& given, int max_sets,
                                                      int64_t max_states, bool* exhausted) const {
  *exhausted = false;
  // uniform cost over sets grown backward from the target: a set whose members cannot all be
  // ordered grows by an alternative of an unmet requirement of a member left over
  using Entry = std::tuple<int, int, int64_t, ObjectSet>;  // size, unknowns, order, set
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::unordered_set<ObjectSet, ObjectSetHash> seen;
  int64_t counter = 0;
  auto push = [&](const ObjectSet& s) {
    if (seen.insert(s).second) open.emplace(s.Count(), Unknowns(s), counter++, s);
  };
  ObjectSet start = given;
  start.Insert(target());
  push(start);
  std::vector<ObjectSet> found;
  int64_t popped = 0;
  while (!open.empty()) {
    const auto [size, unknowns, order, set] = open.top();
    open.pop();
    if (!found.empty() && size > found.front().Count()) break;
    if (++popped > max_states) {
      *exhausted = true;
      return {};
    }
    bool dead = false;
    for (int x : set.Minus(given).Members()) {
      for (const Requirement& r : facts_[x].requirements) dead = dead || r.alternatives.empty();
    }
    if (dead) continue;
    const ObjectSet placed = Orderable(set, given);
    if (placed == set) {
      found.push_back(set);
      if (static_cast<int>(found.size()) >= max_sets) break;
      continue;
    }
    for (int x : set.Minus(placed).Members()) {
      for (const Requirement& r : facts_[x].requirements) {
        if (Meets(r, placed)) continue;
        for (const ObjectSet& a : r.alternatives) {
          if (a.SubsetOf(set)) continue;
          ObjectSet child = set;
          child |= a;
          push(child);
        }
      }
    }
  }
  return found;
}

}  // namespace qtree::taskplan
