// The physics-backed feasibility oracle.
#include "cli/physics_oracle.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace qtree::cli {

namespace {

std::string PrefixKey(const taskplan::Sequence& s) {
  std::string k;
  for (const std::string& x : s) k += x + ",";
  return k;
}

uint64_t Fnv(const std::string& bytes, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

PhysicsOracle::PhysicsOracle(const scene::SceneSpec& scene, motion::RelocationOptions options)
    : scene_(scene), relocator_(scene, options), world_(std::make_unique<sim::World>(scene)) {
  after_[""] = world_->Save();
  // everything the answers depend on: the scene file, the arm model and the options
  uint64_t h = Fnv(FileBytes(scene.source_file));
  h = Fnv(FileBytes(scene::ArmModelPath()), h);
  // (kAnswersRevision changes with the relocation logic itself)
  char opts[512];
  std::snprintf(opts, sizeof opts, "%d %d %g %g %g %g %g %g %g %g %d %g %g %g %d",
                motion::kAnswersRevision, options.physics, options.linear_speed, options.angular_speed,
                options.careful_linear_speed, options.careful_angular_speed, options.check_rate,
                options.homing_speed, options.safe_height, options.close_time, options.grasp.headings,
                options.grasp.max_off_bearing, options.grasp.standoff, options.grasp.lift,
                options.physics_attempts);
  std::string unperceived;
  for (const std::string& n : options.unperceived) unperceived += n + ",";
  h = Fnv(opts + unperceived, h);
  char hex[32];
  std::snprintf(hex, sizeof hex, "scene:%016llx", static_cast<unsigned long long>(h));
  hash_ = hex;
}

std::vector<std::string> PhysicsOracle::Obstacles() const {
  std::vector<std::string> names;
  for (const scene::ObjectSpec& o : scene_.obstacles) names.push_back(o.name);
  return names;
}

bool PhysicsOracle::Reach(const taskplan::Sequence& prefix, std::string* why) {
  // the longest cached prefix, then relocate the rest in order
  size_t known = prefix.size();
  while (after_.count(PrefixKey(taskplan::Sequence(prefix.begin(), prefix.begin() + known))) == 0) --known;
  world_->Restore(after_.at(PrefixKey(taskplan::Sequence(prefix.begin(), prefix.begin() + known))));
  for (size_t i = known; i < prefix.size(); ++i) {
    const motion::Relocation r = relocator_.Relocate(*world_, prefix[i], motion::FreeDestinations(*world_, scene_, prefix[i]));
    if (!r.feasible) {
      *why = prefix[i] + " cannot be relocated after the ones before it (" + r.reason + ")";
      return false;
    }
    after_[PrefixKey(taskplan::Sequence(prefix.begin(), prefix.begin() + i + 1))] = world_->Save();
  }
  return true;
}

taskplan::Answer PhysicsOracle::DoAsk(const taskplan::Sequence& relocated, const std::string& object) {
  taskplan::Answer a;
  std::string why;
  if (!Reach(relocated, &why)) {
    a.reason = "prefix_infeasible";
    last_ = motion::Relocation{};
    last_.reason = a.reason;
    last_.detail = why;
    return a;
  }
  last_ = relocator_.Relocate(*world_, object, motion::FreeDestinations(*world_, scene_, object),
                              std::set<std::string>(relocated.begin(), relocated.end()));
  CallRecord record;
  record.seconds = last_.timing.count("total") != 0 ? last_.timing.at("total") : 0.0;
  auto spent = [&](const char* phase) { return last_.timing.count(phase) != 0 && last_.timing.at(phase) > 0.0; };
  record.outcome = last_.feasible        ? "feasible"
                   : spent("physics")    ? "refused_in_physics"
                   : spent("stpik_check") ? "refused_in_check"
                                          : "refused_in_planning";
  calls_.push_back(record);
  a.feasible = last_.feasible;
  a.reason = last_.reason;
  a.blockers = last_.blockers;
  if (last_.feasible) {
    taskplan::Sequence next = relocated;
    next.push_back(object);
    after_[PrefixKey(next)] = world_->Save();
  }
  return a;
}

}  // namespace qtree::cli
