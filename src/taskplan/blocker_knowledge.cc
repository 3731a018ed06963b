// What the answers prove, and the shortest sequences they allow.
#include "taskplan/blocker_knowledge.h"

#include <queue>
#include <tuple>
#include <unordered_set>

#include "common/interrupt.h"

namespace qtree::taskplan {

namespace {

// The open sets of a uniform-cost search over sets: smallest first, then fewest members not
// known feasible, then the order of discovery; each set once.
class SetQueue {
 public:
  using Entry = std::tuple<int, int, int64_t, ObjectSet>;  // size, unknowns, order, set
  explicit SetQueue(std::function<int(const ObjectSet&)> unknowns) : unknowns_(std::move(unknowns)) {}
  void Push(const ObjectSet& s) {
    if (seen_.insert(s).second) open_.emplace(s.Count(), unknowns_(s), counter_++, s);
  }
  bool empty() const { return open_.empty(); }
  const Entry& top() const { return open_.top(); }
  void pop() { open_.pop(); }

 private:
  std::function<int(const ObjectSet&)> unknowns_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
  std::unordered_set<ObjectSet, ObjectSetHash> seen_;
  int64_t counter_ = 0;
};

}  // namespace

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
    // a smaller set: monotonicity broken; a larger one: the refusal's blockers were not all
    // it waited for (soundness broken); neither: the two together
    violation = names_[object] +
                (after.SubsetOf(r.after)   ? ": monotonicity: relocated after " + Text(after) + " but refused after " + Text(r.after)
                 : r.after.SubsetOf(after) ? ": sound blockers: relocated after " + Text(after) +
                                                 " without any alternative of its refusal after " + Text(r.after)
                                           : ": relocated after " + Text(after) + " without any alternative of its refusal after " +
                                                 Text(r.after));
    break;
  }
  facts_[object].feasible_after.push_back(after);
  return violation;
}

