// Scenes: loading, checking, composing, drawing at rest, generating.
#include "api/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "api/fields_json.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "generate/solvable_scene.h"
#include "scene/perturb.h"
#include "render/renderer.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "sim/settle.h"
#include "sim/world.h"

namespace qtree::api {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
using nlohmann::ordered_json;

}  // namespace

Scene Scene::Load(const std::string& path) { return Scene(scene::LoadScene(path)); }

Scene Scene::FromString(const std::string& yaml, const std::string& label, const std::string& base_dir) {
  return Scene(scene::LoadSceneText(yaml, label, base_dir));
}

Scene::Scene(scene::SceneSpec spec) : spec_(std::make_shared<const scene::SceneSpec>(std::move(spec))) {}

const std::string& Scene::name() const { return spec_->name; }
const std::string& Scene::file() const { return spec_->source_file; }
std::string Scene::target() const { return spec_->target.name; }

std::vector<std::string> Scene::obstacles() const {
  std::vector<std::string> out;
  for (const scene::ObjectSpec& o : spec_->obstacles) out.push_back(o.name);
  return out;
}

std::vector<std::string> Scene::fixtures() const {
  std::vector<std::string> out;
  for (const scene::ObjectSpec& o : spec_->fixtures) out.push_back(o.name);
  return out;
}

std::string Scene::ToYaml(const std::string& comment) const { return scene::SceneToYaml(*spec_, comment); }

Scene Scene::Perturbed(uint64_t seed, double scale) const {
  if (!(scale >= 0.0 && scale <= 10.0)) {
    throw InputError({InputProblem{file(), 0, 0, Format("perturbation scale %g: expected 0 to 10", scale)}});
  }
  return Scene(scene::PerturbScene(*spec_, seed, scale));
}

SceneReport CheckScene(const Scene& scene) {
  const scene::SceneSpec& s = scene.spec();
  sim::World world(s);
  const sim::SettleReport settled = sim::Settle(world, s, 1.0);
  const std::vector<const scene::ObjectSpec*> objects = s.Objects();  // as the report lists them
  SceneReport r;
  r.scene = s.name;
  r.file = s.source_file;
  r.obstacles = s.obstacles.size();
  r.fixtures = s.fixtures.size();
  r.target = s.target.name;
  r.settle_seconds = settled.seconds;
  r.bodies = world.model()->nbody;
  r.dofs = world.model()->nv;
  for (size_t i = 0; i < settled.objects.size(); ++i) {
    const sim::RestingObject& o = settled.objects[i];
    RestingObject out;
    out.name = o.name;
    out.fixture = objects[i]->is_fixture;
    out.shape = out.fixture ? "fixture" : scene::ShapeName(objects[i]->shape);
    out.target = o.name == s.target.name;
    out.distance_from_base = o.distance_from_base;
    out.moved = o.moved;
    out.tilt_deg = o.tilt * kRadToDeg;
    out.levelled_deg = objects[i]->mesh_levelled_deg;
    out.touching = o.touching;
    r.objects.push_back(std::move(out));
  }
  r.arm_contacts = settled.arm_contacts.size();
  return r;
}

std::string SceneReport::ToJson() const { return FieldsJson(*this).dump(2); }

std::string SceneReport::ToText() const {
  std::string t = Format("scene %s (%s): %zu obstacles, %zu fixtures, target '%s', %d bodies, %d dofs\n",
                         scene.c_str(), file.c_str(), obstacles, fixtures, target.c_str(), bodies, dofs);
  t += Format("settled %.1f s with the arm holding home\n", settle_seconds);
  t += Format("  %-10s %-8s %10s %10s %9s  %s\n", "object", "shape", "base [m]", "moved [mm]", "tilt [deg]",
              "resting on");
  for (const RestingObject& o : objects) {
    std::string touching;
    for (const std::string& b : o.touching) touching += (touching.empty() ? "" : ", ") + (b == "world" ? std::string("table") : b);
    t += Format("  %-10s %-8s %10.3f %10.2f %9.2f  %s\n", o.name.c_str(), o.shape.c_str(), o.distance_from_base,
                o.moved * 1e3, o.tilt_deg, touching.c_str());
  }
  for (const RestingObject& o : objects) {
    if (o.levelled_deg > 0.0) {
      t += Format("  %s: its file's down is %.2f deg off the hull face it rests on: stood on that face\n", o.name.c_str(),
                  o.levelled_deg);
    }
  }
  t += Format("arm contacts with objects or table: %zu\n", arm_contacts);
  return t;
}

size_t WriteMjcf(const Scene& scene, const std::string& out) {
  const scene::ComposedModel model = scene::ComposeMjcf(scene.spec());
  sim::World check(model);  // refuse to write a model MuJoCo would not load
  scene::WriteComposedModel(model, out);
  return model.files.size();
}

void RenderScene(const Scene& scene, const std::string& out, const std::string& camera, int width, int height,
                 double settle) {
  scene::SceneSpec s = scene.spec();
  if (width < 16 || width > 4096) throw OptionError("width", "expected 16 to 4096 pixels");
  if (height < 16 || height > 4096) throw OptionError("height", "expected 16 to 4096 pixels");
  if (!(settle >= 0.0 && settle <= 10.0)) throw OptionError("settle", "expected 0 to 10 s");
  s.render_width = std::max(s.render_width, width);
  s.render_height = std::max(s.render_height, height);
  sim::World world(s);
  if (settle > 0.0) world.Step(static_cast<int>(settle / world.model()->opt.timestep));
  render::OffscreenRenderer renderer(world, width, height);
  WritePngInPlace(renderer.Render(world, camera), out);
}

int MaxGeneratedLevel() { return scene::kMaxChainLevel; }

Scene GenerateScene(int obstacles, uint64_t seed, const std::string& arm) {
  return Scene(scene::GenerateScene(obstacles, seed, arm));
}

GeneratedScene GenerateSolvable(const GenerateOptions& options,
                                const std::function<void(const GenerateDraw&)>& progress) {
  const GenerateOptions& o = options;
  const generate::SolvableScene g = generate::GenerateSolvableScene(o, [&](const generate::DrawReport& d) {
    if (progress) progress(d);
  });
  GeneratedScene r;
  r.found = g.found;
  r.optimum = g.optimum;
  r.proof = g.proof;
  r.seconds = g.seconds;
  r.draws = g.draws;
  if (!g.found) return r;
  const generate::DrawReport& kept = g.draws.back();
  const std::string header =
      Format("generated by: qtree scene generate --obstacles %d --level %d --seed %llu%s%s%s\n"
             "unique optimum %s (level %d), proof %s, %d oracle calls, %s\n"
             "kept draw %d of %d (layout seed %llu), %.1f s in all",
             o.obstacles, o.level, static_cast<unsigned long long>(o.seed), o.physics ? " --physics" : "",
             o.meshes.empty() ? "" : " --meshes", o.arm.empty() ? "" : (" --arm " + o.arm).c_str(),
             Joined(g.optimum, " -> ").c_str(), o.level, g.proof.c_str(), kept.oracle_calls,
             o.physics ? "every move run in physics" : "planned and STPIK-checked (no physics)", kept.draw,
             static_cast<int>(g.draws.size()), static_cast<unsigned long long>(kept.layout_seed), g.seconds);
  r.yaml = scene::SceneToYaml(g.scene, header);
  return r;
}

}  // namespace qtree::api
