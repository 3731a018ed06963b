// The scripted oracle.
#include "taskplan/synthetic_oracle.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/error.h"
#include "common/files.h"
#include "common/yaml_reader.h"
#include "taskplan/qtree.h"

namespace qtree::taskplan {

SyntheticOracle::SyntheticOracle(std::string target, std::vector<std::string> obstacles,
                                 std::map<std::string, std::vector<std::set<std::string>>> access,
                                 std::string content_hash)
    : target_(std::move(target)),
      obstacles_(std::move(obstacles)),
      access_(std::move(access)),
      hash_(std::move(content_hash)) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < obstacles_.size(); ++i) index[obstacles_[i]] = static_cast<int>(i);
  index[target_] = static_cast<int>(obstacles_.size());
  const int n = static_cast<int>(obstacles_.size()) + 1;
  masks_.resize(n);
  for (const auto& [name, sets] : access_) {
    auto at = index.find(name);
    if (at == index.end()) continue;
    for (const std::set<std::string>& set : sets) {
      ObjectSet mask(n);
      for (const std::string& m : set) {
        if (index.count(m) != 0) mask.Insert(index.at(m));
      }
      masks_[at->second].push_back(mask);
    }
  }
}

bool SyntheticOracle::FeasibleForSet(const ObjectSet& relocated, int object) const {
  if (relocated.Contains(object)) return false;
  for (const ObjectSet& set : masks_[object]) {
    if (set.SubsetOf(relocated)) return true;
  }
  return false;
}

namespace {

// The optional `paper` key: the published figures by policy.
SyntheticOracle::Published ReadPublished(MapReader& r) {
  SyntheticOracle::Published published;
  if (YAML::Node n = r.Child("paper", false); n.IsDefined()) {
    // the published figures: {policy: [episodes, MP calls, 1st*]}
    if (!n.IsMap()) {
      r.ProblemAt(n, "paper: expected a map from policy to [episodes, MP calls, 1st*]");
    } else {
      for (const auto& entry : n) {
        const std::string policy = entry.first.as<std::string>("");
        bool known_policy = true;
        try {
          ParsePolicy(policy);
        } catch (const InputError&) {
          known_policy = false;
        }
        std::array<double, 3> v = {0, 0, 0};
        bool numbers = entry.second.IsSequence() && entry.second.size() == 3;
        for (size_t i = 0; numbers && i < 3; ++i) {
          try {
            v[i] = entry.second[i].as<double>();
            numbers = std::isfinite(v[i]) && v[i] >= 0;
          } catch (const YAML::Exception&) {
            numbers = false;
          }
        }
        if (!known_policy) {
          r.ProblemAt(entry.first, "paper: unknown policy '" + policy + "' (expected rnd, lrnd, hlrnd, heg or bheg)");
        } else if (!numbers) {
          r.ProblemAt(entry.second, "paper." + policy + ": expected [episodes, MP calls, 1st*], three non-negative numbers");
        } else {
          published[policy] = v;
        }
      }
    }
  }
  return published;
}

// The file's `objects`: valid, distinct names other than the target's, at most
// kMaxSyntheticObjects; each also put in *known.
std::vector<std::string> ReadObjects(MapReader& r, const std::string& target, std::set<std::string>* known_out) {
  std::set<std::string>& known = *known_out;
  std::vector<std::string> objects;
  if (YAML::Node n = r.Child("objects", true); n.IsDefined()) {
    if (!n.IsSequence()) {
      r.ProblemAt(n, "objects: expected a list of names");
    } else {
      for (const YAML::Node& o : n) {
        if (!o.IsScalar() || !IsValidName(o.Scalar())) {
          r.ProblemAt(o, std::string("objects: expected ") + kNameRule);
        } else if (objects.size() >= kMaxSyntheticObjects) {
          r.ProblemAt(o, "objects: expected at most " + std::to_string(kMaxSyntheticObjects) + " objects");
          break;
        } else if (o.Scalar() == target) {
          r.ProblemAt(o, "objects: the target '" + target + "' must not be listed as an obstacle");
        } else if (!known.insert(o.Scalar()).second) {
          r.ProblemAt(o, "objects: duplicate name '" + o.Scalar() + "'");
        } else {
          objects.push_back(o.Scalar());
        }
      }
    }
  }
  return objects;
}

}  // namespace

SyntheticOracle SyntheticOracle::FromFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  ProblemList problems(path);
  MapReader r(root, "synthetic oracle", &problems);
  if (!r.ok()) problems.ThrowIfAny();
  const std::string target = r.String("target");
  if (r.Has("target") && !IsValidName(target)) r.Problem("target", std::string("expected ") + kNameRule);
  std::set<std::string> known;
  const std::vector<std::string> objects = ReadObjects(r, target, &known);
  if (!target.empty()) known.insert(target);
  std::map<std::string, std::vector<std::set<std::string>>> access;
  if (YAML::Node n = r.Child("access", true); n.IsDefined()) {
    if (!n.IsMap()) {
      r.ProblemAt(n, "access: expected a map from object to a list of sets");
    } else {
      for (const auto& entry : n) {
        const std::string name = entry.first.as<std::string>("");
        if (known.count(name) == 0) {
          r.ProblemAt(entry.first, "access: unknown object '" + name + "'");
          continue;
        }
        if (!entry.second.IsSequence()) {
          r.ProblemAt(entry.second, "access." + name + ": expected a list of sets, e.g. [[A, B], [C]]");
          continue;
        }
        std::vector<std::set<std::string>> sets;
        for (const YAML::Node& set : entry.second) {
          if (!set.IsSequence()) {
            r.ProblemAt(set, "access." + name + ": expected a set as a list of names");
            continue;
          }
          std::set<std::string> members;
          for (const YAML::Node& m : set) {
            const std::string member = m.IsScalar() ? m.Scalar() : "";
            if (known.count(member) == 0) {
              r.ProblemAt(m, "access." + name + ": unknown object '" + member + "'");
            } else if (member == target) {
              r.ProblemAt(m, "access." + name + ": the target cannot be relocated before others");
            } else if (member == name) {
              r.ProblemAt(m, "access." + name + ": an object cannot wait for itself");
            } else {
              members.insert(member);
            }
          }
          sets.push_back(members);
        }
        access[name] = sets;
      }
      if (!target.empty() && access.count(target) == 0) {
        r.ProblemAt(n, "access: the target '" + target + "' is missing (expected its access sets)");
      }
    }
  }
  Published published = ReadPublished(r);
  r.Finish();
  problems.ThrowIfAny();
  // the content hash: the file's bytes (FNV-1a)
  SyntheticOracle o(target, objects, access, "synthetic:" + Hex(Fnv1a(ReadFile(path))));
  o.set_published(std::move(published));
  return o;
}

Answer SyntheticOracle::DoAsk(const Sequence& relocated, const std::string& object) {
  const std::set<std::string> done(relocated.begin(), relocated.end());
  Answer a;
  auto it = access_.find(object);
  if (done.count(object) > 0) {
    a.reason = "already_relocated";
    return a;
  }
  if (it == access_.end() || it->second.empty()) {
    a.reason = "never_relocatable";
    return a;
  }
  for (const std::set<std::string>& set : it->second) {
    std::vector<std::string> missing;
    for (const std::string& m : set) {
      if (done.count(m) == 0) missing.push_back(m);
    }
    if (missing.empty()) {
      a.feasible = true;
      a.reason.clear();
      a.blockers.clear();
      return a;
    }
    a.blockers.push_back(missing);
  }
  a.reason = "occluded";
  return a;
}

}  // namespace qtree::taskplan
