// The render commands: render (replay a plan and draw it) and run (the main job).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "oracle/physics_oracle.h"

namespace qtree::cli {

// Options of `qtree render`.
struct RenderArgs {
  std::string scene, plan, out_dir, camera, video;
  std::string cache;  // an oracle cache (plan --cache) whose motion records are drawn
  int fps = 30, width = 640, height = 480;
  int threads = 2;  // one draws the frames, the others (at least one) encode them
};

// Draws a plan into args.out_dir (all or nothing): numbered frames, a keyframes sheet, a top
// view of where each object went (overview.png) and plan.json. The moves' frames come from the
// oracle's records when it simulated them (`oracle` may be null), else from simulating the
// plan again from the start; either way the objects must end where the plan says.
int RenderPlan(const RenderArgs& args, const oracle::PhysicsOracle* oracle = nullptr);

// The caption of a frame of step `step` (0-based; `steps` or more: after the plan).
std::string RenderCaption(size_t step, size_t steps, const std::string& object, const std::string& phase);

// The main job: check the scene, plan with the blocker-guided planner on the physics oracle,
// render the plan to renders/<scene>/.
int MainJob(const std::string& path);

// Adds `render` and `run` to the app; a command's exit code goes to *code.
void AddRenderCommands(CLI::App& app, int* code);

}  // namespace qtree::cli
