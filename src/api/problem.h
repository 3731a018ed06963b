// What the task layer plans on: a scene (the motion layer answers), a synthetic problem, or any
// oracle a user writes (taskplan::FeasibilityOracle).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "api/options.h"
#include "api/scene.h"
#include "taskplan/oracle.h"

namespace qtree::taskplan {
class SyntheticOracle;
}

namespace qtree::api {

// The frame rate at which a scene's oracle with a cache records its moves (render's default):
// the cache's motion records are at this rate.
constexpr int kRecordFps = 30;

// A planning problem: where its answers come from.
class Problem {
 public:
  // The motion layer on this scene: physics, or planning and the STPIK check only
  // (PlanOptions::no_physics).
  static Problem OfScene(Scene scene);
  // A synthetic problem file (scenes/synthetic/*.yaml): answers from its blocker sets.
  static Problem LoadSynthetic(const std::string& path);
  // A user's oracle; `label` names it in results ("source"). Shared: its answers (and its
  // cache) persist across the plans made on it.
  // `kind` names what its answers rest on in results ("physics" for a distributed physics
  // oracle, say).
  static Problem OfOracle(std::shared_ptr<taskplan::FeasibilityOracle> oracle, std::string label = "custom",
                          std::string kind = "custom");
  // What the answers rest on: physics or kinematic (a scene, by the options), synthetic, or the
  // user oracle's kind.
  std::string Kind(const PlanOptions& options) const;

  // The scene, when the problem is one (else nullptr).
  const Scene* scene() const { return scene_ ? &*scene_ : nullptr; }
  bool synthetic() const { return !synthetic_path_.empty(); }
  // A synthetic problem's published figures (its `paper` key), by policy; empty otherwise.
  std::map<std::string, std::array<double, 3>> published() const;
  // The scene file, the synthetic file or the label.
  std::string source() const;
  // An oracle for one run: a fresh motion-layer oracle of the scene (recording its moves'
  // frames at `record_fps`, 0: none), a fresh copy of the synthetic problem, or the user's.
  std::shared_ptr<taskplan::FeasibilityOracle> MakeOracle(const PlanOptions& options, double record_fps = 0.0) const;

 private:
  Problem() = default;
  std::optional<Scene> scene_;
  std::string synthetic_path_;
  std::shared_ptr<const taskplan::SyntheticOracle> synthetic_;
  std::shared_ptr<taskplan::FeasibilityOracle> custom_;
  std::string label_, kind_;
};

}  // namespace qtree::api
