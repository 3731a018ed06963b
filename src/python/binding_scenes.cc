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

}  // namespace qtree::python
