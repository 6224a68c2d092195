#include "read.hpp"

#include <pybind11/numpy.h>

#include <cmath>

#include "nvis/kernels/error.hpp"

namespace nvis::python {

namespace py = pybind11;

namespace {

// Python's float(), or nullptr, for number types other than float and int
// (NumPy scalars, Fraction); strings have no nb_float and are refused.
PyObject* as_float(PyObject* x) {
  if (PyIndex_Check(x)) {
    PyObject* i = PyNumber_Index(x);
    if (!i) return nullptr;
    PyObject* f = PyFloat_FromDouble(PyLong_AsDouble(i));
    Py_DECREF(i);
    return PyErr_Occurred() ? (Py_XDECREF(f), nullptr) : f;
  }
  const PyNumberMethods* m = Py_TYPE(x)->tp_as_number;
  return m && m->nb_float ? PyNumber_Float(x) : nullptr;
}

double checked(double v, const Where& where) {
  if (!std::isfinite(v)) throw Error("number.range", where.name() + " is not a finite double");
  return v;
}

std::string point_name(const RowsSpec& spec, std::size_t i) {
  return std::string(spec.what) + " point " + std::to_string(i);
}

void check_dimension(std::size_t got, std::size_t i, const RowsSpec& spec, std::size_t n) {
  if (n == 0 && (got < 2 || got > 5))
    throw Error("point.dimension", point_name(spec, i) + " has " + std::to_string(got) +
                                       " coordinates; nvis works in dimensions 2 to 5");
  if (n != 0 && got != n)
    throw Error("point.mixed_dimensions", point_name(spec, i) + " has " + std::to_string(got) +
                                              " coordinates, but the first point has " + std::to_string(n));
}

void check_count(std::size_t got, const RowsSpec& spec) {
  if (spec.count != 0 && got != spec.count)
    throw Error(spec.rule, std::string(spec.what) + " must have " + std::to_string(spec.count) +
                               " points, got " + std::to_string(got));
}

PointRows read_array(py::handle obj, const RowsSpec& spec) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw Error("point.number", std::string(spec.what) + " is an array whose elements are not numbers");
  }
  if (a.ndim() == 1) throw Error("point.array", point_name(spec, 0) + " is not an array of coordinates");
  if (a.ndim() != 2) throw Error(spec.rule, std::string(spec.what) + " must be a 2-D array of points");
  PointRows out;
  out.rows = static_cast<std::size_t>(a.shape(0));
  check_count(out.rows, spec);
  out.n = static_cast<std::size_t>(a.shape(1));
  if (out.rows > 0) check_dimension(out.n, 0, spec, spec.n);
  const double* data = a.data();
  out.xs.assign(data, data + out.rows * out.n);
  for (std::size_t k = 0; k < out.xs.size(); ++k) checked(out.xs[k], {spec.what, k / out.n, k % out.n});
  return out;
}

void read_point(PyObject* p, std::size_t i, const RowsSpec& spec, PointRows& out) {
  if (!PyList_Check(p) && !PyTuple_Check(p)) {
    if (py::isinstance<py::array>(p)) {
      const PointRows one = read_array(py::reinterpret_borrow<py::object>(p).attr("reshape")(1, -1),
                                       {spec.what, spec.rule, 0, out.n});
      check_dimension(one.n, i, spec, out.n);
      out.n = one.n;
      out.xs.insert(out.xs.end(), one.xs.begin(), one.xs.end());
      return;
    }
    throw Error("point.array", point_name(spec, i) + " is not an array of coordinates");
  }
  const std::size_t got = static_cast<std::size_t>(PySequence_Fast_GET_SIZE(p));
  check_dimension(got, i, spec, out.n);
  out.n = got;
  PyObject** items = PySequence_Fast_ITEMS(p);
  for (std::size_t j = 0; j < got; ++j) out.xs.push_back(read_coordinate(items[j], {spec.what, i, j}));
}

}  // namespace

std::string Where::name() const {
  return "coordinate " + std::to_string(coord) + " of " + what + " point " + std::to_string(point);
}

double read_coordinate(PyObject* x, const Where& where) {
  if (PyFloat_Check(x)) return checked(PyFloat_AS_DOUBLE(x), where);
  if (PyBool_Check(x)) throw Error("point.number", where.name() + " is not a number (got bool)");
  if (PyLong_Check(x)) {
    const double v = PyLong_AsDouble(x);
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw Error("number.range", where.name() + " is outside the double range");
    }
    return v;
  }
  PyObject* f = as_float(x);
  if (!f) {
    PyErr_Clear();
    throw Error("point.number", where.name() + " is not a number (got " + Py_TYPE(x)->tp_name + ")");
  }
  const double v = PyFloat_AS_DOUBLE(f);
  Py_DECREF(f);
  return checked(v, where);
}

PointRows read_rows(py::handle obj, const RowsSpec& spec) {
  PyObject* o = obj.ptr();
  if (!PyList_Check(o) && !PyTuple_Check(o)) {
    if (py::isinstance<py::array>(obj)) return read_array(obj, spec);
    throw Error(spec.rule, std::string(spec.what) + " must be a list of points, got " + Py_TYPE(o)->tp_name);
  }
  PointRows out;
  out.rows = static_cast<std::size_t>(PySequence_Fast_GET_SIZE(o));
  check_count(out.rows, spec);
  out.n = spec.n;
  for (std::size_t i = 0; i < out.rows; ++i) read_point(PySequence_Fast_GET_ITEM(o, i), i, spec, out);
  return out;
}

query::Kernel read_kernel(std::string_view name) {
  if (name == "filtered") return query::Kernel::Filtered;
  if (name == "double") return query::Kernel::Double;
  if (name == "exact") return query::Kernel::Exact;
  throw Error("query.kernel",
              "kernel must be \"double\", \"filtered\" or \"exact\", got \"" + std::string(name) + "\"");
}

}  // namespace nvis::python
