// Each move of a plan executed again in physics, its joint path sampled and written.
#include "api/export.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <set>

#include "api/frames.h"
#include "api/internal.h"
#include "api/plan_file.h"
#include "api/util.h"
#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "motion/relocator.h"
#include "sim/world.h"

namespace qtree::api {

namespace {

using nlohmann::ordered_json;

// One sample of a move: when, what the arm was doing, where it was, what it was told.
struct Sample {
  double t = 0.0;  // on the world's clock (s)
  std::string phase;
  std::vector<double> q, qd, target, finger_target, finger_q;
};

// Samples a world at `rate`: at the first step at or after each time k / rate; a step back in
// time (an execution restored and tried again, or judged again at the reference fidelity)
// drops the samples after it.
class Sampler {
 public:
  explicit Sampler(double rate) : rate_(rate) {}
  void OnStep(const sim::World& w) {
    const double t = w.data()->time;
    if (!samples_.empty() && t < samples_.back().t - 1e-12) {
      while (!samples_.empty() && samples_.back().t > t - 1e-12) samples_.pop_back();
      next_ = 0;
    }
    if (next_ == 0) next_ = static_cast<long>(std::floor(t * rate_ - 1e-6)) + 1;
    if (t + 1e-9 < static_cast<double>(next_) / rate_) return;
    samples_.push_back({t, "", w.ArmQ(), w.ArmQdot(), w.ArmTargets(), w.FingerTargets(), w.FingerQ()});
    next_ = static_cast<long>(std::floor(t * rate_ + 1e-6)) + 1;
  }
  std::vector<Sample> Take() {
    next_ = 0;
    return std::move(samples_);
  }

 private:
  double rate_;
  long next_ = 0;
  std::vector<Sample> samples_;
};

// Each sample's phase: the recorded frame's at or before it (the frames are kept at the same
// rate by the same rule, so at the same steps).
void NamePhases(const motion::MotionRecord& record, std::vector<Sample>* samples) {
  size_t f = 0;
  for (Sample& s : *samples) {
    while (f + 1 < record.frames.size() && record.frames[f + 1].time <= s.t + 1e-9) ++f;
    const bool before = record.frames.empty() || record.frames[f].time > s.t + 1e-9;
    s.phase = motion::PhaseName(before ? motion::Phase::kApproach : record.frames[f].phase);
  }
}

// The CSV: a header naming each column by its joint or drive, one row per sample.
std::string Csv(const scene::ArmDescription& arm, const taskplan::Sequence& sequence,
                const std::vector<std::vector<Sample>>& moves, double t0) {
  std::string out = "move,object,phase,t";
  for (const char* what : {"q_", "qd_", "target_"}) {
    for (const std::string& j : arm.joints) out += "," + std::string(what) + j;
  }
  for (const char* what : {"finger_target_", "finger_q_"}) {
    for (const std::string& a : arm.finger_actuators) out += "," + std::string(what) + a;
  }
  out += "\n";
  for (size_t k = 0; k < moves.size(); ++k) {
    for (const Sample& s : moves[k]) {
      out += Format("%zu,%s,%s,%.6f", k + 1, sequence[k].c_str(), s.phase.c_str(), s.t - t0);
      for (const std::vector<double>* v : {&s.q, &s.qd, &s.target, &s.finger_target, &s.finger_q}) {
        for (double x : *v) out += Format(",%.6f", x);
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace

TrajectoryResult ExportTrajectory(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                                  const TrajectoryOptions& options) {
  options.Validate();
  const scene::SceneSpec& s = scene.spec();
  if (options.rate * s.physics.timestep > 1.0 + 1e-9) {
    throw InputError(Format("--rate: at most one sample per physics step (%g per second at the scene's %g ms step)",
                            1.0 / s.physics.timestep, 1e3 * s.physics.timestep));
  }
  ordered_json plan;
  const taskplan::Sequence sequence = ReadPlanFile(plan_path, s, scene.file(), &plan);
  const Scratch scratch(out_dir);
  motion::RelocationOptions relocation;
  relocation.record_fps = options.rate;  // the phases, at the samples' steps
  const motion::Relocator relocator(s, relocation);
  sim::World world(s);
  const double t0 = world.data()->time;
  Sampler sampler(options.rate);
  world.set_step_observer([&sampler](const sim::World& w) { sampler.OnStep(w); });
  std::vector<std::vector<Sample>> moves;
  ordered_json moves_json = ordered_json::array();
  TrajectoryResult r;
  for (size_t k = 0; k < sequence.size(); ++k) {
    ThrowIfInterrupted();
    const std::string& object = sequence[k];
    const std::set<std::string> done(sequence.begin(), sequence.begin() + static_cast<long>(k));
    const motion::Relocation moved = relocator.Relocate(world, object, motion::FreeDestinations(world, s, object, done));
    if (!moved.feasible) {
      throw InputError({InputProblem{plan_path, 0, 0, "the plan is infeasible in " + scene.file() + ": step " +
                                                          std::to_string(k + 1) + " (" + object + ") " +
                                                          motion::StatusName(moved.status) + ": " + moved.detail}});
    }
    CheckReplayMatches(plan, k, world, s, plan_path);
    moves.push_back(sampler.Take());
    NamePhases(moved.record, &moves.back());
    ordered_json samples = ordered_json::array();
    for (const Sample& x : moves.back()) {
      samples.push_back({{"t", Micro(x.t - t0)}, {"phase", x.phase}, {"q", Micro(x.q)}, {"qd", Micro(x.qd)},
                         {"target", Micro(x.target)}, {"finger_target", Micro(x.finger_target)},
                         {"finger_q", Micro(x.finger_q)}});
    }
    const double start = moves.back().empty() ? 0.0 : moves.back().front().t - t0;
    const double end = moves.back().empty() ? 0.0 : moves.back().back().t - t0;
    moves_json.push_back({{"object", object}, {"start", Micro(start)}, {"end", Micro(end)}, {"samples", samples}});
    r.samples += static_cast<int>(moves.back().size());
    r.duration += end - start;
    if (!options.quiet) {
      std::fprintf(stderr, "export: step %zu/%zu %s executed, %zu samples\n", k + 1, sequence.size(), object.c_str(),
                   moves.back().size());
    }
  }
  world.set_step_observer(nullptr);
  const scene::ArmDescription& arm = world.arm();
  const ordered_json out = {{"scene", scene.file()},
                            {"plan", plan_path},
                            {"arm", arm.name},
                            {"rate", options.rate},
                            {"sequence", sequence},
                            {"joints", arm.joints},
                            {"finger_drives", arm.finger_actuators},
                            {"units", {{"t", "s from the plan's start"},
                                       {"q", "rad (m for a slide joint)"},
                                       {"qd", "rad/s (m/s)"},
                                       {"target", "the servo's position target, as q"},
                                       {"finger_target", "the drive's position target (rad or m)"},
                                       {"finger_q", "the drive's joint position (rad or m)"}}},
                            {"moves", moves_json}};
  WriteText(scratch.File("trajectory.json"), out.dump(1) + "\n");
  WriteText(scratch.File("trajectory.csv"), Csv(arm, sequence, moves, t0));
  scratch.MoveIntoPlace();
  r.json = out_dir + "/trajectory.json";
  r.csv = out_dir + "/trajectory.csv";
  r.moves = static_cast<int>(sequence.size());
  return r;
}

}  // namespace qtree::api
