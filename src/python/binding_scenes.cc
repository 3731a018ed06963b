// The binding's scenes and relocation questions.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "api/qtree.h"
#include "python/binding.h"

namespace qtree::python {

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

  py::class_<api::RestingObject> resting(m, "RestingObject", "how an object rests after settling");
  BindFields<api::RestingObject>(resting);
  py::class_<api::SceneReport> report(m, "SceneReport", "how a scene settled");
  BindFields<api::SceneReport>(report);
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
  py::enum_<api::Status> status(m, "Status", "how a relocation ended");
  for (int k = 0; k <= static_cast<int>(api::Status::kUnknownObject); ++k) {
    const auto v = static_cast<api::Status>(k);
    status.value(v == api::Status::kFeasible ? "feasible" : api::StatusName(v), v);
  }
  py::class_<api::Grip> grip(m, "Grip", "how the hand held the object");
  BindFields<api::Grip>(grip);
  py::class_<api::Timing> timing(m, "Timing", "seconds per stage of a relocation");
  BindFields<api::Timing>(timing);
  py::class_<api::Motion> motion(m, "Motion", "the recorded motion: frames of the coordinates that moved");
  BindFields<api::Motion>(motion, {"times", "frames"});
  motion.def_property_readonly("times", [](const api::Motion& mo) { return py::array_t<double>(mo.times.size(), mo.times.data()); })
      .def_property_readonly("frames", [](const api::Motion& mo) { return Matrix(mo.frames, mo.qpos_index.size()); });
  py::class_<api::MarginFigure> margin(m, "Margin", "one quantity a physics verdict read, beside the limit it held it to");
  BindFields<api::MarginFigure>(margin);
  margin.def("__repr__", [](const api::MarginFigure& f) {
        std::ostringstream out;
        out << "Margin(" << f.name << "=" << f.value << (f.at_least ? ", at_least=" : ", limit=") << f.limit
            << ", headroom=" << f.headroom << ")";
        return out.str();
      });
  py::class_<api::RelocationAnswer> answer(m, "RelocationAnswer", "the motion layer's answer to one relocation");
  BindFields<api::RelocationAnswer>(answer, {"margins", "destination", "trajectory"});
  answer      .def_property_readonly("margins", [](const api::RelocationAnswer& a) { return MarginsDict(a.margins); })
      .def_property_readonly("destination",
                             [](const api::RelocationAnswer& a) { return py::array_t<double>(2, a.destination.data()); })
      .def_property_readonly("trajectory", [](const api::RelocationAnswer& a) { return Matrix(a.trajectory, static_cast<size_t>(a.dof)); });
  BindPrinting<api::RelocationAnswer>(answer);
  m.def("relocate", &api::Relocate, py::arg("scene"), py::arg("object"), py::arg("after"), py::arg("options"),
        "asks the motion layer to relocate `object` after `after`", py::call_guard<py::gil_scoped_release>());
}

}  // namespace qtree::python
