// The binding's plans, analyses, benches, drawings and the main job.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "api/execute.h"
#include "api/qtree.h"
#include "python/binding.h"

namespace qtree::python {

// Plans, analyses and benches.
void BindPlans(py::module_& m) {
  py::class_<taskplan::Certificate>(m, "Certificate", "what a proof of optimality rests on")
      .def_readonly("proven", &taskplan::Certificate::proven)
      .def_readonly("method", &taskplan::Certificate::method)
      .def_readonly("assumptions", &taskplan::Certificate::assumptions)
      .def_readonly("assumptions_by_construction", &taskplan::Certificate::assumptions_by_construction)
      .def_readonly("lower_bound", &taskplan::Certificate::lower_bound)
      .def_readonly("violations", &taskplan::Certificate::violations)
      .def_readonly("stopped", &taskplan::Certificate::stopped);
  py::class_<taskplan::Requirement>(m, "Requirement", "what an object waits for in a proven no")
      .def_readonly("object", &taskplan::Requirement::object)
      .def_readonly("after", &taskplan::Requirement::after)
      .def_readonly("alternatives", &taskplan::Requirement::alternatives);
  py::class_<taskplan::NoSolutionExplanation>(m, "NoSolutionExplanation", "why no sequence reaches the target")
      .def_readonly("found", &taskplan::NoSolutionExplanation::found)
      .def_readonly("requirements", &taskplan::NoSolutionExplanation::requirements)
      .def_readonly("by_hand", &taskplan::NoSolutionExplanation::by_hand)
      .def("__str__", &taskplan::NoSolutionExplanation::ToText);
  py::class_<api::PlanStep> step(m, "PlanStep", "where every object stood after one step of a plan");
  BindFields<api::PlanStep>(step, {"margins", "positions"});
  step.def_property_readonly("margins", [](const api::PlanStep& s) { return MarginsDict(s.margins); })
      .def_property_readonly("positions", [](const api::PlanStep& s) {
        py::dict d;
        for (const auto& [name, p] : s.positions) d[py::str(name)] = py::array_t<double>(3, p.data());
        return d;
      });
  py::class_<api::PlanResult> plan(m, "PlanResult", "a plan: the sequence, its certificate, its cost");
  py::class_<api::PlanResult::Refusal> refusal(plan, "Refusal", "a move refused after a prefix, and why");
  BindFields<api::PlanResult::Refusal>(refusal);
  BindFields<api::PlanResult>(plan);
  BindPrinting<api::PlanResult>(plan);
  m.def("plan", &api::Plan, py::arg("problem"), py::arg("options"), "plans on the problem",
        py::call_guard<py::gil_scoped_release>());

  py::class_<api::AnalysisResult> analysis(m, "AnalysisResult", "the exhaustive analysis: optimum, xi, xi_t");
  BindFields<api::AnalysisResult>(analysis, {"worst_margins"});
  analysis.def_property_readonly("worst_margins", [](const api::AnalysisResult& r) { return MarginsDict(r.worst_margins); });
  BindPrinting<api::AnalysisResult>(analysis);
  m.def("analyze", &api::Analyze, py::arg("problem"), py::arg("options"), "the exhaustive analysis",
        py::call_guard<py::gil_scoped_release>());

  py::class_<api::BenchResult>(m, "BenchResult", "repeated trainings per policy")
      .def_readonly("optimal_level", &api::BenchResult::optimal_level)
      .def_readonly("optimum_proven", &api::BenchResult::optimum_proven)
      .def_readonly("seconds", &api::BenchResult::seconds)
      .def("table", &api::BenchResult::Table, "the paper's table, as qtree bench prints it")
      .def("csv", &api::BenchResult::Csv, "every run as CSV")
      .def("__str__", &api::BenchResult::Table);
  m.def("bench", &api::Bench, py::arg("problem"), py::arg("options"), "trainings per policy, seeds 1..runs",
        py::call_guard<py::gil_scoped_release>());
}

// Drawing and the main job.
void BindRendering(py::module_& m) {
  py::class_<api::RenderResult> render(m, "RenderResult", "a drawing of a plan");
  BindFields<api::RenderResult>(render);
  m.def("render_file",
        py::overload_cast<const api::Scene&, const std::string&, const std::string&, const api::RenderOptions&>(
            &api::Render),
        py::arg("scene"), py::arg("plan_path"), py::arg("out_dir"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
  m.def("render_plan",
        py::overload_cast<const api::Scene&, const api::PlanResult&, const std::string&, const api::RenderOptions&>(
            &api::Render),
        py::arg("scene"), py::arg("plan"), py::arg("out_dir"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
  py::class_<api::TrajectoryResult> trajectory(m, "TrajectoryResult", "a plan's joint paths written");
  BindFields<api::TrajectoryResult>(trajectory);
  m.def("export_trajectory", &api::ExportTrajectory, py::arg("scene"), py::arg("plan_path"), py::arg("out_dir"),
        py::arg("options"), py::call_guard<py::gil_scoped_release>());
  py::class_<api::RunResult> run(m, "RunResult", "the main job: the check, the plan, the drawing");
  BindFields<api::RunResult>(run);
  run.def("__str__", &api::RunResult::ToText);
  m.def(
      "run",
      [](const api::Scene& scene, const std::string& out, bool quiet, const api::ProgressFn& progress, int robust,
         uint64_t world_seed) {
        api::RunOptions o;
        o.out = out;
        o.quiet = quiet;
        o.progress = progress;
        o.robust = robust;
        o.world_seed = world_seed;
        return api::Run(scene, o);
      },
      py::arg("scene"), py::arg("out") = "", py::arg("quiet") = true, py::arg("progress") = api::ProgressFn(),
      py::arg("robust") = api::RunOptions{}.robust, py::arg("world_seed") = api::RunOptions{}.world_seed,
      "the main job: check, plan with physics, render",
      py::call_guard<py::gil_scoped_release>());
}

void BindExecution(py::module_& m) {
  py::class_<api::ExecutionRecord>(m, "ExecutionRecord", "a plan run in a perturbed world, watched and planned again")
      .def_readonly("scene", &api::ExecutionRecord::scene)
      .def_readonly("world_seed", &api::ExecutionRecord::world_seed)
      .def_readonly("reality", &api::ExecutionRecord::reality)
      .def_readonly("reached", &api::ExecutionRecord::reached)
      .def_readonly("plans", &api::ExecutionRecord::plans)
      .def_readonly("stopped", &api::ExecutionRecord::stopped)
      .def_property_readonly("moves",
                             [](const api::ExecutionRecord& r) {
                               py::list out;
                               for (const api::ExecutedMove& x : r.moves) {
                                 py::dict d;
                                 d["object"] = x.object;
                                 d["plan"] = x.plan;
                                 d["held"] = x.held;
                                 d["reason"] = x.reason;
                                 d["deviations"] = x.deviations;
                                 out.append(d);
                               }
                               return out;
                             })
      .def("to_json", &api::ExecutionRecord::ToJson, "the record as qtree execute --json prints it")
      .def("__str__", &api::ExecutionRecord::ToText);
  m.def(
      "execute",
      [](const api::Scene& scene, uint64_t world_seed, double reality, int max_replans, bool quiet, int robust,
         double min_success, uint64_t plan_world_seed) {
        api::ExecuteOptions o;
        o.world_seed = world_seed;
        o.reality = reality;
        o.max_replans = max_replans;
        o.quiet = quiet;
        o.robust = robust;
        o.min_success = min_success;
        o.plan_world_seed = plan_world_seed;
        return api::Execute(scene, o);
      },
      py::arg("scene"), py::arg("world_seed") = 1, py::arg("reality") = 1.0, py::arg("max_replans") = 3,
      py::arg("quiet") = true, py::arg("robust") = 0, py::arg("min_success") = 0.0, py::arg("plan_world_seed") = 1000, "the plan run in a perturbed world the planner never sees, planned again on deviations",
      py::call_guard<py::gil_scoped_release>());

  m.def(
      "generate_synthetic", [](int objects, int level, uint64_t seed) { return api::GenerateSynthetic(objects, level, seed).yaml; },
      py::arg("objects"), py::arg("level"), py::arg("seed"), "a synthetic problem with a unique optimum, as YAML");
}

}  // namespace qtree::python
