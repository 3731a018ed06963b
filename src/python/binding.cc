// The Python binding (module qtree._qtree): a thin layer over the public C++ API (src/api). It
// adds no logic of its own: conversions, the GIL released around long calls, exceptions
// translated, and a Python callable adapted to the oracle interface.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "api/qtree.h"

namespace py = pybind11;

namespace qtree::python {

namespace {

using api::PlanOptions;

// An oracle whose answers come from a Python callable `ask(object, prefix)`, returning a bool,
// a dict or an object with `feasible` (and optionally `reason`, `blockers`).
class PythonOracle : public taskplan::FeasibilityOracle {
 public:
  PythonOracle(py::function ask, std::vector<std::string> obstacles, std::string target, std::string name,
               py::object ask_many, std::string content_hash)
      : ask_(std::move(ask)),
        ask_many_(std::move(ask_many)),
        obstacles_(std::move(obstacles)),
        target_(std::move(target)),
        name_(std::move(name)),
        hash_(content_hash.empty() ? "python:" + name_ : std::move(content_hash)) {
    if (obstacles_.empty()) throw InputError("Oracle: expected at least one obstacle name");
    for (const std::string& o : obstacles_) {
      if (!IsValidName(o)) throw InputError("Oracle: obstacle '" + o.substr(0, 64) + "': expected " + kNameRule);
    }
    if (!IsValidName(target_)) throw InputError("Oracle: target '" + target_.substr(0, 64) + "': expected " + kNameRule);
  }
  ~PythonOracle() override {
    py::gil_scoped_acquire gil;
    ask_ = py::function();
    ask_many_ = py::object();
  }

  std::vector<std::string> Obstacles() const override { return obstacles_; }
  std::string Target() const override { return target_; }
  std::string ContentHash() const override { return hash_; }

 protected:
  // Records and margins given by add_extra (a worker's moves), written to the cache with the
  // file's own.
  nlohmann::json MergeExtra(const nlohmann::json& on_disk) const override {
    std::map<std::string, nlohmann::json> merged, margins;
    Take(on_disk, "records", &merged);
    Take(on_disk, "margins", &margins);
    {
      std::lock_guard<std::mutex> lock(records_mutex_);
      for (const auto& [key, r] : records_) merged[key] = r;
      for (const auto& [key, m] : margins_) margins[key] = m;
    }
    if (merged.empty() && margins.empty()) return nullptr;
    nlohmann::json out = {{"records", nlohmann::json::array()}};
    for (auto& [key, r] : merged) out["records"].push_back(std::move(r));
    if (!margins.empty()) {
      out["margins"] = nlohmann::json::array();
      for (auto& [key, m] : margins) out["margins"].push_back(std::move(m));
    }
    return out;
  }
  void LoadExtra(const nlohmann::json& extra) override {
    std::lock_guard<std::mutex> lock(records_mutex_);
    Take(extra, "records", &records_);
    Take(extra, "margins", &margins_);
  }
  taskplan::Answer DoAsk(const taskplan::Sequence& relocated, const std::string& object) override {
    py::gil_scoped_acquire gil;
    const py::object r = ask_(object, py::cast(relocated));
    return AnswerOf(r, object);
  }
  // A batch: to `ask_many(questions)` (a list of (object, prefix)) when given, which may
  // answer them in parallel (on Dask workers, say); else one by one.
  std::vector<taskplan::Answer> DoAskMany(const std::vector<taskplan::Question>& questions) override {
    py::gil_scoped_acquire gil;
    if (ask_many_.is_none()) return FeasibilityOracle::DoAskMany(questions);
    py::list batch;
    for (const taskplan::Question& q : questions) batch.append(py::make_tuple(q.object, py::cast(q.relocated)));
    const py::object r = ask_many_(batch);
    const py::list answers = py::list(r);
    if (answers.size() != questions.size()) {
      throw InputError("oracle ask_many: " + std::to_string(answers.size()) + " answers to " +
                       std::to_string(questions.size()) + " questions");
    }
    std::vector<taskplan::Answer> out;
    for (size_t i = 0; i < questions.size(); ++i) out.push_back(AnswerOf(answers[i], questions[i].object));
    return out;
  }

