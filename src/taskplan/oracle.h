// The feasibility oracle: what the task layer asks the motion layer, counted and cached.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "taskplan/object_set.h"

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

// The reason of an answer whose prefix the oracle could not replay (no refusal of the move).
inline constexpr const char* kPrefixInfeasible = "prefix_infeasible";

// One question: relocate `object` after `relocated` (in that order).
struct Question {
  Sequence relocated;
  std::string object;
};

// Base of every oracle. Ask() and AskMany() are the public, non-virtual calls: they answer
// from the cache and count; implementations override DoAsk() (and DoAskMany() to answer
// several questions at once). Thread-safe.
class FeasibilityOracle {
 public:
  virtual ~FeasibilityOracle() = default;

  // Whether `object` can be relocated after `relocated` (in that order).
  Answer Ask(const Sequence& relocated, const std::string& object);
  // The answers to independent questions, in their order; the questions not cached are
  // computed together (DoAskMany), so an implementation may answer them in parallel. Answers
  // and counts are the same as asking them one by one.
  std::vector<Answer> AskMany(const std::vector<Question>& questions);

  // The obstacles (in a fixed order) and the target.
  virtual std::vector<std::string> Obstacles() const = 0;
  virtual std::string Target() const = 0;
  // A hash of everything the answers depend on (scene content, options); keys the disk cache.
  virtual std::string ContentHash() const = 0;

  // Whether the answers depend only on which objects were relocated, not on their order. Such
  // an oracle also answers FeasibleForSet, uncounted and uncached, for counting by sets.
  virtual bool SetDependent() const { return false; }
  // Feasibility of object `object` (an index: obstacles in order, then the target) after the
  // objects of `relocated` (indices as well). Only for SetDependent() oracles; throws
  // std::logic_error otherwise.
  virtual bool FeasibleForSet(const ObjectSet& relocated, int object) const;
  // Whether the oracle satisfies, by construction, monotonicity (relocating one more object
  // never makes a feasible move infeasible) and sound blockers (a refused move stays refused
  // until one whole alternative of its blockers was relocated).
  virtual bool AssumptionsByConstruction() const { return false; }

  // Calls that reached DoAsk (the motion layer really ran).
  int computed_calls() const;
  // Distinct (sequence, object) pairs asked through Ask() since construction or ResetCounts().
  int distinct_queries() const;
  // The questions asked through Ask() and AskMany() since construction (or ResetCounts) with
  // their answers, in a fixed order.
  std::vector<std::pair<Question, Answer>> Answered() const;
  void ResetCounts();

  // What the cache keeps beyond the answers for the moves that reached `sequences` (a physics
  // oracle's motion records), in the cache's "extra" format; null when none. With AddExtra it
  // carries them from an oracle answering on another's behalf (a Dask worker) to the one whose
  // cache is written.
  virtual nlohmann::json ExtraOf(const std::vector<Sequence>& sequences) const {
    (void)sequences;
    return nullptr;
  }
  void AddExtra(const nlohmann::json& extra) {
    if (!extra.is_null()) LoadExtra(extra);
  }
  // Everything the oracle keeps beyond the answers, as its cache would write it (null: none).
  nlohmann::json Extra() const { return MergeExtra(nullptr); }

  // Loads answers from a cache file written by SaveCache. A missing file is fine; a file of
  // another format version, for other content, or corrupt, is ignored with a warning on stderr
  // (and overwritten by the next SaveCache). Returns the number of answers loaded.
  int LoadCache(const std::string& path);
  // Adds every answer known to the cache file, atomically: under an advisory lock
  // (`path`.lock) the file's own answers are read and kept, so that processes sharing it lose
  // none. A failure to write is a warning on stderr.
  void SaveCache(const std::string& path) const;

  static constexpr int kCacheVersion = 2;

  // A cache's "extra" entries by sequence: {"records": [{"sequence": [...], ...}], "margins": [...]}.
  struct ExtraEntries {
    std::map<std::string, nlohmann::json> records, margins;  // keyed by the sequence's JSON
    // Adds (over the same sequences') the well-formed entries of an extra (null: none).
    void Take(const nlohmann::json& extra);
    // The extra holding them, in key order (null when there are none).
    nlohmann::json ToJson() const;
  };

 protected:
  // What a kind of oracle keeps in its cache file beyond the answers (its "extra" field):
  // SaveCache writes MergeExtra(what the file holds, null when nothing); LoadCache hands the
  // file's to LoadExtra. By default there is none.
  virtual nlohmann::json MergeExtra(const nlohmann::json& on_disk) const {
    (void)on_disk;
    return nullptr;
  }
  virtual void LoadExtra(const nlohmann::json& extra) { (void)extra; }

  virtual Answer DoAsk(const Sequence& relocated, const std::string& object) = 0;
  // Default: DoAsk on each question in order.
  virtual std::vector<Answer> DoAskMany(const std::vector<Question>& questions);

 private:
  // A cached answer with its question.
  struct Entry {
    Question question;
    Answer answer;
  };
  // Reads a cache file for this oracle's content into `loaded`; false (with a warning when
  // `warn`) when it is missing, of another version or content, or corrupt.
  bool ReadCacheFile(const std::string& path, std::map<std::string, Entry>* loaded, bool warn,
                     nlohmann::json* extra = nullptr) const;
  // An unambiguous key: every name length-prefixed.
  static std::string Key(const Sequence& relocated, const std::string& object);

  mutable std::mutex mutex_;
  std::map<std::string, Entry> cache_;
  std::map<std::string, bool> asked_;
  int computed_calls_ = 0;
};

}  // namespace qtree::taskplan
