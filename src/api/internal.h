// What the API's own operations share beyond the public headers (not installed).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "api/plan.h"
#include "api/relocate.h"
#include "api/render.h"
#include "sim/world.h"
#include <nlohmann/json.hpp>
#include "oracle/physics_oracle.h"

namespace qtree::api {

class FramesAhead;

// The margins a physics run measured, by name with their JSON units (rounded: a figure changes
// only where the physics did).
std::vector<MarginFigure> MarginFiguresOf(const motion::Margins& margins);

// The motion layer's options an API call asks with (the others the motion layer's defaults):
// physics or not, the frames kept (physics only) and the fidelity's adjudication.
motion::RelocationOptions MotionOptions(bool physics, double record_fps, double adjudicate_band,
                                        double reference_step);

// Per quantity, the margin of the moves that held in physics that came closest to its limit: a
// physics oracle's own, else those the oracle's extra carries (a Dask oracle's workers').
motion::Margins WorstHeldMargins(const taskplan::FeasibilityOracle& oracle);

// Where every object stands after each step of a plan, replayed on the oracle's world; throws
// InputError when a step does not replay.
std::vector<PlanStep> StepsOf(oracle::PhysicsOracle* oracle, const taskplan::Sequence& sequence);

// The lazy proof of Plan on `physics` (the scene's physics oracle, its cache loaded); the plan's
// moves verified by `verifier` when given (physics judged in perturbed worlds too), else by it.
// `on_verified` hears each candidate plan with how many of its moves are verified so far.
PlanResult PlanLazily(const Problem& problem, const PlanOptions& options, taskplan::FeasibilityOracle* physics,
                      taskplan::FeasibilityOracle* verifier = nullptr,
                      const std::function<void(const taskplan::Sequence&, size_t)>& on_verified = {});

// Lays `dot` out with Graphviz into `path` (.svg or .png; .dot: the text itself), atomically.
void WriteTreePicture(const std::string& dot, const std::string& path);

// Draws `sequence` (its steps checked against `steps` where they say) into `out_dir`, the moves
// `oracle` recorded (null: simulated again); `label` names the plan in messages. The frames
// `ahead` drew while the plan was verified (when given: its scratch folder) are kept.
RenderResult RenderSteps(const Scene& scene, const taskplan::Sequence& sequence, const std::vector<PlanStep>& steps,
                         const std::string& label, const std::string& out_dir, const RenderOptions& options,
                         const oracle::PhysicsOracle* oracle, FramesAhead* ahead = nullptr);

// Refuses a replay whose object positions after step k (the world's state) are not where the
// plan file `plan` (at `plan_path`, in messages) put them; a plan without steps passes.
void CheckReplayMatches(const nlohmann::ordered_json& plan, size_t k, const sim::World& world,
                        const scene::SceneSpec& s, const std::string& plan_path);

// The report page (index.html) of a main job.
std::string ReportPage(const RunResult& r, const oracle::PhysicsOracle& oracle);

// Render() drawing the moves `oracle` recorded (null: simulated again).
RenderResult RenderWithOracle(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                              const RenderOptions& options, const oracle::PhysicsOracle* oracle);

}  // namespace qtree::api
