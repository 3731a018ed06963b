// Why no sequence reaches the target, in the terms of the answers: the requirements that form
// a cycle, and the objects to move by hand to break it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// One object's requirement: it can be relocated only after every object of one alternative.
struct Requirement {
  std::string object;
  Sequence after;  // the prefix it was refused after (empty: at the start, read for every set)
  std::vector<std::vector<std::string>> alternatives;  // empty: never, whatever is relocated first
};

// The explanation of a proven "no".
struct NoSolutionExplanation {
  bool found = false;                    // the answers hold a closed cycle
  std::vector<Requirement> requirements; // the target's first, then the objects it waits for
  std::vector<std::string> by_hand;      // moving these by hand opens the target (one alternative)
  std::string ToText() const;            // "the target waits for A; A waits for the target; ..."
};

// From the refusals answered at the start (sound blockers: each says what must go first), the
// objects that can never be relocated (their every alternative holds one of them, or the target,
// which goes last) and the requirements that tie the target to them; `by_hand` is the smallest
// alternative of the target's, restricted to those objects. When the refusals at the start do
// not close the target off by themselves (the cycle closes only after some relocations), the
// explanation lists the refusals that do, each with the prefix it was refused after: the
// target's, and those of the objects they name, breadth-first (at most 12), with nothing to
// move by hand claimed.
NoSolutionExplanation ExplainNoSolution(const std::vector<std::pair<Question, Answer>>& answered,
                                        const std::vector<std::string>& obstacles, const std::string& target);

}  // namespace qtree::taskplan
