// The binding's oracles: problems, the oracle interface, and an oracle whose answers come
// from Python.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "api/qtree.h"
#include "python/binding.h"

namespace qtree::python {

namespace {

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
    ExtraEntries merged;
    merged.Take(on_disk);
    std::lock_guard<std::mutex> lock(records_mutex_);
    for (const auto& [key, r] : extra_.records) merged.records[key] = r;
    for (const auto& [key, m] : extra_.margins) merged.margins[key] = m;
    return merged.ToJson();
  }
  void LoadExtra(const nlohmann::json& extra) override {
    std::lock_guard<std::mutex> lock(records_mutex_);
    extra_.Take(extra);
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
  ExtraEntries extra_;  // the records and margins add_extra gave
};

}  // namespace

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

}  // namespace qtree::python
