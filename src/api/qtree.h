// qtree's public C++ API: the one header a program includes. What the `qtree` executable and
// the Python module do, they do through these calls.
//
//   qtree::api::Scene scene = qtree::api::Scene::Load("scenes/scenario1.yaml");
//   qtree::api::PlanOptions options;
//   options.policy = "search";
//   qtree::api::PlanResult plan = qtree::api::Plan(qtree::api::Problem::OfScene(scene), options);
//   std::cout << plan.ToText();
//
// Errors: bad input throws qtree::InputError (common/error.h) naming the file, the line and what
// was expected; Ctrl-C throws qtree::Interrupted at the next check point, caches kept; a
// PlanOptions::time_limit passed ends a call with a partial result (outcome() kLimitReached).
// Lifetimes: every result is a value that owns what it holds; a Problem keeps its scene or
// oracle alive; nothing a call returns points into another object. Progress: the long calls
// tell PlanOptions::progress (api/progress.h), else print on stderr unless `quiet`.
//
// Below, each call once with its contract; the types and their fields are in the headers named.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "api/analyze.h"
#include "api/bench.h"
#include "api/export.h"
#include "api/fidelity.h"
#include "api/options.h"
#include "api/plan.h"
#include "api/problem.h"
#include "api/progress.h"
#include "api/relocate.h"
#include "api/render.h"
#include "api/scene.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "taskplan/oracle.h"

namespace qtree::api {

// ---- Scenes (api/scene.h) ----------------------------------------------------------------
// Scene::Load(path), Scene::FromString(yaml): a checked scene; throws InputError with every
// problem's line.

// Settles the scene for a second; returns how every object rests. Throws InputError when MuJoCo
// refuses the composed model.
SceneReport CheckScene(const Scene& scene);
// Writes the composed MJCF (and its meshes) to `out`, all or nothing; returns the meshes
// written. Throws InputError for an unwritable place.
size_t WriteMjcf(const Scene& scene, const std::string& out);
// Draws the scene after `settle` s of physics into the PNG `out`. Throws InputError for a bad
// camera, size or place.
void RenderScene(const Scene& scene, const std::string& out, const std::string& camera, int width, int height,
                 double settle);
// A random valid cluttered scene, the same for the same arguments. Throws InputError past 60.
Scene GenerateScene(int obstacles, uint64_t seed);
// A scene whose unique optimum has options.level, proven by the motion layer; `progress` hears
// each draw. found false when max_draws were tried in vain.
GeneratedScene GenerateSolvable(const GenerateOptions& options, const std::function<void(const GenerateDraw&)>& progress);

// ---- One relocation (api/relocate.h) ------------------------------------------------------

// The motion layer's answer to "relocate `object` after `after`" (executed in physics unless
// options.no_physics): feasible or why not, the blockers, the margins. Throws InputError for
// names not in the scene.
RelocationAnswer Relocate(const Scene& scene, const std::string& object, const std::vector<std::string>& after,
                          const RelocateOptions& options);

// ---- Problems (api/problem.h) -------------------------------------------------------------
// Problem::OfScene(scene), Problem::LoadSynthetic(path), Problem::OfOracle(oracle): what a plan
// is made on; the problem owns the scene and shares the oracle.

// ---- Plans, analyses, benches (api/plan.h, api/analyze.h, api/bench.h) ---------------------

// A plan by options.policy with its certificate; loads and saves options.cache. Throws
// InputError for bad options or a stale cache, Interrupted on Ctrl-C (the cache kept).
PlanResult Plan(const Problem& problem, const PlanOptions& options);
// Every sequence: the optimum, xi*, xi and xi_t (Eq. 7), by sets or by enumeration. Throws as
// Plan does.
AnalysisResult Analyze(const Problem& problem, const PlanOptions& options);
// The kinematic layer's and physics's answers to the same questions. Throws as Plan does.
LayerComparison CompareLayers(const Scene& scene, const PlanOptions& options);
// options.runs trainings per policy (the paper's Tables 1-3); writes options.csv and plot.
// Throws InputError for bad options or no matplotlib with a plot asked.
BenchResult Bench(const Problem& problem, const BenchOptions& options);
// A synthetic problem whose unique optimum has `level` relocations, as YAML. Throws InputError
// when the level cannot be laid out with `objects`.
SyntheticText GenerateSynthetic(int objects, int level, uint64_t seed);

// ---- Fidelity (api/fidelity.h) -------------------------------------------------------------

// Each physics question of the scene's lazy analysis (or plan) at the scene's physics and at
// finer ones: verdicts, margins, flips, observed orders. Throws InputError for bad options.
FidelityResult StudyFidelity(const Scene& scene, const FidelityOptions& options);

// ---- Drawing and the main job (api/render.h) -----------------------------------------------

// Draws the plan file `plan_path` into `out_dir`, all or nothing. Throws InputError when the
// plan does not fit the scene or its replay leaves the objects elsewhere than it says.
RenderResult Render(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                    const RenderOptions& options);
// The same for a plan made on this scene (found).
RenderResult Render(const Scene& scene, const PlanResult& plan, const std::string& out_dir,
                    const RenderOptions& options);
// Check, plan with physics, draw and write the report page into options.out.
RunResult Run(const Scene& scene, const RunOptions& options);

// ---- Options files (api/options.h) ---------------------------------------------------------
// ReadOptionsFile(path, &options), ReadOptionsText(text, label, &options): over the values held,
// InputError naming every bad key with its line; OptionsToJson(options): every field.

// ---- Versions ------------------------------------------------------------------------------

// The folder holding qtree's data (mjcf/, assets/, scenes/): QTREE_DATA_DIR, else the
// installed share/qtree beside the library, else the source tree it was built from.
std::string DataDir();
// qtree's version ("0.1.0").
const char* Version();
// MuJoCo's version ("2.2.2").
std::string MujocoVersion();

}  // namespace qtree::api
