// The render commands: arguments in, the API's results out.
#include "cli/render_commands.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "api/export.h"
#include "api/render.h"
#include "api/util.h"
#include "cli/flags.h"
#include "common/error.h"
#include "common/format.h"

namespace qtree::cli {

void AddRenderCommands(CLI::App& app, int* code) {
  struct Args {
    std::string scene, plan, out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* render = app.add_subcommand("render", "draw a plan: PNG frames, keyframes, a top-view overview");
  render->add_option("SCENE", a->scene, "scene YAML file")->required();
  render->add_option("--plan", a->plan, "plan JSON (qtree plan --out)")->required();
  render->add_option("-o,--out", a->out, "output folder")->required();
  auto flags = std::make_shared<Flags<api::RenderOptions>>(render);
  render->callback([a, flags, code] {
    const api::RenderOptions options = flags->Get();
    api::Render(api::Scene::Load(a->scene), a->plan, a->out, options);
    *code = static_cast<int>(ExitCode::kOk);
  });

  auto e = std::make_shared<Args>();
  auto trajectory = std::make_shared<bool>(false);
  CLI::App* exp = app.add_subcommand("export", "a plan as an arm's controller takes it: --trajectory, each move's timed joint path (JSON and CSV)");
  exp->add_option("SCENE", e->scene, "scene YAML file")->required();
  exp->add_option("--plan", e->plan, "plan JSON (qtree plan --out)")->required();
  exp->add_option("-o,--out", e->out, "output folder (trajectory.json, trajectory.csv)")->required();
  exp->add_flag("--trajectory", *trajectory, "each move executed again in physics: its joint path at --rate");
  auto export_flags = std::make_shared<Flags<api::TrajectoryOptions>>(exp);
  exp->callback([e, trajectory, export_flags, code] {
    if (!*trajectory) throw InputError("qtree export: say what to export: --trajectory (the only export yet)");
    const api::TrajectoryOptions options = export_flags->Get();
    const api::TrajectoryResult r = api::ExportTrajectory(api::Scene::Load(e->scene), e->plan, e->out, options);
    std::cout << Format("exported %d moves, %d samples, %.1f s of motion: %s, %s\n", r.moves, r.samples, r.duration,
                        r.json.c_str(), r.csv.c_str())
              << std::flush;
    *code = static_cast<int>(ExitCode::kOk);
  });

  // the viewer is a program of its own (qtree-view, built beside qtree): its window's OpenGL
  // must not meet the off-screen renderer's OSMesa in one process
  CLI::App* view = app.add_subcommand("view", "the interactive viewer: qtree view SCENE [--plan P] [--cache C] (see qtree view --help)");
  view->prefix_command();
  view->set_help_flag();
  view->callback([view] {
    std::string viewer = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "qtree-view").string();
    if (access(viewer.c_str(), X_OK) != 0) viewer = api::FindProgram("qtree-view");
    if (viewer.empty()) throw InputError("qtree view: the viewer was not built (tools/setup installs libglfw3-dev; build again)");
    std::vector<std::string> args = {viewer};
    for (const std::string& x : view->remaining()) args.push_back(x);
    std::vector<char*> argv;
    for (std::string& x : args) argv.push_back(x.data());
    argv.push_back(nullptr);
    std::fflush(stdout);
    execv(viewer.c_str(), argv.data());
    throw InputError("qtree view: cannot start " + viewer);
  });

  auto r = std::make_shared<Args>();
  CLI::App* run = app.add_subcommand("run", "the main job: check, plan with physics, render");
  run->add_option("SCENE", r->scene, "scene YAML file")->required();
  run->add_option("-o,--out", r->out, "output folder (default: renders/<scene> in the current folder)");
  auto run_worlds = std::make_shared<std::pair<int, uint64_t>>(api::RunOptions{}.robust, api::RunOptions{}.world_seed);
  run->add_option("--robust", run_worlds->first,
                  "each move of the plan executed again in K perturbed worlds while it is drawn: its k / K (default 1; 0: none)");
  run->add_option("--world-seed", run_worlds->second, "the first perturbed world's seed (default 1)");
  run->callback([r, run_worlds, code] {
    api::RunOptions options;
    options.out = r->out;
    options.robust = run_worlds->first;
    options.world_seed = run_worlds->second;
    options.on_checked = [](const api::SceneReport& report) {
      std::cout << report.ToText() << "\nplanning with the blocker-guided search on the physics oracle\n" << std::flush;
    };
    const api::RunResult result = api::Run(api::Scene::Load(r->scene), options);
    std::cout << result.ToText() << std::flush;
    *code = static_cast<int>(result.outcome());
  });
}

}  // namespace qtree::cli