 private:
  // The entries of an extra's list `key` ({"records": [{"sequence": [...], ...}]}) by sequence.
  static void Take(const nlohmann::json& extra, const char* key, std::map<std::string, nlohmann::json>* into) {
    if (!extra.is_object() || !extra.contains(key) || !extra[key].is_array()) return;
    for (const nlohmann::json& r : extra[key]) {
      if (r.is_object() && r.contains("sequence") && r["sequence"].is_array()) (*into)[r["sequence"].dump()] = r;
    }
  }

  static taskplan::Answer AnswerOf(const py::handle& r, const std::string& object) {
    taskplan::Answer a;
    py::object feasible, reason, blockers;
    if (py::isinstance<py::bool_>(r)) {
      feasible = py::reinterpret_borrow<py::object>(r);
    } else if (py::isinstance<py::dict>(r)) {
      const py::dict d = py::reinterpret_borrow<py::dict>(r);
      if (!d.contains("feasible")) throw InputError("oracle answer for " + object + ": a dict without 'feasible'");
      feasible = d["feasible"];
      if (d.contains("reason")) reason = d["reason"];
      if (d.contains("blockers")) blockers = d["blockers"];
    } else if (py::hasattr(r, "feasible")) {
      feasible = r.attr("feasible");
      if (py::hasattr(r, "reason")) reason = r.attr("reason");
      if (py::hasattr(r, "blockers")) blockers = r.attr("blockers");
    } else {
      throw InputError("oracle answer for " + object + ": expected a bool, a dict or an object with 'feasible', got " +
                       std::string(py::str(py::type::of(r))));
    }
    a.feasible = feasible.cast<bool>();
    if (reason && !reason.is_none()) a.reason = reason.cast<std::string>();
    if (!a.feasible && a.reason.empty()) a.reason = "refused";
    if (a.feasible) a.reason.clear();
    if (blockers && !blockers.is_none() && !a.feasible) {
      a.blockers = blockers.cast<std::vector<std::vector<std::string>>>();
    }
    return a;
  }

  py::function ask_;
  py::object ask_many_;
  std::vector<std::string> obstacles_;
  std::string target_, name_, hash_;
  mutable std::mutex records_mutex_;
  std::map<std::string, nlohmann::json> records_;
  std::map<std::string, nlohmann::json> margins_;
};

// Interrupt check points ask Python whether Ctrl-C was pressed (only the main thread runs
// Python's handler; elsewhere this is a no-op).
int PollPythonSignals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Clear();
    return SIGINT;
  }
  return 0;
}

// Defines each field of an options struct as a read-write attribute.
template <class Class>
struct FieldBinder {
  Class& c;
  py::list* names;
  template <class C, class T>
  void operator()(const char* name, T C::*member, const char* help) {
    c.def_readwrite(name, member, help);
    names->append(name);
  }
};

// Binds an options struct: its fields as read-write attributes, from its one list.
template <class Options, class Class>
void BindFields(Class& c) {
  py::list names;
  FieldBinder<Class> b{c, &names};
  Options::Fields(b);
  c.attr("fields") = names;
  c.def("validate", &Options::Validate, "raises SceneError naming the first bad field");
  c.def("to_json", [](const Options& o) { return api::OptionsToJson(o); });
  c.def_static(
      "load",
      [](const std::string& path) {
        Options o;
        api::ReadOptionsFile(path, &o);
        return o;
      },
      "options from a YAML or JSON file");
}

