// What the oracle's answers prove about a scenario, and the shortest sequences they still
// allow: the offline half of the blocker-guided planner.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "taskplan/object_set.h"

namespace qtree::taskplan {

// Answers about objects (indices: obstacles 0..n-1, the target n) read under two assumptions:
// monotonicity (relocating one more object never makes a feasible move infeasible) and sound
// blockers (a refused move stays refused until one whole alternative was relocated). Together
// they make a refusal of X after S with alternatives A1..Ak a global requirement: X can only be
// relocated after a set that contains some Ai. Objects never refused are assumed relocatable
// (optimism), so the shortest sequences allowed are a lower bound on the true optimum.
class BlockerKnowledge {
 public:
  // `names`: the obstacles in order, then the target (for the texts of contradictions).
  explicit BlockerKnowledge(std::vector<std::string> names);

  int objects() const { return static_cast<int>(facts_.size()); }  // obstacles + target

  // An answer's blockers as object sets; an alternative naming an object that is not in the
  // problem is left out (it can never be met).
  std::vector<ObjectSet> Alternatives(const std::vector<std::vector<std::string>>& blockers) const;
  int target() const { return objects() - 1; }
  ObjectSet EmptySet() const { return ObjectSet(objects()); }

  // Records that `object` was relocated after the set `after`. Returns a description of the
  // assumption it contradicts, or "" when it agrees with everything known.
  std::string AddFeasible(const ObjectSet& after, int object);
  // Records that `object` was refused after `after`, with these alternatives (members already
  // in `after` are ignored; alternatives naming the target are dropped: the target ends a
  // sequence). Returns a description of the contradicted assumption, or "".
  std::string AddRefusal(const ObjectSet& after, int object, const std::vector<ObjectSet>& alternatives);

  // Whether `object` may follow the set `before` (every requirement met).
  bool Allowed(const ObjectSet& before, int object) const;
  // Whether `object` was answered feasible after some subset of `before`.
  bool KnownFeasible(const ObjectSet& before, int object) const;
  // Whether some answer refused `object` (so it carries requirements).
  bool Constrained(int object) const { return !facts_[object].requirements.empty(); }

  // The members of `set` that can be ordered using `set` alone, after the objects of `given`
  // (relocated already): repeatedly add a member whose requirements the added ones meet.
  ObjectSet Orderable(const ObjectSet& set, const ObjectSet& given) const;

  // Every smallest set that holds `given` (relocated already) and the target and can be
  // ordered after `given` (the target last), best first (fewest members not known feasible,
  // then the order of discovery); at most `max_sets`. Empty when none exists. `*exhausted` is
  // set when `max_states` search states did not suffice (the result is then empty and proves
  // nothing).
  std::vector<ObjectSet> ShortestSets(const ObjectSet& given, int max_sets, int64_t max_states,
                                      bool* exhausted) const;

  // Soundness alone (no monotonicity): whether `object` may follow the set `before`, i.e. every
  // refusal learnt after a subset of `before` has an alternative in `before` (a refusal after
  // a set that `before` does not hold says nothing here).
  bool AllowedSound(const ObjectSet& before, int object) const;

  // The smallest set holding the target whose members (at most kMaxSoundSet) can be ordered so
  // that each is AllowedSound after the ones before it and the target last, in such an order
  // (the target last), preferring at each step the highest `prefer(order so far, set so far,
  // object)`; empty when no set is left (no sequence reaches the target under soundness
  // alone), or with `*exhausted` set when `max_states` search states did not suffice.
  std::vector<int> ShortestSoundPlan(int64_t max_states, bool* exhausted,
                                     const std::function<int(const std::vector<int>&, const ObjectSet&, int)>& prefer) const;
  static constexpr int kMaxSoundSet = 20;

  // The members of `set` not in `given` (and not the target) in an order that meets every
  // requirement after `given`, preferring at each step the highest `prefer(order so far, the
  // set relocated so far, object)`, then the lower index.
  template <typename Prefer>
  std::vector<int> Order(const ObjectSet& set, const ObjectSet& given, Prefer prefer) const;

 private:
  struct Requirement {
    ObjectSet after;                    // where it was learnt
    std::vector<ObjectSet> alternatives;  // empty: never relocatable
  };
  struct Facts {
    std::vector<ObjectSet> feasible_after;
    std::vector<Requirement> requirements;
  };
  bool Meets(const Requirement& r, const ObjectSet& before) const;
  // An order of `set` (the target last) under AllowedSound, preferred as ShortestSoundPlan
  // says; empty when none.
  std::vector<int> SoundOrder(const ObjectSet& set,
                              const std::function<int(const std::vector<int>&, const ObjectSet&, int)>& prefer) const;
  // Members of `set` with no feasible answer after a subset of the rest of `set`.
  int Unknowns(const ObjectSet& set) const;
  // The members' names, e.g. "{O3, O5}".
  std::string Text(const ObjectSet& s) const;

  std::vector<std::string> names_;
  std::unordered_map<std::string, int> index_;  // name -> index
  std::vector<Facts> facts_;
};

template <typename Prefer>
std::vector<int> BlockerKnowledge::Order(const ObjectSet& set, const ObjectSet& given, Prefer prefer) const {
  std::vector<int> order;
  ObjectSet placed = given;
  ObjectSet rest = set.Minus(given);
  rest.Erase(target());
  while (!rest.Empty()) {
    int best = -1;
    int best_score = 0;
    for (int x : rest.Members()) {
      if (!Allowed(placed, x)) continue;
      const int score = prefer(order, placed, x);
      if (best < 0 || score > best_score) {
        best = x;
        best_score = score;
      }
    }
    if (best < 0) break;  // not orderable (the caller passes orderable sets)
    order.push_back(best);
    placed.Insert(best);
    rest.Erase(best);
  }
  return order;
}

}  // namespace qtree::taskplan
