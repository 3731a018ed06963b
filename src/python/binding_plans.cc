// The binding's plans, analyses, benches, drawings and the main job.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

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
  py::class_<api::PlanStep>(m, "PlanStep")
      .def_readonly("object", &api::PlanStep::object)
      .def_readonly("adjudicated", &api::PlanStep::adjudicated)
      .def_property_readonly("margins", [](const api::PlanStep& s) { return MarginsDict(s.margins); })
      .def_property_readonly("positions", [](const api::PlanStep& s) {
        py::dict d;
        for (const auto& [name, p] : s.positions) d[py::str(name)] = py::array_t<double>(3, p.data());
        return d;
      });
  py::class_<api::PlanResult> plan(m, "PlanResult", "a plan: the sequence, its certificate, its cost");
  plan.def_readonly("source", &api::PlanResult::source)
      .def_readonly("policy", &api::PlanResult::policy)
      .def_readonly("seed", &api::PlanResult::seed)
      .def_readonly("sequence", &api::PlanResult::sequence)
      .def_readonly("found", &api::PlanResult::found)
      .def_readonly("optimal", &api::PlanResult::optimal)
      .def_readonly("no_solution", &api::PlanResult::no_solution)
      .def_readonly("certificate", &api::PlanResult::certificate)
      .def_readonly("oracle_calls", &api::PlanResult::oracle_calls)
      .def_readonly("rounds", &api::PlanResult::rounds)
      .def_readonly("named_objects", &api::PlanResult::named_objects)
      .def_readonly("episodes", &api::PlanResult::episodes)
      .def_readonly("first_optimal_episode", &api::PlanResult::first_optimal_episode)
      .def_readonly("converged", &api::PlanResult::converged)
      .def_readonly("tree_nodes", &api::PlanResult::tree_nodes)
      .def_readonly("final_epsilon", &api::PlanResult::final_epsilon)
      .def_readonly("optimum", &api::PlanResult::optimum)
      .def_readonly("steps", &api::PlanResult::steps)
      .def_readonly("tree_dot", &api::PlanResult::tree_dot, "the search's questions (or the Q-Tree) as Graphviz DOT")
      .def_readonly("seconds", &api::PlanResult::seconds);
  BindPrinting<api::PlanResult>(plan);
  m.def("plan", &api::Plan, py::arg("problem"), py::arg("options"), "plans on the problem",
        py::call_guard<py::gil_scoped_release>());

  py::class_<api::AnalysisResult> analysis(m, "AnalysisResult", "the exhaustive analysis: optimum, xi, xi_t");
  analysis.def_readonly("method", &api::AnalysisResult::method)
      .def_readonly("solvable", &api::AnalysisResult::solvable)
      .def_readonly("optimal", &api::AnalysisResult::optimal)
      .def_readonly("optimal_level", &api::AnalysisResult::optimal_level)
      .def_readonly("xi_t", &api::AnalysisResult::xi_t)
      .def_readonly("truncated", &api::AnalysisResult::truncated)
      .def_readonly("oracle", &api::AnalysisResult::oracle)
      .def_readonly("proof", &api::AnalysisResult::proof)
      .def_readonly("physics_questions", &api::AnalysisResult::physics_questions)
      .def_readonly("kinematic_refusals", &api::AnalysisResult::kinematic_refusals)
      .def_readonly("adjudicated", &api::AnalysisResult::adjudicated)
      .def_property_readonly("worst_margins", [](const api::AnalysisResult& r) { return MarginsDict(r.worst_margins); })
      .def_property_readonly("optimal_sequences", [](const api::AnalysisResult& r) {
        return r.optimal_sequences ? py::object(py::float_(static_cast<double>(*r.optimal_sequences))) : py::none();
      })
      .def_property_readonly("feasible_sequences", [](const api::AnalysisResult& r) {
        return r.feasible_sequences ? py::object(py::float_(static_cast<double>(*r.feasible_sequences))) : py::none();
      });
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
  py::class_<api::RenderResult>(m, "RenderResult")
      .def_readonly("out_dir", &api::RenderResult::out_dir)
      .def_readonly("frames", &api::RenderResult::frames)
      .def_readonly("simulated", &api::RenderResult::simulated)
      .def_readonly("seconds", &api::RenderResult::seconds)
      .def_readonly("video", &api::RenderResult::video);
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
  py::class_<api::RunResult>(m, "RunResult")
      .def_readonly("check", &api::RunResult::check)
      .def_readonly("plan", &api::RunResult::plan)
      .def_readonly("out_dir", &api::RunResult::out_dir)
      .def_readonly("render", &api::RunResult::render)
      .def("__str__", &api::RunResult::ToText);
  m.def(
      "run",
      [](const api::Scene& scene, const std::string& out, bool quiet, const api::ProgressFn& progress) {
        api::RunOptions o;
        o.out = out;
        o.quiet = quiet;
        o.progress = progress;
        return api::Run(scene, o);
      },
      py::arg("scene"), py::arg("out") = "", py::arg("quiet") = true, py::arg("progress") = api::ProgressFn(),
      "the main job: check, plan with physics, render",
      py::call_guard<py::gil_scoped_release>());

  m.def(
      "generate_synthetic", [](int objects, int level, uint64_t seed) { return api::GenerateSynthetic(objects, level, seed).yaml; },
      py::arg("objects"), py::arg("level"), py::arg("seed"), "a synthetic problem with a unique optimum, as YAML");
}

}  // namespace qtree::python
