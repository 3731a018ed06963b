// The scene commands.
#include "cli/scene_commands.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/cli_util.h"
#include "cli/plan_commands.h"
#include "common/error.h"
#include "common/format.h"
#include "generate/solvable_scene.h"
#include "oracle/physics_oracle.h"
#include "render/renderer.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "sim/settle.h"
#include "sim/world.h"

namespace qtree::cli {

using nlohmann::ordered_json;
using oracle::PhysicsOracle;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

// Settles the scene and prints its summary; returns the exit code.
int SceneCheck(const std::string& path, bool json) {
  const scene::SceneSpec s = scene::LoadScene(path);
  sim::World world(s);
  const sim::SettleReport report = sim::Settle(world, s, 1.0);
  const std::vector<const scene::ObjectSpec*> objects = s.Objects();  // as the report lists them
  if (json) {
    ordered_json j;
    j["scene"] = s.name;
    j["file"] = path;
    j["settle_seconds"] = report.seconds;
    j["bodies"] = world.model()->nbody;
    j["dofs"] = world.model()->nv;
    for (size_t i = 0; i < report.objects.size(); ++i) {
      const sim::RestingObject& o = report.objects[i];
      j["objects"].push_back({{"name", o.name},
                              {"target", o.name == s.target.name},
                              {"fixture", objects[i]->is_fixture},
                              {"distance_from_base", o.distance_from_base},
                              {"moved", o.moved},
                              {"tilt_deg", o.tilt * kRadToDeg},
                              {"touching", o.touching}});
    }
    j["arm_contacts"] = report.arm_contacts.size();
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("scene %s (%s): %zu obstacles, %zu fixtures, target '%s', %d bodies, %d dofs\n", s.name.c_str(),
                path.c_str(), s.obstacles.size(), s.fixtures.size(), s.target.name.c_str(), world.model()->nbody,
                world.model()->nv);
    std::printf("settled %.1f s with the arm holding home\n", report.seconds);
    std::printf("  %-10s %-8s %10s %10s %9s  %s\n", "object", "shape", "base [m]", "moved [mm]",
                "tilt [deg]", "resting on");
    for (size_t i = 0; i < report.objects.size(); ++i) {
      const sim::RestingObject& o = report.objects[i];
      std::string touching;
      for (const std::string& t : o.touching) touching += (touching.empty() ? "" : ", ") + (t == "world" ? std::string("table") : t);
      std::printf("  %-10s %-8s %10.3f %10.2f %9.2f  %s\n", o.name.c_str(),
                  objects[i]->is_fixture ? "fixture" : scene::ShapeName(objects[i]->shape), o.distance_from_base, o.moved * 1e3,
                  o.tilt * kRadToDeg, touching.c_str());
    }
    std::printf("arm contacts with objects or table: %zu\n", report.arm_contacts.size());
  }
  return static_cast<int>(ExitCode::kOk);
}

namespace {

int SceneMjcf(const std::string& path, const std::string& out) {
  const scene::SceneSpec s = scene::LoadScene(path);
  const scene::ComposedModel model = scene::ComposeMjcf(s);
  sim::World check(model);  // refuse to write a model MuJoCo would not load
  scene::WriteComposedModel(model, out);
  std::fprintf(stderr, "wrote %s (%zu mesh files)\n", out.c_str(), model.files.size());
  return static_cast<int>(ExitCode::kOk);
}

int SceneRender(const std::string& path, const std::string& out, const std::string& camera,
                int width, int height, double settle) {
  scene::SceneSpec s = scene::LoadScene(path);
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    throw InputError("--width/--height: expected 16 to 4096 pixels");
  }
  if (!(settle >= 0.0 && settle <= 10.0)) throw InputError("--settle: expected 0 to 10 s");
  s.render_width = std::max(s.render_width, width);
  s.render_height = std::max(s.render_height, height);
  sim::World world(s);
  if (settle > 0.0) world.Step(static_cast<int>(settle / world.model()->opt.timestep));
  render::OffscreenRenderer renderer(world, width, height);
  WritePngInPlace(renderer.Render(world, camera), out);
  std::fprintf(stderr, "wrote %s (%dx%d, camera %s)\n", out.c_str(), width, height,
               camera.empty() ? "default" : camera.c_str());
  return static_cast<int>(ExitCode::kOk);
}

// A generated scene's YAML to stdout (out empty or "-"; then true) or into `out`.
bool WriteSceneText(const std::string& out, const std::string& text) {
  if (out.empty() || out == "-") {
    std::cout << text;
    return true;
  }
  WriteText(out, text);
  return false;
}

// The header of a generated scene with a checked optimum: how it was made and what was measured.
std::string SolvableHeader(const generate::SolvableOptions& o, const generate::SolvableScene& g) {
  const generate::DrawReport& kept = g.draws.back();
  return Format("generated by: qtree scene generate --obstacles %d --level %d --seed %llu%s\n"
                "unique optimum %s (level %d), proof %s, %d oracle calls, %s\n"
                "kept draw %d of %d (layout seed %llu), %.1f s in all",
                o.obstacles, o.level, static_cast<unsigned long long>(o.seed), o.physics ? " --physics" : "",
                Joined(g.optimum, " -> ").c_str(), o.level, g.proof.c_str(), kept.oracle_calls,
                o.physics ? "every move run in physics" : "planned and STPIK-checked (no physics)", kept.draw,
                static_cast<int>(g.draws.size()), static_cast<unsigned long long>(kept.layout_seed), g.seconds);
}

// scene generate --level: draws until the motion layer finds the asked unique optimum.
int SceneGenerateSolvable(const generate::SolvableOptions& o, const std::string& out) {
  const generate::SolvableScene g = generate::GenerateSolvableScene(o, [&](const generate::DrawReport& d) {
    std::fprintf(stderr, "scene generate: draw %d (layout seed %llu): %s, %d oracle calls, %.1f s\n", d.draw,
                 static_cast<unsigned long long>(d.layout_seed), d.kept ? "kept" : d.verdict.c_str(), d.oracle_calls,
                 d.seconds);
  });
  if (!g.found) {
    std::fprintf(stderr, "scene generate: no layout of %d obstacles had a unique optimum at level %d in %d draws "
                 "(%.1f s); try another --seed or a larger --max-draws\n", o.obstacles, o.level,
                 static_cast<int>(g.draws.size()), g.seconds);
    return static_cast<int>(ExitCode::kNoSolution);
  }
  const bool to_stdout = WriteSceneText(out, scene::SceneToYaml(g.scene, SolvableHeader(o, g)));
  std::fprintf(stderr, "scene generate: %s%sunique optimum %s (level %d) after %d draws, %.1f s\n",
               to_stdout ? "" : out.c_str(), to_stdout ? "" : ": ", Joined(g.optimum, " -> ").c_str(), o.level, static_cast<int>(g.draws.size()), g.seconds);
  return static_cast<int>(ExitCode::kOk);
}

int SceneGenerate(int obstacles, uint64_t seed, const std::string& out) {
  const scene::SceneSpec s = scene::GenerateScene(obstacles, seed);
  const std::string text = scene::SceneToYaml(
      s, "generated by: qtree scene generate --obstacles " + std::to_string(obstacles) +
             " --seed " + std::to_string(seed));
  if (!WriteSceneText(out, text)) {
    std::fprintf(stderr, "wrote %s (%d obstacles, seed %llu)\n", out.c_str(), obstacles,
                 static_cast<unsigned long long>(seed));
  }
  return static_cast<int>(ExitCode::kOk);
}


int Relocate(const std::string& path, const std::string& object, const taskplan::Sequence& prefix,
             bool json, bool no_physics) {
  const scene::SceneSpec s = scene::LoadScene(path);
  auto movable = [&](const char* option, const std::string& name) {
    const scene::ObjectSpec* o = s.Find(name);
    if (o == nullptr) throw InputError(std::string(option) + ": no object named '" + name.substr(0, 64) + "' in " + path);
    if (o->is_fixture) throw InputError(std::string(option) + ": '" + name + "' is a fixture of " + path + "; it is never relocated");
  };
  for (const std::string& name : prefix) movable("--after", name);
  movable("--object", object);
  PhysicsOracle oracle(s, RelocationOptionsOf(no_physics), 1);
  const taskplan::Answer a = oracle.Ask(prefix, object);
  const motion::Relocation& r = oracle.last();
  if (oracle.last_prefix_infeasible()) throw InputError("--after: " + r.detail);
  ordered_json j;
  j["object"] = object;
  j["after"] = prefix;
  j["feasible"] = a.feasible;
  j["reason"] = a.reason;
  j["refused_at"] = motion::StageName(r.refused_at);
  j["detail"] = r.detail;
  j["blockers"] = a.blockers;
  if (a.feasible) j["destination"] = r.destination;
  j["physics"] = !no_physics;
  if (r.grip.measured) {
    j["grip"] = {{"held_by", r.grip.weld ? "weld" : "friction"},
                 {"slip_mm", std::round(r.grip.slip * 1e4) / 10.0},
                 {"tilt_in_hand_deg", std::round(r.grip.tilt_deg * 10.0) / 10.0},
                 {"placed_tilt_deg", std::round(r.grip.placed_tilt_deg * 10.0) / 10.0}};
  }
  j["trajectory_steps"] = r.trajectory.size();
  j["timing"] = {{"grasps", r.timing.grasps},
                 {"planning", r.timing.planning},
                 {"stpik_check", r.timing.check},
                 {"physics", r.timing.physics},
                 {"total", r.timing.total},
                 {"simulated", r.timing.simulated}};
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %s%s%s (%s)\n", object.c_str(), a.feasible ? "feasible" : "infeasible",
                a.reason.empty() ? "" : ", ", a.reason.c_str(), r.detail.c_str());
    if (a.feasible) std::printf("  put at (%.3f, %.3f)\n", r.destination[0], r.destination[1]);
    if (a.feasible && r.grip.measured) {
      std::printf("  held by %s: slipped %.1f mm and turned %.1f deg in the hand, placed %.1f deg from upright\n",
                  r.grip.weld ? "a weld" : "friction", 1e3 * r.grip.slip, r.grip.tilt_deg, r.grip.placed_tilt_deg);
    }
    for (const auto& set : a.blockers) std::printf("  blocked until relocated: %s\n", Joined(set, " + ").c_str());
  }
  return static_cast<int>(ExitCode::kOk);
}


