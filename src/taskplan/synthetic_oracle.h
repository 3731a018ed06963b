// A scripted oracle read from YAML, for tests and benchmarks of the task layer.
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// The most obstacles a synthetic problem may have (the planners stay within seconds).
constexpr size_t kMaxSyntheticObjects = 500;

// Feasibility from access sets: X is relocatable once every object of one of its sets was
// relocated (the order does not matter, the paper's Assumption 2). Objects not in `access` are
// never relocatable.
class SyntheticOracle : public FeasibilityOracle {
 public:
  // Reads the YAML file (target, objects, access). Throws InputError with file:line for
  // unknown names, a missing target, duplicates, or a malformed structure.
  static SyntheticOracle FromFile(const std::string& path);
  SyntheticOracle(std::string target, std::vector<std::string> obstacles,
                  std::map<std::string, std::vector<std::set<std::string>>> access,
                  std::string content_hash = "");
  SyntheticOracle(const SyntheticOracle& other)
      : FeasibilityOracle(),
        target_(other.target_),
        obstacles_(other.obstacles_),
        access_(other.access_),
        hash_(other.hash_),
        masks_(other.masks_),
        published_(other.published_) {}

  // The published figures the problem was fitted to (the file's optional `paper` key): per
  // policy name, the mean episodes, MP calls and 1st* of the paper's table. Empty when none.
  using Published = std::map<std::string, std::array<double, 3>>;
  const Published& published() const { return published_; }
  void set_published(Published p) { published_ = std::move(p); }

  std::vector<std::string> Obstacles() const override { return obstacles_; }
  std::string Target() const override { return target_; }
  std::string ContentHash() const override { return hash_; }
  bool SetDependent() const override { return true; }
  bool FeasibleForSet(const ObjectSet& relocated, int object) const override;
  bool AssumptionsByConstruction() const override { return true; }

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override;

 private:
  std::string target_;
  std::vector<std::string> obstacles_;
  std::map<std::string, std::vector<std::set<std::string>>> access_;
  std::string hash_;
  // per object index (obstacles, then the target): its access sets as object sets
  std::vector<std::vector<ObjectSet>> masks_;
  Published published_;
};

}  // namespace qtree::taskplan
