// nvis._nvis: the compiled half of the Python package (python/nvis/ is the
// other). nvis::Error becomes nvis.Error, a ValueError carrying `.rule`.
#include <pybind11/pybind11.h>

#include "nvis/kernels/error.hpp"
#include "read.hpp"

namespace py = pybind11;

namespace nvis::python {

namespace {

// Created once at import, read-only afterwards, so every thread may raise it.
PyObject* error_type = nullptr;

}  // namespace

void raise_error(const Error& e) {
  py::object err = py::reinterpret_steal<py::object>(PyObject_CallFunction(error_type, "s", e.what()));
  if (!err) return;
  err.attr("rule") = py::str(e.rule());
  PyErr_SetObject(error_type, err.ptr());
}

void register_error(py::module_& m) {
  error_type = PyErr_NewExceptionWithDoc("nvis.Error",
                                         "Invalid input: .rule names the rule broken (the CLI's rule names), "
                                         "str(e) says what is wrong.",
                                         PyExc_ValueError, nullptr);
  if (!error_type) throw py::error_already_set();
  PyObject_SetAttrString(error_type, "rule", Py_None);
  m.add_object("Error", py::handle(error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      raise_error(e);
    }
  });
}

}  // namespace nvis::python

PYBIND11_MODULE(_nvis, m) {
  m.doc() = "nvis: exact global visibility in line space, n = 2..5 (the compiled module)";
  m.attr("__version__") = NVIS_VERSION;
  nvis::python::register_error(m);
  nvis::python::bind_predicates(m);
  nvis::python::bind_ops(m);
}
