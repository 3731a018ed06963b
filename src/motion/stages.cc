// The search over grasps and destinations, and the stage helpers that need no physics.
#include "motion/stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "common/format.h"

namespace qtree::motion {

namespace {

// The joint path the STPIK check took through a relocation: the turn about the base, the
// approach and lift, the carry and retreat, the way home (each check's configurations, one a
// control step of the check's rate).
std::vector<sim::ArmVector> CheckedPath(const CheckedMove& approach, const CheckedMove& transfer) {
  std::vector<sim::ArmVector> path;
  auto add = [&](const control::TrackResult& r) { path.insert(path.end(), r.q.begin(), r.q.end()); };
  for (const CheckedMove* m : {&approach, &transfer}) {
    add(m->transit);
    for (const CheckedPhase& phase : m->phases) add(phase.check);
    add(m->homing);
  }
  return path;
}

// Adds the seconds a call takes to *total.
template <class F>
auto Timed(double* total, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  struct Add {
    double* total;
    std::chrono::steady_clock::time_point t0;
    ~Add() { *total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
  } add{total, t0};
  return f();
}

// What the search has learnt so far: the last refusal, the first in physics, the blocker sets.
struct Refusals {
  Refusal last{RelocationStatus::kOccluded, Stage::kPlanning, "", {}};
  std::optional<Refusal> physics;  // a planned and checked move that the physics refused
  std::vector<std::vector<std::string>> blockers;
  int at_the_table = 0;  // grasps whose hand would touch the table
  std::string square_refused;  // why the first grasp square to the object's sides was refused
  double square_off_bearing = -1.0;  // the least angle off the bearing of those refused (rad; -1: none)

  // Adds a refusal of grasp `g` before the physics.
  void AddBefore(const GraspCandidate& g, const Refusal& r) {
    if (g.off_square == 0.0) {
      if (square_refused.empty()) square_refused = r.detail;
      square_off_bearing = square_off_bearing < 0.0 ? g.off_bearing : std::min(square_off_bearing, g.off_bearing);
    }
    Add(r);
  }

  void Add(const Refusal& r) {
    last = r;
    if (r.stage == Stage::kPhysics && !physics) physics = r;
    if (!r.blockers.empty()) blockers.push_back(r.blockers);
  }
};

// The refused answer from what the search met.
Relocation Refused(const Refusals& seen, const std::set<std::string>& settled) {
  Relocation out;
  // a set naming an object that is not to be moved again cannot clear its approach
  std::vector<std::vector<std::string>> open;
  for (const std::vector<std::string>& set : seen.blockers) {
    if (std::none_of(set.begin(), set.end(), [&](const std::string& n) { return settled.count(n) != 0; })) {
      open.push_back(set);
    }
  }
  out.blockers = MinimalSets(open);
  // a move that got as far as the physics says most: why the physics refused it
  const Refusal& telling = seen.physics ? *seen.physics : seen.last;
  out.status = telling.status;
  out.refused_at = telling.stage;
  out.detail = !telling.detail.empty() ? telling.detail
               : seen.blockers.empty() && seen.at_the_table > 0
                   ? "every side grasp would put the hand on the table: the object is too low for it"
               : seen.blockers.empty() ? "no side grasp can reach the object"
                                         : "every approach is blocked";
  if (seen.blockers.empty() && out.status == RelocationStatus::kOccluded) out.status = RelocationStatus::kNoGrasp;
  // the arm could not take a flat-sided object square to its sides, every such heading far off
  // the bearing from the base (its narrow side facing the base: the hand would come from aside)
  constexpr double kFarOff = 60.0 * M_PI / 180.0;
  if (out.status == RelocationStatus::kNoIk && seen.blockers.empty() && seen.square_off_bearing > kFarOff) {
    out.detail += Format(" (square to its sides the hand comes %.0f deg or more off the bearing from the base)",
                         seen.square_off_bearing * 180.0 / M_PI);
  }
  // objects in the way of some approaches, the others impossible whatever is moved: occluded
  // (the detail says why the clear approaches failed)
  if (!out.blockers.empty()) out.status = RelocationStatus::kOccluded;
  return out;
}

// The answer when the object's shape left no grasp: no blockers, since no relocation of others
// makes the object narrower.
Relocation RefusedByShape(const Refusal& r) {
  Relocation none;
  none.status = r.status;
  none.refused_at = r.stage;
  none.detail = r.detail;
  return none;
}

// The answer when every destination is taken.
Relocation NoPlace() {
  Relocation none;
  none.status = RelocationStatus::kNoPlace;
  none.refused_at = Stage::kPlanning;
  none.detail = "no free place to put the object";
  return none;
}

// A physics refusal that comes from how the hand held the object, not from where it went.
bool GripFailure(RelocationStatus s) {
  return s == RelocationStatus::kGraspSlipped || s == RelocationStatus::kGraspFailed ||
         s == RelocationStatus::kMisplaced;
}

// A grip that failed with a grasp turned off square to a flat-sided object's sides (the
// fingers then meet its edges) says so, and why the square grasps were not taken.
Refusal OffSquareNoted(Refusal r, const GraspCandidate& g, const std::string& square_refused) {
  constexpr double kNoted = 2.0 * M_PI / 180.0;
  if (!GripFailure(r.status) || g.off_square < kNoted) return r;
  r.detail += Format(" (taken %.0f deg off square to its sides", g.off_square * 180.0 / M_PI);
  r.detail += square_refused.empty() ? ")" : "; square to them: " + square_refused + ")";
  return r;
}

// The carry to `d` planned and checked, or (when refused) the one round the base; nullopt when
// neither passes. Only the first carry's refusal is added to *seen: it says why the place failed.
std::optional<CheckedMove> PlanAndCheckTransfer(RelocationStages& stages, const GraspCandidate& g,
                                                const CheckedMove& approach, const Destination& d,
                                                RelocationTiming* timing, Refusals* seen) {
  const StageResult<ToolPaths> carry = Timed(&timing->planning, [&] { return stages.PlanTransfer(g, d); });
  if (carry.ok()) {
    StageResult<CheckedMove> checked = Timed(&timing->stpik_check, [&] { return stages.CheckTransfer(approach, *carry.value, d); });
    if (checked.ok()) return std::move(checked.value);
    seen->Add(checked.refusal);
  } else {
    seen->Add(carry.refusal);
  }
  const std::optional<ToolPaths> around = Timed(&timing->planning, [&] { return stages.PlanTransferAround(g, d); });
  if (!around) return std::nullopt;
  return Timed(&timing->stpik_check, [&] { return stages.CheckTransfer(approach, *around, d); }).value;
}

}  // namespace

Relocation SearchRelocation(RelocationStages& stages, const std::vector<Destination>& destinations,
                            const std::set<std::string>& settled, const SearchLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  RelocationTiming timing;
  auto answer = [&](Relocation r) {
    r.timing = timing;
    r.timing.simulated = stages.SimulatedSeconds();
    r.timing.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  if (destinations.empty()) return answer(NoPlace());
  Refusals seen;
  int executions = 0;
  const std::vector<GraspCandidate> grasps = Timed(&timing.grasps, [&] { return stages.Grasps(); });
  if (grasps.empty()) {
    if (const std::optional<Refusal> r = stages.GraspRefusal()) return answer(RefusedByShape(*r));
  }
  for (const GraspCandidate& g : grasps) {
    const auto in_way = Timed(&timing.grasps, [&] { return stages.Corridor(g); });
    if (!in_way) {  // the table itself is in the way
      ++seen.at_the_table;
      continue;
    }
    if (!in_way->empty()) {
      seen.blockers.push_back(*in_way);
      continue;
    }
    const StageResult<ToolPaths> to_grasp = Timed(&timing.planning, [&] { return stages.PlanApproach(g); });
    if (!to_grasp.ok()) {
      seen.AddBefore(g, to_grasp.refusal);
      continue;
    }
    const StageResult<CheckedMove> approach = Timed(&timing.stpik_check, [&] { return stages.CheckApproach(*to_grasp.value); });
    if (!approach.ok()) {
      seen.AddBefore(g, approach.refusal);
      continue;
    }
    for (const Destination& d : destinations) {
      const std::optional<CheckedMove> transfer = PlanAndCheckTransfer(stages, g, *approach.value, d, &timing, &seen);
      if (!transfer) continue;
      Relocation done;
      done.feasible = true;
      done.status = RelocationStatus::kFeasible;
      done.approach_yaw = g.yaw;
      done.destination = d;
      if (!limits.physics) {
        stages.SetDown(d);
        done.detail = "planned and checked (no physics)";
        if (limits.keep_checked_path) done.trajectory = CheckedPath(*approach.value, *transfer);
        return answer(done);
      }
      if (executions >= limits.physics_attempts) return answer(Refused(seen, settled));
      ++executions;
      const std::optional<Refusal> failed = Timed(&timing.physics, [&] {
        return stages.Execute(g, *approach.value, *transfer, d, &done.trajectory);
      });
      if (!failed) {
        done.detail = "relocated";
        return answer(done);
      }
      seen.Add(OffSquareNoted(*failed, g, seen.square_refused));
      if (executions >= limits.physics_attempts) return answer(Refused(seen, settled));
      // a grip that failed (slipped, lost, or left the object off its place) fails at every
      // destination: the next attempt takes another grasp
      if (GripFailure(failed->status)) break;
    }
  }
  return answer(Refused(seen, settled));
}

control::CartesianPath PathThrough(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                   const std::vector<ToolState>& states, const ToolSpeed& speed) {
  std::vector<control::Waypoint> wps;
  wps.push_back({0.0, p0, Eigen::Quaterniond(R0)});
  double t = 0.0;
  for (const ToolState& s : states) {
    const Eigen::Quaterniond q(SideGraspRotation(s.yaw));
    const double d = (s.p - wps.back().p).norm();
    const double a = wps.back().q.angularDistance(q);
    if (d < 1e-6 && a < 1e-6) continue;
    t += std::max({0.3, 1.875 * d / speed.linear, 1.875 * a / speed.angular});
    wps.push_back({t, s.p, q});
  }
  return control::CartesianPath(wps);
}

CheckedPhase CheckAtSpeeds(const std::vector<ToolSpeed>& speeds,
                           const std::function<control::CartesianPath(const ToolSpeed&)>& timed,
                           const std::function<control::TrackResult(const control::CartesianPath&)>& check,
                           const control::StpikOptions& o, double share) {
  CheckedPhase phase;
  std::optional<CheckedPhase> passed;  // the first timing that passed, kept if no later one does
  for (size_t i = 0; i < speeds.size(); ++i) {
    phase.path = timed(speeds[i]);
    phase.check = check(phase.path);
    if (!phase.check.ok()) continue;
    const bool last = i + 1 == speeds.size();
    if (last || (phase.check.max_position_error <= share * o.path_position_tolerance &&
                 phase.check.max_orientation_error <= share * o.path_orientation_tolerance * M_PI / 180.0)) {
      return phase;
    }
    if (!passed) passed = phase;
  }
  return passed ? *passed : phase;
}

RelocationStatus StatusOf(control::TrackStatus s) {
  switch (s) {
    case control::TrackStatus::kOk: return RelocationStatus::kFeasible;
    case control::TrackStatus::kJointLimit: return RelocationStatus::kJointLimit;
    case control::TrackStatus::kSelfCollision: return RelocationStatus::kSelfCollision;
    case control::TrackStatus::kCollision: return RelocationStatus::kCollision;
    case control::TrackStatus::kContact: return RelocationStatus::kCollision;
    case control::TrackStatus::kTrackingError:
    case control::TrackStatus::kNotReached: return RelocationStatus::kNoIk;
  }
  return RelocationStatus::kNoIk;
}

std::vector<std::vector<std::string>> MinimalSets(std::vector<std::vector<std::string>> sets) {
  for (auto& s : sets) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
  std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  std::vector<std::vector<std::string>> out;
  for (const auto& s : sets) {
    bool covered = false;
    for (const auto& kept : out) {
      covered = covered || std::includes(s.begin(), s.end(), kept.begin(), kept.end());
    }
    if (!covered) out.push_back(s);
  }
  return out;
}

}  // namespace qtree::motion
