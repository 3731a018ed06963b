// Planning problems and the oracle each run gets.
#include "api/problem.h"

#include "api/internal.h"
#include "common/error.h"
#include "oracle/physics_oracle.h"
#include "taskplan/synthetic_oracle.h"

namespace qtree::api {

Problem Problem::OfScene(Scene scene) {
  Problem p;
  p.scene_ = std::move(scene);
  return p;
}

Problem Problem::LoadSynthetic(const std::string& path) {
  Problem p;
  p.synthetic_path_ = path;
  p.synthetic_ = std::make_shared<const taskplan::SyntheticOracle>(taskplan::SyntheticOracle::FromFile(path));
  return p;
}

Problem Problem::OfOracle(std::shared_ptr<taskplan::FeasibilityOracle> oracle, std::string label, std::string kind) {
  if (oracle == nullptr) throw InputError("a problem's oracle: expected an oracle, got none");
  Problem p;
  p.custom_ = std::move(oracle);
  p.label_ = std::move(label);
  p.kind_ = std::move(kind);
  return p;
}

std::map<std::string, std::array<double, 3>> Problem::published() const {
  return synthetic_ ? synthetic_->published() : std::map<std::string, std::array<double, 3>>{};
}

std::string Problem::Kind(const PlanOptions& options) const {
  if (scene_) return options.no_physics ? "kinematic" : "physics";
  if (synthetic_) return "synthetic";
  return kind_;
}

std::string Problem::source() const {
  if (scene_) return scene_->file();
  if (synthetic_) return synthetic_path_;
  return label_;
}

std::shared_ptr<taskplan::FeasibilityOracle> Problem::MakeOracle(const PlanOptions& options, double record_fps) const {
  if (options.oracle_threads < 1 || options.oracle_threads > 64) throw OptionError("oracle_threads", "expected 1 to 64");
  if (synthetic_) return std::make_shared<taskplan::SyntheticOracle>(*synthetic_);
  if (custom_) return custom_;
  const motion::RelocationOptions o =
      MotionOptions(!options.no_physics, record_fps, options.adjudicate_band, options.reference_step);
  return std::make_shared<oracle::PhysicsOracle>(scene_->spec(), o, options.oracle_threads);
}

}  // namespace qtree::api
