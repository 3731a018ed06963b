// Explaining a proven "no".
#include "taskplan/explain.h"

#include <algorithm>
#include <map>
#include <set>

namespace qtree::taskplan {

namespace {

std::string Set(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " + ") + n;
  return out;
}

}  // namespace

namespace {

// The refusals that tie the target off, with their prefixes: the target's, then those of the
// objects their alternatives name, breadth-first.
NoSolutionExplanation WithPrefixes(const std::vector<std::pair<Question, Answer>>& answered, const std::string& target) {
  NoSolutionExplanation e;
  std::vector<std::string> queue = {target};
  std::set<std::string> seen = {target};
  constexpr size_t kMost = 12;
  for (size_t k = 0; k < queue.size() && e.requirements.size() < kMost; ++k) {
    for (const auto& [q, a] : answered) {
      if (a.feasible || q.object != queue[k] || e.requirements.size() >= kMost) continue;
      e.requirements.push_back({q.object, q.relocated, a.blockers});
      for (const auto& alternative : a.blockers) {
        for (const std::string& n : alternative) {
          if (seen.insert(n).second) queue.push_back(n);
        }
      }
    }
  }
  e.found = !e.requirements.empty();
  return e;
}

}  // namespace

NoSolutionExplanation ExplainNoSolution(const std::vector<std::pair<Question, Answer>>& answered,
                                        const std::vector<std::string>& obstacles, const std::string& target) {
  // what the refusals at the start require; an object answered feasible there requires nothing
  std::map<std::string, std::vector<std::vector<std::string>>> needs;
  std::set<std::string> free;
  for (const auto& [q, a] : answered) {
    if (!q.relocated.empty()) continue;
    if (a.feasible) {
      free.insert(q.object);
    } else {
      needs[q.object] = a.blockers;
    }
  }
  // the objects that can be relocated eventually: free ones, and those with an alternative of
  // relocatable objects (never the target: it goes last); an object never asked counts as free
  std::set<std::string> can;
  for (const std::string& o : obstacles) {
    if (needs.count(o) == 0) can.insert(o);
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [object, alternatives] : needs) {
      if (object == target || can.count(object) > 0) continue;
      for (const auto& alternative : alternatives) {
        if (std::all_of(alternative.begin(), alternative.end(), [&](const std::string& n) { return can.count(n) > 0; })) {
          can.insert(object);
          grew = true;
          break;
        }
      }
    }
  }
  NoSolutionExplanation e;
  auto it = needs.find(target);
  if (it == needs.end()) return WithPrefixes(answered, target);
  for (const auto& alternative : it->second) {
    if (std::all_of(alternative.begin(), alternative.end(), [&](const std::string& n) { return can.count(n) > 0; })) {
      return WithPrefixes(answered, target);  // the answers at the start do not close the target off
    }
  }
  e.found = true;
  e.requirements.push_back({target, {}, it->second});
  // the stuck objects the target waits for, and what they wait for, breadth-first
  std::vector<std::string> queue;
  std::set<std::string> seen = {target};
  for (const auto& alternative : it->second) {
    for (const std::string& n : alternative) {
      if (can.count(n) == 0 && seen.insert(n).second) queue.push_back(n);
    }
  }
  for (size_t k = 0; k < queue.size(); ++k) {
    auto need = needs.find(queue[k]);
    e.requirements.push_back({queue[k], {}, need == needs.end() ? std::vector<std::vector<std::string>>{} : need->second});
    if (need == needs.end()) continue;
    for (const auto& alternative : need->second) {
      for (const std::string& n : alternative) {
        if (can.count(n) == 0 && seen.insert(n).second) queue.push_back(n);
      }
    }
  }
  // by hand: the target's smallest alternative's stuck members
  size_t best = SIZE_MAX;
  for (const auto& alternative : it->second) {
    std::vector<std::string> stuck;
    for (const std::string& n : alternative) {
      if (can.count(n) == 0) stuck.push_back(n);
    }
    if (!stuck.empty() && stuck.size() < best) {
      best = stuck.size();
      e.by_hand = stuck;
    }
  }
  if (it->second.empty()) e.by_hand.clear();
  return e;
}

std::string NoSolutionExplanation::ToText() const {
  if (!found) return "";
  std::string t;
  for (const Requirement& r : requirements) {
    std::string after;
    for (const std::string& n : r.after) after += (after.empty() ? "" : ", ") + n;
    t += "  " + r.object + (after.empty() ? "" : " (after " + after + ")") + " waits for ";
    if (r.alternatives.empty()) {
      t += "nothing that can be moved: no relocation of others opens it\n";
      continue;
    }
    std::string any;
    for (const auto& a : r.alternatives) any += (any.empty() ? "" : ", or ") + Set(a);
    t += any + "\n";
  }
  if (!by_hand.empty()) t += "  move by hand to break it: " + Set(by_hand) + "\n";
  return t;
}

}  // namespace qtree::taskplan
