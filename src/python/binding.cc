// The Python binding (module qtree._qtree): a thin layer over the public C++ API (src/api). It
// adds no logic of its own: conversions, the GIL released around long calls, exceptions
// translated, and a Python callable adapted to the oracle interface (binding_oracle.cc).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <string>

#include "api/qtree.h"
#include "python/binding.h"

namespace qtree::python {

namespace {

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

// Errors: InputError as qtree.SceneError (with .problems), the time limit, Ctrl-C.
void BindErrors(py::module_& m) {
  static py::exception<InputError> scene_error(m, "SceneError", PyExc_ValueError);
  static py::exception<LimitReached> limit_error(m, "LimitReached", PyExc_TimeoutError);
  py::register_exception_translator([](std::exception_ptr p) {
    // a SceneError instance carrying its problems as (file, line, column, message)
    auto raise = [](const std::string& message, const std::vector<InputProblem>& list) {
      py::list problems;
      for (const InputProblem& q : list) problems.append(py::make_tuple(q.file, q.line, q.column, q.message));
      py::object err = py::handle(scene_error.ptr())(message);
      err.attr("problems") = problems;
      PyErr_SetObject(scene_error.ptr(), err.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const OptionError& e) {
      // named as Python spells it: the keyword argument
      const std::string message = "keyword " + e.option() + ": " + e.expected();
      raise(message, {InputProblem{"", 0, 0, message}});
    } catch (const InputError& e) {
      raise(e.what(), e.problems());
    } catch (const LimitReached& e) {
      limit_error(e.what());
    } catch (const Interrupted& e) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

// The options structs, their fields from their one list.
void BindOptions(py::module_& m) {
  py::class_<api::Progress>(m, "Progress", "one progress event of a long call: its figures and the line qtree prints")
      .def_readonly("stage", &api::Progress::stage)
      .def_readonly("done", &api::Progress::done)
      .def_readonly("episode", &api::Progress::episode)
      .def_readonly("oracle_calls", &api::Progress::oracle_calls)
      .def_readonly("epsilon", &api::Progress::epsilon)
      .def_readonly("qbar", &api::Progress::qbar)
      .def_readonly("round", &api::Progress::round)
      .def_readonly("lower_bound", &api::Progress::lower_bound)
      .def_readonly("breadth_first", &api::Progress::breadth_first)
      .def_readonly("prefixes", &api::Progress::prefixes)
      .def_readonly("feasible_sequences", &api::Progress::feasible_sequences)
      .def_readonly("best_level", &api::Progress::best_level)
      .def_readonly("seconds", &api::Progress::seconds)
      .def_readonly("text", &api::Progress::text)
      .def("__str__", [](const api::Progress& p) { return p.text; })
      .def("__repr__", [](const api::Progress& p) { return "<qtree.Progress " + p.stage + ": " + p.text + ">"; });
  py::class_<api::PlanOptions> plan_options(m, "PlanOptions", "options of plan and analyze");
  plan_options.def(py::init<>());
  BindFields<api::PlanOptions>(plan_options);
  // a callable, called on the calling thread with the GIL held (pybind11's function caster)
  plan_options.def_readwrite("progress", &api::PlanOptions::progress,
                             "a callable hearing every progress event (a qtree.Progress); None: none");
  py::class_<api::BenchOptions, api::PlanOptions> bench_options(m, "BenchOptions", "options of bench");
  bench_options.def(py::init<>());
  BindFields<api::BenchOptions>(bench_options);
  py::class_<api::RenderOptions> render_options(m, "RenderOptions", "options of render");
  render_options.def(py::init<>());
  BindFields<api::RenderOptions>(render_options);
  render_options.def_readwrite("progress", &api::RenderOptions::progress,
                               "a callable hearing the drawing's progress (a qtree.Progress); None: none");
  py::class_<api::TrajectoryOptions> trajectory_options(m, "TrajectoryOptions", "options of export_trajectory");
  trajectory_options.def(py::init<>());
  BindFields<api::TrajectoryOptions>(trajectory_options);
  py::class_<api::RelocateOptions> relocate_options(m, "RelocateOptions", "options of relocate");
  relocate_options.def(py::init<>());
  BindFields<api::RelocateOptions>(relocate_options);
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
  BindExecution(m);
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