std::string BlockerKnowledge::AddRefusal(const ObjectSet& after, int object,
                                         const std::vector<ObjectSet>& alternatives) {
  // the requirement is kept even when it contradicts an answer (the reading under soundness
  // alone still needs it); the first contradiction is returned
  std::string violation;
  Requirement r{after, {}};
  for (const ObjectSet& a : alternatives) {
    if (a.Contains(target())) continue;  // the target ends every sequence: never before another
    const ObjectSet rest = a.Minus(after);
    if (rest.Empty()) {
      if (violation.empty()) {
        violation = names_[object] + ": sound blockers: refused after " + Text(after) + " although its alternative " +
                    Text(a) + " was relocated";
      }
      continue;
    }
    r.alternatives.push_back(rest);
  }
  for (const ObjectSet& f : facts_[object].feasible_after) {
    if (!violation.empty()) break;
    if (f.SubsetOf(after)) {
      violation = names_[object] + ": monotonicity: refused after " + Text(after) + " but relocated after its subset " + Text(f);
    } else if (!Meets(r, f)) {
      violation = names_[object] + ": refused after " + Text(after) + " with alternatives that " + Text(f) +
                  ", where it was relocated, does not hold";
    }
  }
  facts_[object].requirements.push_back(r);
  return violation;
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
  SetQueue open([this](const ObjectSet& s) { return Unknowns(s); });
  auto push = [&](const ObjectSet& s) { open.Push(s); };
  ObjectSet start = given;
  start.Insert(target());
  push(start);
  std::vector<ObjectSet> found;
  int64_t popped = 0;
  while (!open.empty()) {
    const auto [size, unknowns, order, set] = open.top();
    open.pop();
    if (!found.empty() && size > found.front().Count()) break;
    if (popped % 64 == 0) ThrowIfInterrupted();  // Ctrl-C and the time limit reach it here too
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
    // a requirement no alternative of which lies in the set must be met by one from outside:
    // growing by its alternatives alone misses no smallest set (and branches far less)
    const Requirement* forced = nullptr;
    for (int x : set.Minus(placed).Members()) {
      for (const Requirement& r : facts_[x].requirements) {
        if (forced == nullptr && !Meets(r, set)) forced = &r;
      }
    }
    for (int x : set.Minus(placed).Members()) {
      for (const Requirement& r : facts_[x].requirements) {
        if (Meets(r, placed) || (forced != nullptr && &r != forced)) continue;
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

bool BlockerKnowledge::AllowedSound(const ObjectSet& before, int object) const {
  for (const Requirement& r : facts_[object].requirements) {
    if (r.after.SubsetOf(before) && !Meets(r, before)) return false;
  }
  return true;
}

std::vector<int> BlockerKnowledge::SoundOrder(
    const ObjectSet& set, const std::function<int(const std::vector<int>&, const ObjectSet&, int)>& prefer) const {
  ObjectSet rest = set;
  rest.Erase(target());
  const std::vector<int> members = rest.Members();
  const int k = static_cast<int>(members.size());
  auto set_of = [&](uint32_t mask) {
    ObjectSet s = EmptySet();
    for (int i = 0; i < k; ++i) {
      if ((mask >> i) & 1) s.Insert(members[i]);
    }
    return s;
  };
  // completes[mask]: the members outside `mask` can follow it in some order, then the target
  const uint32_t full = (uint32_t{1} << k) - 1;
  std::vector<char> completes(size_t{full} + 1, 0);
  for (uint32_t mask = full + 1; mask-- > 0;) {
    const ObjectSet before = set_of(mask);
    if (mask == full) {
      completes[mask] = AllowedSound(before, target());
      continue;
    }
    for (int i = 0; i < k && !completes[mask]; ++i) {
      if (((mask >> i) & 1) == 0 && completes[mask | (uint32_t{1} << i)] && AllowedSound(before, members[i])) completes[mask] = 1;
    }
  }
  if (!completes[0]) return {};
  std::vector<int> order;
  uint32_t mask = 0;
  while (mask != full) {
    const ObjectSet before = set_of(mask);
    int best = -1, best_score = 0;
    for (int i = 0; i < k; ++i) {
      const uint32_t next = mask | (uint32_t{1} << i);
      if (next == mask || !completes[next] || !AllowedSound(before, members[i])) continue;
      const int score = prefer(order, before, members[i]);
      if (best < 0 || score > best_score) {
        best = i;
        best_score = score;
      }
    }
    order.push_back(members[best]);
    mask |= uint32_t{1} << best;
  }
  order.push_back(target());
  return order;
}

std::vector<int> BlockerKnowledge::ShortestSoundPlan(
    int64_t max_states, bool* exhausted,
    const std::function<int(const std::vector<int>&, const ObjectSet&, int)>& prefer) const {
  *exhausted = false;
  // uniform cost over sets grown backward from the target: a set with no sound order grows by
  // an alternative (not in it yet) of a refusal of a member learnt after a subset of the rest;
  // the smallest set that orders is a lower bound, since any feasible sequence's set contains
  // a set reached this way (its order met every such refusal)
  SetQueue open([this](const ObjectSet& s) { return Unknowns(s); });
  auto push = [&](const ObjectSet& s) { open.Push(s); };
  ObjectSet start = EmptySet();
  start.Insert(target());
  push(start);
  for (int64_t popped = 0; !open.empty();) {
    const ObjectSet set = std::get<3>(open.top());
    open.pop();
    if (popped % 64 == 0) ThrowIfInterrupted();
    if (++popped > max_states || set.Count() > kMaxSoundSet + 1) {
      *exhausted = true;
      return {};
    }
    std::vector<int> order = SoundOrder(set, prefer);
    if (!order.empty()) return order;
    // a requirement that holds in every order (learnt at the start, or the target's: it comes
    // last) with no alternative in the set must be met from outside: grow by it alone
    const Requirement* forced = nullptr;
    for (int x : set.Members()) {
      ObjectSet before = set;
      before.Erase(x);
      for (const Requirement& r : facts_[x].requirements) {
        const bool always = r.after.Empty() || (x == target() && r.after.SubsetOf(before));
        if (forced == nullptr && always && !Meets(r, set)) forced = &r;
      }
    }
    for (int x : set.Members()) {
      ObjectSet before = set;
      before.Erase(x);
      for (const Requirement& r : facts_[x].requirements) {
        if (!r.after.SubsetOf(before) || (forced != nullptr && &r != forced)) continue;
        for (const ObjectSet& a : r.alternatives) {
          if (a.SubsetOf(set)) continue;
          ObjectSet child = set;
          child |= a;
          push(child);
        }
      }
    }
  }
  return {};
}

}  // namespace qtree::taskplan
