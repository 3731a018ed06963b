// The feasibility oracle: what the task layer asks the motion layer, counted and cached.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace qtree::taskplan {

// Objects relocated so far, in order.
using Sequence = std::vector<std::string>;

// The motion layer's answer to "relocate X after these".
struct Answer {
  bool feasible = false;
  std::string reason;  // "" when feasible; "occluded", "no_ik", "never_relocatable", ...
  // Alternatives: X stays infeasible until every object of at least one set is relocated.
  // Empty when no relocation of others can help.
  std::vector<std::vector<std::string>> blockers;

  bool operator==(const Answer& o) const {
    return feasible == o.feasible && reason == o.reason && blockers == o.blockers;
  }
};

// Base of every oracle. Ask() is the public, non-virtual call: it answers from the cache and
// counts; implementations override DoAsk(). Thread-safe.
class FeasibilityOracle {
 public:
  virtual ~FeasibilityOracle() = default;

  // Whether `object` can be relocated after `relocated` (in that order).
  Answer Ask(const Sequence& relocated, const std::string& object);

  // The obstacles (in a fixed order) and the target.
  virtual std::vector<std::string> Obstacles() const = 0;
  virtual std::string Target() const = 0;
  // A hash of everything the answers depend on (scene content, options); keys the disk cache.
  virtual std::string ContentHash() const = 0;

  // Calls that reached DoAsk (the motion layer really ran).
  int computed_calls() const;
  // Distinct (sequence, object) pairs asked through Ask() since construction or ResetCounts().
  int distinct_queries() const;
  void ResetCounts();

  // Loads answers from a cache file written by SaveCache. A missing file is fine; a file of
  // another format version, for other content, or corrupt, is ignored with a warning on stderr
  // (and overwritten by the next SaveCache). Returns the number of answers loaded.
  int LoadCache(const std::string& path);
  // Writes every answer known to the cache file (atomically).
  void SaveCache(const std::string& path) const;

  static constexpr int kCacheVersion = 1;

 protected:
  virtual Answer DoAsk(const Sequence& relocated, const std::string& object) = 0;

 private:
  static std::string Key(const Sequence& relocated, const std::string& object);

  mutable std::mutex mutex_;
  std::map<std::string, Answer> cache_;
  std::map<std::string, bool> asked_;
  int computed_calls_ = 0;
};

}  // namespace qtree::taskplan
