// The render commands: render (replay a plan and draw it) and run (the main job).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace qtree::cli {

// Options of `qtree render`.
struct RenderArgs {
  std::string scene, plan, out_dir, camera, video;
  int fps = 30, width = 640, height = 480;
};

// Replays a plan's relocations in physics from the initial state and writes numbered frames,
// a keyframes sheet and the per-step outcome into args.out_dir (all or nothing).
int RenderPlan(const RenderArgs& args);

// The main job: check the scene, plan with the blocker-guided planner on the physics oracle,
// render the plan to renders/<scene>/.
int MainJob(const std::string& path);

// Adds `render` and `run` to the app; a command's exit code goes to *code.
void AddRenderCommands(CLI::App& app, int* code);

}  // namespace qtree::cli
