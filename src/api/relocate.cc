// One relocation question on the motion layer.
#include "api/relocate.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "api/internal.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "oracle/physics_oracle.h"
#include "scene/scene_spec.h"

namespace qtree::api {

namespace {

using nlohmann::ordered_json;

// Refuses a name that is not a relocatable object of the scene.
void CheckMovable(const scene::SceneSpec& s, const char* option, const std::string& name) {
  const scene::ObjectSpec* o = s.Find(name);
  if (o == nullptr) {
    throw InputError(std::string(option) + ": no object named '" + name.substr(0, 64) + "' in " + s.source_file);
  }
  if (o->is_fixture) {
    throw InputError(std::string(option) + ": '" + name + "' is a fixture of " + s.source_file +
                     "; it is never relocated");
  }
}

Motion MotionOf(const motion::MotionRecord& r) {
  Motion m;
  m.fps = r.fps;
  m.qpos_index = r.qpos_index;
  for (const motion::RecordedFrame& f : r.frames) {
    m.times.push_back(f.time);
    m.phases.push_back(motion::PhaseName(f.phase));
    m.frames.emplace_back(f.values.begin(), f.values.end());
  }
  return m;
}

}  // namespace

std::vector<MarginFigure> MarginFiguresOf(const motion::Margins& margins) {
  std::vector<MarginFigure> out;
  auto visit = [&](const char* name, motion::Margin motion::Margins::*member, double factor) {
    const motion::Margin& m = margins.*member;
    if (!m.measured) return;
    // to the thousandth of the JSON's unit (a residual to 4 significant figures)
    auto rounded = [&](double x) {
      if (factor == 1.0 && std::string(name) == "solver_residual") return std::stod(Format("%.4g", x));
      return std::round(x * factor * 1e3) / 1e3;
    };
    out.push_back({name, rounded(m.value), rounded(m.limit), m.at_least, std::round(m.Headroom() * 1e3) / 1e3});
  };
  motion::Margins::Fields(visit);
  return out;
}

nlohmann::ordered_json MarginsJson(const std::vector<MarginFigure>& margins) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const MarginFigure& m : margins) {
    j[m.name] = {{"value", m.value}, {m.at_least ? "at_least" : "limit", m.limit}, {"headroom", m.headroom}};
  }
  return j;
}

motion::RelocationOptions MotionOptions(bool physics, double record_fps, double adjudicate_band,
                                        double reference_step) {
  motion::RelocationOptions o;
  o.physics = physics;
  o.record_fps = physics ? record_fps : 0.0;
  o.adjudicate_band = adjudicate_band;
  o.reference_timestep = reference_step;
  return o;
}

RelocationAnswer Relocate(const Scene& scene, const std::string& object, const std::vector<std::string>& after,
                          const RelocateOptions& options) {
  options.Validate();
  const scene::SceneSpec& s = scene.spec();
  for (const std::string& name : after) CheckMovable(s, "--after", name);
  CheckMovable(s, "--object", object);
  motion::RelocationOptions o =
      MotionOptions(!options.no_physics, options.record_fps, options.adjudicate_band, options.reference_step);
  o.keep_checked_path = options.no_physics;  // a kinematic answer carries its checked joint path
  oracle::PhysicsOracle oracle(s, o, 1);
  const taskplan::Answer a = oracle.Ask(after, object);
  const motion::Relocation& r = oracle.last();
  if (oracle.last_prefix_infeasible()) throw InputError("--after: " + r.detail);
  RelocationAnswer out;
  out.object = object;
  out.after = after;
  out.feasible = a.feasible;
  out.status = r.status;
  out.reason = a.reason;
  out.refused_at = r.refused_at;
  out.detail = r.detail;
  out.blockers = a.blockers;
  out.destination = r.destination;
  if (a.feasible && r.ways_closed >= 0) out.ways_closed = r.ways_closed;
  out.keep_ways = s.zone.keep_ways;
  out.physics = o.physics;
  if (r.grip.measured) {
    Grip g;
    g.weld = r.grip.weld;
    g.slip_mm = std::round(r.grip.slip * 1e4) / 10.0;  // m to mm, to a tenth
    g.tilt_in_hand_deg = std::round(r.grip.tilt_deg * 10.0) / 10.0;
    g.placed_tilt_deg = std::round(r.grip.placed_tilt_deg * 10.0) / 10.0;
    out.grip = g;
  }
  out.margins = MarginFiguresOf(r.margins);
  out.adjudicated = r.margins.adjudicated;
  out.dof = static_cast<int>(s.Arm().joints.size());
  for (const sim::ArmVector& q : r.trajectory) out.trajectory.emplace_back(q.data(), q.data() + out.dof);
  out.timing = r.timing;
  if (a.feasible && !r.record.empty()) out.motion = MotionOf(r.record);
  return out;
}

