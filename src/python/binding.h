// What the binding's files share (module qtree._qtree): the helpers that turn results into
// Python values, and the functions that bind each part of the API.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <set>
#include <string>
#include <vector>

#include "api/qtree.h"

namespace qtree::python {

namespace py = pybind11;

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
inline py::dict MarginsDict(const std::vector<api::MarginFigure>& margins) {
  py::dict d;
  for (const api::MarginFigure& f : margins) d[py::str(f.name)] = f;
  return d;
}

// Every field of a result's one list (Result::Fields) as a read-only attribute with its help,
// and the class's `fields`, their names in order; the fields named in `custom` the caller binds
// itself (as numpy arrays or dicts).
template <class Result, class Class>
void BindFields(Class& c, const std::set<std::string>& custom = {}) {
  py::list names;
  auto visit = [&](const char* name, auto member, const char* help) {
    names.append(name);
    if (custom.count(name) == 0) c.def_readonly(name, member, help);
  };
  Result::Fields(visit);
  c.attr("fields") = py::tuple(names);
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

// Each part of the API bound into the module.
void BindScenes(py::module_& m);      // binding_scenes.cc: scenes, their check
void BindRelocation(py::module_& m);  // binding_scenes.cc: one relocation question and its answer
void BindOracles(py::module_& m);     // binding_oracle.cc: problems, the oracle interface, Python oracles
void BindPlans(py::module_& m);       // binding_plans.cc: plans, analyses, benches, progress
void BindRendering(py::module_& m);   // binding_plans.cc: drawing and the main job
void BindExecution(py::module_& m);   // binding_plans.cc: execution in a perturbed world, synthetic problems

}  // namespace qtree::python