// A numpy array of rows of doubles.
template <class Row>
py::array_t<double> Matrix(const std::vector<Row>& rows, size_t width) {
  py::array_t<double> a({rows.size(), width});
  auto m = a.template mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t k = 0; k < width && k < rows[i].size(); ++k) m(i, k) = rows[i][k];
  }
  return a;
}

// Margins as a dict by name (slip_mm, ...), in the order the verdict reads them.
py::dict MarginsDict(const std::vector<api::MarginFigure>& margins) {
  py::dict d;
  for (const api::MarginFigure& f : margins) d[py::str(f.name)] = f;
  return d;
}

// to_json / to_dict / __str__ of a result with ToJson() and ToText().
template <class Result, class Class>
void BindPrinting(Class& c) {
  c.def("to_json", &Result::ToJson, "exactly the JSON the command line prints");
  c.def("to_dict", [](const Result& r) { return py::module_::import("json").attr("loads")(r.ToJson()); });
  c.def("__str__", [](const Result& r) {
    std::string t = r.ToText();
    if (!t.empty() && t.back() == '\n') t.pop_back();
    return t;
  });
}

// Errors: InputError as qtree.SceneError (with .problems), the time limit, Ctrl-C.
void BindErrors(py::module_& m) {
  static py::exception<InputError> scene_error(m, "SceneError", PyExc_ValueError);
  static py::exception<LimitReached> limit_error(m, "LimitReached", PyExc_TimeoutError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::list problems;
      for (const InputProblem& q : e.problems()) problems.append(py::make_tuple(q.file, q.line, q.column, q.message));
      py::object err = py::handle(scene_error.ptr())(e.what());  // an instance, with the problems
      err.attr("problems") = problems;
      PyErr_SetObject(scene_error.ptr(), err.ptr());
    } catch (const LimitReached& e) {
      limit_error(e.what());
    } catch (const Interrupted& e) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

// The options structs, their fields from their one list.
void BindOptions(py::module_& m) {
  py::class_<api::PlanOptions> plan_options(m, "PlanOptions", "options of plan and analyze");
  plan_options.def(py::init<>());
  BindFields<api::PlanOptions>(plan_options);
  py::class_<api::BenchOptions, api::PlanOptions> bench_options(m, "BenchOptions", "options of bench");
  bench_options.def(py::init<>());
  BindFields<api::BenchOptions>(bench_options);
  py::class_<api::RenderOptions> render_options(m, "RenderOptions", "options of render");
  render_options.def(py::init<>());
  BindFields<api::RenderOptions>(render_options);
  py::class_<api::RelocateOptions> relocate_options(m, "RelocateOptions", "options of relocate");
  relocate_options.def(py::init<>());
  BindFields<api::RelocateOptions>(relocate_options);
}

// Scenes and how they settle.
void BindScenes(py::module_& m) {
  py::class_<api::Scene>(m, "Scene", "a checked scene")
      .def_static("load", &api::Scene::Load, py::arg("path"), "reads and checks a scene file (raises SceneError)",
                  py::call_guard<py::gil_scoped_release>())
      .def_static("from_string", &api::Scene::FromString, py::arg("yaml"), py::arg("label") = "<string>",
                  py::arg("base_dir") = ".", "a scene from its YAML text")
      .def_property_readonly("name", &api::Scene::name)
      .def_property_readonly("file", &api::Scene::file)
      .def_property_readonly("target", &api::Scene::target)
      .def_property_readonly("obstacles", &api::Scene::obstacles)
      .def_property_readonly("fixtures", &api::Scene::fixtures)
      .def("to_yaml", &api::Scene::ToYaml, py::arg("comment") = "")
      .def("__repr__", [](const api::Scene& s) {
        return "<qtree.Scene '" + s.name() + "' from " + s.file() + ": " + std::to_string(s.obstacles().size()) +
               " obstacles, target " + s.target() + ">";
      });

  py::class_<api::RestingObject>(m, "RestingObject")
      .def_readonly("name", &api::RestingObject::name)
      .def_readonly("shape", &api::RestingObject::shape)
      .def_readonly("target", &api::RestingObject::target)
      .def_readonly("fixture", &api::RestingObject::fixture)
      .def_readonly("distance_from_base", &api::RestingObject::distance_from_base)
      .def_readonly("moved", &api::RestingObject::moved)
      .def_readonly("tilt_deg", &api::RestingObject::tilt_deg)
      .def_readonly("levelled_deg", &api::RestingObject::levelled_deg)
      .def_readonly("touching", &api::RestingObject::touching);
  py::class_<api::SceneReport> report(m, "SceneReport", "how a scene settled");
  report.def_readonly("scene", &api::SceneReport::scene)
      .def_readonly("settle_seconds", &api::SceneReport::settle_seconds)
      .def_readonly("bodies", &api::SceneReport::bodies)
      .def_readonly("dofs", &api::SceneReport::dofs)
      .def_readonly("objects", &api::SceneReport::objects)
      .def_readonly("arm_contacts", &api::SceneReport::arm_contacts);
  BindPrinting<api::SceneReport>(report);
  m.def("check", &api::CheckScene, py::arg("scene"), "settles the scene for a second and reports",
        py::call_guard<py::gil_scoped_release>());
}

// One relocation question and its answer.
void BindRelocation(py::module_& m) {
  py::enum_<api::Stage>(m, "Stage")
      .value("none", api::Stage::kNone)
      .value("planning", api::Stage::kPlanning)
      .value("stpik_check", api::Stage::kCheck)
      .value("physics", api::Stage::kPhysics);
  py::class_<api::Grip>(m, "Grip")
      .def_readonly("weld", &api::Grip::weld)
      .def_readonly("slip_mm", &api::Grip::slip_mm)
      .def_readonly("tilt_in_hand_deg", &api::Grip::tilt_in_hand_deg)
      .def_readonly("placed_tilt_deg", &api::Grip::placed_tilt_deg);
  py::class_<api::Timing>(m, "Timing")
      .def_readonly("grasps", &api::Timing::grasps)
      .def_readonly("planning", &api::Timing::planning)
      .def_readonly("stpik_check", &api::Timing::stpik_check)
      .def_readonly("physics", &api::Timing::physics)
      .def_readonly("total", &api::Timing::total)
      .def_readonly("simulated", &api::Timing::simulated);
  py::class_<api::Motion>(m, "Motion", "the recorded motion: frames of the coordinates that moved")
      .def_readonly("fps", &api::Motion::fps)
      .def_readonly("qpos_index", &api::Motion::qpos_index)
      .def_readonly("phases", &api::Motion::phases)
      .def_property_readonly("times", [](const api::Motion& mo) { return py::array_t<double>(mo.times.size(), mo.times.data()); })
      .def_property_readonly("frames", [](const api::Motion& mo) { return Matrix(mo.frames, mo.qpos_index.size()); });
  py::class_<api::MarginFigure>(m, "Margin", "one quantity a physics verdict read, beside the limit it held it to")
      .def_readonly("name", &api::MarginFigure::name)
      .def_readonly("value", &api::MarginFigure::value)
      .def_readonly("limit", &api::MarginFigure::limit)
      .def_readonly("at_least", &api::MarginFigure::at_least)
      .def_readonly("headroom", &api::MarginFigure::headroom)
      .def("__repr__", [](const api::MarginFigure& f) {
        std::ostringstream out;
        out << "Margin(" << f.name << "=" << f.value << (f.at_least ? ", at_least=" : ", limit=") << f.limit
            << ", headroom=" << f.headroom << ")";
        return out.str();
      });
  py::class_<api::RelocationAnswer> answer(m, "RelocationAnswer", "the motion layer's answer to one relocation");
  answer.def_readonly("object", &api::RelocationAnswer::object)
      .def_readonly("after", &api::RelocationAnswer::after)
      .def_readonly("feasible", &api::RelocationAnswer::feasible)
      .def_readonly("reason", &api::RelocationAnswer::reason)
      .def_readonly("refused_at", &api::RelocationAnswer::refused_at)
      .def_readonly("detail", &api::RelocationAnswer::detail)
      .def_readonly("blockers", &api::RelocationAnswer::blockers)
      .def_readonly("physics", &api::RelocationAnswer::physics)
      .def_readonly("ways_closed", &api::RelocationAnswer::ways_closed)
      .def_readonly("grip", &api::RelocationAnswer::grip)
      .def_readonly("timing", &api::RelocationAnswer::timing)
      .def_readonly("motion", &api::RelocationAnswer::motion)
      .def_readonly("adjudicated", &api::RelocationAnswer::adjudicated)
      .def_property_readonly("margins", [](const api::RelocationAnswer& a) { return MarginsDict(a.margins); })
      .def_property_readonly("destination",
                             [](const api::RelocationAnswer& a) { return py::array_t<double>(2, a.destination.data()); })
      .def_property_readonly("trajectory", [](const api::RelocationAnswer& a) { return Matrix(a.trajectory, 7); });
  BindPrinting<api::RelocationAnswer>(answer);
  m.def("relocate", &api::Relocate, py::arg("scene"), py::arg("object"), py::arg("after"), py::arg("options"),
        "asks the motion layer to relocate `object` after `after`", py::call_guard<py::gil_scoped_release>());
}

// Problems, the oracle interface and Python-defined oracles.
void BindOracles(py::module_& m) {
  py::class_<taskplan::Answer>(m, "OracleAnswer", "an oracle's answer: feasible, reason, blockers")
      .def_readonly("feasible", &taskplan::Answer::feasible)
      .def_readonly("reason", &taskplan::Answer::reason)
      .def_readonly("blockers", &taskplan::Answer::blockers)
      .def("__repr__", [](const taskplan::Answer& a) {
        return std::string("OracleAnswer(feasible=") + (a.feasible ? "True" : "False") + ", reason='" + a.reason + "')";
      });
  py::class_<taskplan::FeasibilityOracle, std::shared_ptr<taskplan::FeasibilityOracle>>(m, "FeasibilityOracle")
      .def("obstacles", &taskplan::FeasibilityOracle::Obstacles)
      .def("target", &taskplan::FeasibilityOracle::Target)
      .def("content_hash", &taskplan::FeasibilityOracle::ContentHash)
      .def("computed_calls", &taskplan::FeasibilityOracle::computed_calls)
      .def("ask", &taskplan::FeasibilityOracle::Ask, py::arg("prefix"), py::arg("object"),
           py::call_guard<py::gil_scoped_release>())
      .def(
          "ask_many",
          [](taskplan::FeasibilityOracle& o, const std::vector<std::pair<std::string, taskplan::Sequence>>& q) {
            std::vector<taskplan::Question> questions;
            for (const auto& [object, prefix] : q) questions.push_back({prefix, object});
            py::gil_scoped_release release;
            return o.AskMany(questions);
          },
          py::arg("questions"), "answers to [(object, prefix), ...], the independent ones at once")
      .def("save_cache", &taskplan::FeasibilityOracle::SaveCache, py::arg("path"))
      .def(
          "extra_of",
          [](const taskplan::FeasibilityOracle& o, const std::vector<taskplan::Sequence>& sequences) {
            const nlohmann::json j = o.ExtraOf(sequences);
            return j.is_null() ? std::string() : j.dump();
          },
          py::arg("sequences"), "the motion records of the moves that reached these sequences, as JSON ('' when none)")
      .def(
          "add_extra",
          [](taskplan::FeasibilityOracle& o, const std::string& text) {
            if (text.empty()) return;
            const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
            if (j.is_discarded()) throw InputError("add_extra: expected the JSON extra_of gives");
            o.AddExtra(j);
          },
          py::arg("extra"), "takes in what extra_of gave (another oracle's records), for save_cache")
      .def("load_cache", &taskplan::FeasibilityOracle::LoadCache, py::arg("path"));
  py::class_<PythonOracle, taskplan::FeasibilityOracle, std::shared_ptr<PythonOracle>>(m, "PythonOracle")
      .def(py::init<py::function, std::vector<std::string>, std::string, std::string, py::object, std::string>(),
           py::arg("ask"), py::arg("obstacles"), py::arg("target"), py::arg("name") = "python",
           py::arg("ask_many") = py::none(), py::arg("content_hash") = "");
  m.def(
      "scene_oracle",
      [](const api::Scene& scene, bool no_physics, int threads, bool record) {
        api::PlanOptions o;
        o.no_physics = no_physics;
        o.oracle_threads = threads;
        return api::Problem::OfScene(scene).MakeOracle(o, record ? api::kRecordFps : 0.0);
      },
      py::arg("scene"), py::arg("no_physics") = false, py::arg("threads") = 1, py::arg("record") = false,
      "the motion layer of a scene as an oracle (physics, or kinematic with no_physics); with record, "
      "physics records each move's frames as a cache keeps them",
      py::call_guard<py::gil_scoped_release>());
  m.def(
      "bench_table",
      [](const std::string& csv, const std::map<std::string, std::array<double, 3>>& published) {
        return taskplan::FormatTable(taskplan::Summarize(taskplan::ParseCsv(csv)), published);
      },
      py::arg("csv"), py::arg("published") = std::map<std::string, std::array<double, 3>>{},
      "the table qtree bench prints, from runs as its CSV (every policy's runs) and the paper's figures");
  py::class_<api::Problem>(m, "Problem", "what a plan is made on")
      .def_static("of_scene", &api::Problem::OfScene)
      .def_static("load_synthetic", &api::Problem::LoadSynthetic, py::arg("path"))
      .def_static("of_oracle", &api::Problem::OfOracle, py::arg("oracle"), py::arg("label") = "custom",
                  py::arg("kind") = "custom")
      .def_property_readonly("source", &api::Problem::source)
      .def_property_readonly("synthetic", &api::Problem::synthetic)
      .def_property_readonly("published", &api::Problem::published,
                             "a paper fit's published figures by policy (episodes, MP calls, 1st*)");
}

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
      [](const api::Scene& scene, const std::string& out, bool quiet) {
        api::RunOptions o;
        o.out = out;
        o.quiet = quiet;
        return api::Run(scene, o);
      },
      py::arg("scene"), py::arg("out") = "", py::arg("quiet") = true, "the main job: check, plan with physics, render",
      py::call_guard<py::gil_scoped_release>());

  m.def(
      "generate_synthetic", [](int objects, int level, uint64_t seed) { return api::GenerateSynthetic(objects, level, seed).yaml; },
      py::arg("objects"), py::arg("level"), py::arg("seed"), "a synthetic problem with a unique optimum, as YAML");
}

}  // namespace

PYBIND11_MODULE(_qtree, m) {
  m.doc() = "qtree: task-and-motion planning to grasp a target out of clutter (the C++ API's binding)";
  SetInterruptPoll(&PollPythonSignals);
  BindErrors(m);
  BindOptions(m);
  BindScenes(m);
  BindRelocation(m);
  BindOracles(m);
  BindPlans(m);
  BindRendering(m);
  m.def("data_dir", &api::DataDir, "the folder of qtree's data (mjcf/, assets/, scenes/)");
  m.def("build_info", [] {
    py::dict d;
    d["version"] = api::Version();
    d["commit"] = QTREE_COMMIT;
    d["mujoco"] = api::MujocoVersion();
    return d;
  }, "what results record: qtree's version and commit, MuJoCo's version");
  m.attr("__version__") = api::Version();
}

}  // namespace qtree::python