std::string RelocationAnswer::ToJson() const {
  ordered_json j;
  j["object"] = object;
  j["after"] = after;
  j["feasible"] = feasible;
  j["reason"] = reason;
  j["refused_at"] = StageName(refused_at);
  j["detail"] = detail;
  j["blockers"] = blockers;
  if (feasible) j["destination"] = destination;
  if (ways_closed) j["ways_closed"] = *ways_closed;
  j["physics"] = physics;
  if (grip) {
    j["grip"] = {{"held_by", grip->weld ? "weld" : "friction"},
                 {"slip_mm", grip->slip_mm},
                 {"tilt_in_hand_deg", grip->tilt_in_hand_deg},
                 {"placed_tilt_deg", grip->placed_tilt_deg}};
  }
  if (!margins.empty()) j["margins"] = MarginsJson(margins);
  if (adjudicated) j["adjudicated"] = true;
  j["trajectory_steps"] = trajectory.size();
  ordered_json& t = j["timing"] = ordered_json::object();
  auto timed = [&](const char* name, double Timing::*member, const char*) { t[name] = timing.*member; };
  Timing::Fields(timed);
  return j.dump(2);
}

std::string RelocationAnswer::ToText() const {
  std::string t = Format("%s: %s%s%s (%s)\n", object.c_str(), feasible ? "feasible" : "infeasible",
                         reason.empty() ? "" : ", ", reason.c_str(), detail.c_str());
  if (feasible) {
    t += Format("  put at (%.3f, %.3f)", destination[0], destination[1]);
    if (ways_closed && *ways_closed > 0) {
      t += Format(", where it closes %d way%s of objects still to move%s", *ways_closed, *ways_closed == 1 ? "" : "s",
                  keep_ways ? ": no free slot it could reach keeps them all open" : " (placement: first_come)");
    }
    t += "\n";
  }
  if (feasible && grip) {
    t += Format("  held by %s: slipped %.1f mm and turned %.1f deg in the hand, placed %.1f deg from upright\n",
                grip->weld ? "a weld" : "friction", grip->slip_mm, grip->tilt_in_hand_deg, grip->placed_tilt_deg);
  }
  if (!margins.empty()) {
    // the quantity closest to turning the verdict
    const MarginFigure* closest = &margins.front();
    for (const MarginFigure& m : margins) {
      // the verdict's own thresholds (the solver's are MuJoCo's, not the verdict's)
      const bool judged = m.name.rfind("solver_", 0) != 0;
      if (judged && m.headroom < closest->headroom) closest = &m;
    }
    t += Format("  closest to its limit: %s %g of %s %g (%.0f %% left)\n", closest->name.c_str(), closest->value,
                closest->at_least ? "at least" : "at most", closest->limit, 100.0 * closest->headroom);
  }
  for (const auto& set : blockers) t += "  blocked until relocated: " + Joined(set, " + ") + "\n";
  return t;
}

}  // namespace qtree::api