// What the scene commands are given on the command line.
struct SceneArgs {
  std::string scene, out, camera, object;
  bool json = false, no_physics = false;
  int width = 640, height = 480, obstacles = 5, level = 0, max_draws = 20, threads = 2;
  bool physics = false;
  double settle = 0.0;
  uint64_t seed = 1;
  std::vector<std::string> after;
};

}  // namespace

CLI::App* AddSceneCommands(CLI::App& app, int* code) {
  auto a = std::make_shared<SceneArgs>();
  CLI::App* scene_cmd = app.add_subcommand("scene", "check, compose and generate scenes");
  scene_cmd->require_subcommand(1);
  CLI::App* check = scene_cmd->add_subcommand("check", "validate, compile, settle 1 s, summarise");
  check->add_option("SCENE", a->scene, "scene YAML file")->required();
  check->add_flag("--json", a->json, "print the summary as JSON");
  check->callback([a, code] { *code = SceneCheck(a->scene, a->json); });
  CLI::App* mjcf = scene_cmd->add_subcommand("mjcf", "write the composed MJCF");
  mjcf->add_option("SCENE", a->scene, "scene YAML file")->required();
  mjcf->add_option("-o,--out", a->out, "output MJCF file")->required();
  mjcf->callback([a, code] { *code = SceneMjcf(a->scene, a->out); });
  CLI::App* shot = scene_cmd->add_subcommand("render", "render the scene at rest to one PNG");
  shot->add_option("SCENE", a->scene, "scene YAML file")->required();
  shot->add_option("-o,--out", a->out, "output PNG file")->required();
  shot->add_option("--camera", a->camera, "camera name (default: the scene's first)");
  shot->add_option("--width", a->width, "pixels (default 640)");
  shot->add_option("--height", a->height, "pixels (default 480)");
  shot->add_option("--settle", a->settle, "seconds of physics before the picture (default 0)");
  shot->callback([a, code] { *code = SceneRender(a->scene, a->out, a->camera, a->width, a->height, a->settle); });
  CLI::App* gen = scene_cmd->add_subcommand("generate", "write a random valid cluttered scene");
  gen->add_option("--obstacles", a->obstacles, "number of obstacles (1..16)")->required();
  gen->add_option("--seed", a->seed, "random seed")->required();
  gen->add_option("-o,--out", a->out, "output YAML file (default stdout)");
  CLI::Option* level = gen->add_option(
      "--level", a->level, "a scene whose unique optimum has this level, checked with the motion layer (1..7)");
  gen->add_flag("--physics", a->physics, "with --level: check every move in MuJoCo too")->needs(level);
  gen->add_option("--max-draws", a->max_draws, "with --level: layouts tried before giving up (default 20)")
      ->needs(level);
  gen->add_option("--oracle-threads", a->threads, "with --level: worlds answering a batch at once (default 2)")
      ->needs(level);
  gen->callback([a, code] {
    if (a->level == 0) {
      *code = SceneGenerate(a->obstacles, a->seed, a->out);
      return;
    }
    generate::SolvableOptions o;
    o.obstacles = a->obstacles;
    o.level = a->level;
    o.seed = a->seed;
    o.physics = a->physics;
    o.max_draws = a->max_draws;
    o.threads = a->threads;
    *code = SceneGenerateSolvable(o, a->out);
  });
  CLI::App* relocate = app.add_subcommand("relocate", "ask the motion layer one relocation");
  relocate->add_option("SCENE", a->scene, "scene YAML file")->required();
  relocate->add_option("--object", a->object, "object to relocate")->required();
  relocate->add_option("--after", a->after, "objects relocated before, in order (A,B,...)")->delimiter(',');
  relocate->add_flag("--json", a->json, "print the answer as JSON");
  relocate->add_flag("--no-physics", a->no_physics, "plan and STPIK-check only, no MuJoCo run");
  relocate->callback([a, code] { *code = Relocate(a->scene, a->object, a->after, a->json, a->no_physics); });
  return scene_cmd;
}

}  // namespace qtree::cli
