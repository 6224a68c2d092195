// The heavy ops (minimal_polytope, split, visible, visible_from_point, and
// side and stabs by name) through the protocol's own op functions: the
// Python fields become a JSON query in C++, the op runs without the GIL, and
// its JSON answer becomes Python values for the Python layer to wrap. Their
// work is milliseconds; the JSON costs microseconds (docs/python.md).
#include <pybind11/numpy.h>

#include <exception>
#include <new>
#include <nlohmann/json.hpp>

#include "nvis/kernels/error.hpp"
#include "query/op.hpp"
#include "read.hpp"

namespace nvis::python {

namespace py = pybind11;
using nlohmann::json;

namespace {

// Deeper values are refused: a list that contains itself would otherwise
// recurse until the stack overflows.
constexpr int max_depth = 64;

json to_json(py::handle v, int depth);

json sequence_json(py::handle v, int depth) {
  json out = json::array();
  for (py::handle item : v) out.push_back(to_json(item, depth + 1));
  return out;
}

json number_json(py::handle v) {
  PyObject* o = v.ptr();
  if (PyFloat_Check(o)) return PyFloat_AS_DOUBLE(o);
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(o, &overflow);
  if (!overflow) return i;
  // Beyond 64 bits: the nearest double, as a JSON number that long is read.
  return read_coordinate(o, {"a number"});
}

json to_json(py::handle v, int depth) {
  if (depth > max_depth) throw Error("python.nesting", "the arguments nest deeper than 64 levels");
  PyObject* o = v.ptr();
  if (o == Py_None) return nullptr;
  if (PyBool_Check(o)) return o == Py_True;
  if (PyFloat_Check(o) || PyLong_Check(o)) return number_json(v);
  if (PyUnicode_Check(o)) return v.cast<std::string>();
  if (PyList_Check(o) || PyTuple_Check(o)) return sequence_json(v, depth);
  if (py::isinstance<py::array>(v)) return to_json(v.attr("tolist")(), depth);
  if (PyDict_Check(o)) {
    json out = json::object();
    for (auto [key, value] : py::reinterpret_borrow<py::dict>(v))
      out[py::str(key).cast<std::string>()] = to_json(value, depth + 1);
    return out;
  }
  // Other numbers (NumPy scalars, Fraction): their nearest double.
  if (PyIndex_Check(o) || (Py_TYPE(o)->tp_as_number && Py_TYPE(o)->tp_as_number->nb_float))
    return read_coordinate(o, {"a number"});
  throw Error("python.type",
              std::string("a value of type ") + Py_TYPE(o)->tp_name + " cannot be given to nvis");
}

py::object from_json(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case json::value_t::number_integer:
      return py::int_(v.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return py::int_(v.get<std::uint64_t>());
    case json::value_t::number_float:
      return py::float_(v.get<double>());
    case json::value_t::string:
      return py::str(v.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list out(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) out[i] = from_json(v[i]);
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : v.items()) out[py::str(key)] = from_json(value);
      return out;
    }
    default:
      break;
  }
  throw Error("internal", "the answer holds a value of JSON type " + std::string(v.type_name()));
}

// As answer_line does: an nvis::Error carries its rule; any other failure
// but memory is a bug, reported as the rule "internal".
json call_op(query::OpFunction op, const json& body, query::Kernel kernel) {
  try {
    return op(query::Query{body, kernel});
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("internal", std::string("internal error, please report it: ") + e.what());
  }
}

py::object run_op(std::string_view name, py::dict fields, std::string_view kernel) {
  const query::Kernel k = read_kernel(kernel);
  const query::OpFunction op = query::find_op(name);
  if (!op)
    throw Error("query.unknown_op",
                "unknown op \"" + std::string(name) + "\"; the ops are " + query::op_names());
  const json body = to_json(fields, 0);
  json answer;
  {
    py::gil_scoped_release release;
    answer = call_op(op, body, k);
  }
  return from_json(answer);
}

}  // namespace

void bind_ops(py::module_& m) {
  m.def("run_op", &run_op, py::arg("op"), py::arg("fields"), py::arg("kernel") = "filtered",
        "Answers one protocol query {op, fields...} in-process; the answer's JSON members as a dict.");
  m.attr("OPS") = query::op_names();
}

}  // namespace nvis::python
