// side and stabs bound directly (no JSON), one call and in batches. A single
// call keeps the GIL: it takes well under a microsecond with Filtered, less
// than releasing and retaking the lock would; the batches release it.
#include <pybind11/numpy.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/stabs.hpp"
#include "nvis/instances.hpp"
#include "query/dispatch.hpp"
#include "read.hpp"

namespace nvis::python {

namespace py = pybind11;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `where` prefixes the message, which is built only when the check fails:
// a batch checks every case, and formatting "case i: " for each cost about
// as much as side itself.
template <class Where>
void check_distinct(const double* p, const double* q, std::size_t n, Where&& where) {
  for (std::size_t j = 0; j < n; ++j)
    if (p[j] != q[j]) return;
  throw Error("line.distinct_points",
              where() + "the line's two points coincide; a line needs two distinct points");
}

template <std::size_t n>
HPoint<n> hpoint(const double* x) {
  HPoint<n> h;
  for (std::size_t j = 0; j < n; ++j) h[j] = x[j];
  h[n] = 1.0;
  return h;
}

template <class K, std::size_t n>
int side_at(const double* line, const double* flat) {
  Flat<n> f;
  for (std::size_t i = 0; i + 1 < n; ++i) f.points[i] = hpoint<n>(flat + i * n);
  return to_int(side<K, n>(hpoint<n>(line), hpoint<n>(line + n), f));
}

PointRows read_line(py::handle line) {
  PointRows l = read_rows(line, {"line", "line.two_points", 2, 0});
  check_distinct(l.xs.data(), l.xs.data() + l.n, l.n, [] { return std::string(); });
  return l;
}

int side_py(py::handle line, py::handle flat, std::string_view kernel) {
  const query::Kernel k = read_kernel(kernel);
  const PointRows l = read_line(line);
  const PointRows f = read_rows(flat, {"flat", "flat.count", l.n - 1, l.n});
  return query::with_kernel_and_dimension(
      k, l.n, [&]<class K, std::size_t n>() { return side_at<K, n>(l.xs.data(), f.xs.data()); });
}

template <std::size_t n>
std::vector<Point<n>> points_of(const PointRows& r) {
  std::vector<Point<n>> v(r.rows);
  for (std::size_t i = 0; i < r.rows; ++i) v[i] = r.point<n>(i);
  return v;
}

constexpr const char* stab_names[] = {"interior", "boundary", "miss", "in_plane"};

const char* stabs_py(py::handle line, py::handle face, std::string_view kernel) {
  const query::Kernel k = read_kernel(kernel);
  const PointRows l = read_line(line);
  const PointRows f = read_rows(face, {"face", "face.array", 0, l.n});
  const Stab s = query::with_kernel_and_dimension(k, l.n, [&]<class K, std::size_t n>() {
    return stabs<K, n>(l.point<n>(0), l.point<n>(1), make_face<K, n>(points_of<n>(f)));
  });
  return stab_names[static_cast<int>(s)];
}

// An array of m cases of `rows` points of the n-space, checked finite; a
// single case (2-D) is broadcast to every case when `broadcast`.
struct Batch {
  Array a;
  std::size_t m = 0, rows = 0, n = 0, stride = 0;
};

// The index of the first NaN or infinity, or count. The whole array is
// checked first by integer operations that vectorize (a loop that exits
// early, or that compares doubles, ran one number at a time and took a
// tenth of side_many's time): a double is not finite iff its 11 exponent
// bits are all ones, iff adding one to that field carries into bit 63.
std::size_t first_not_finite(const double* x, std::size_t count) {
  constexpr std::uint64_t exponent = 0x7ffULL << 52, one = 1ULL << 52;
  std::uint64_t carry = 0;
  for (std::size_t k = 0; k < count; ++k) carry |= (std::bit_cast<std::uint64_t>(x[k]) & exponent) + one;
  if (!(carry >> 63)) return count;
  std::size_t k = 0;
  while (std::isfinite(x[k])) ++k;
  return k;
}

Batch read_batch(py::handle obj, const char* what, const char* rule, bool broadcast) {
  Batch b{Array::ensure(obj)};
  if (!b.a) {
    PyErr_Clear();
    throw Error("point.number", std::string(what) + " must be an array of numbers");
  }
  const bool single = broadcast && b.a.ndim() == 2;
  if (b.a.ndim() != 3 && !single)
    throw Error(rule,
                std::string(what) + " must be an array of shape (m, k, n)" + (broadcast ? " or (k, n)" : ""));
  const auto d = b.a.ndim();
  b.m = single ? 1 : static_cast<std::size_t>(b.a.shape(0));
  b.rows = static_cast<std::size_t>(b.a.shape(d - 2));
  b.n = static_cast<std::size_t>(b.a.shape(d - 1));
  b.stride = single ? 0 : b.rows * b.n;
  if (b.n < 2 || b.n > 5)
    throw Error("point.dimension", std::string(what) + " has points of " + std::to_string(b.n) +
                                       " coordinates; nvis works in dimensions 2 to 5");
  const std::size_t count = b.m * b.rows * b.n, bad = first_not_finite(b.a.data(), count);
  if (bad < count)
    throw Error("number.range", std::string(what) + " case " + std::to_string(bad / (b.rows * b.n)) +
                                    " has a coordinate that is not a finite double");
  return b;
}

Batch read_lines(py::handle lines) {
  Batch l = read_batch(lines, "lines", "line.two_points", false);
  if (l.rows != 2) throw Error("line.two_points", "lines must have shape (m, 2, n)");
  for (std::size_t i = 0; i < l.m; ++i)
    check_distinct(l.a.data() + i * l.stride, l.a.data() + i * l.stride + l.n, l.n,
                   [i] { return "case " + std::to_string(i) + ": "; });
  return l;
}

void check_cases(const Batch& l, const Batch& other, const char* what) {
  if (other.n != l.n)
    throw Error("point.mixed_dimensions",
                std::string(what) + " and lines have points of different dimensions");
  if (other.stride != 0 && other.m != l.m)
    throw Error("batch.length", std::string(what) + " and lines have different numbers of cases");
}

py::array_t<std::int8_t> side_many_py(py::handle lines, py::handle flats, std::string_view kernel) {
  const query::Kernel k = read_kernel(kernel);
  const Batch l = read_lines(lines);
  const Batch f = read_batch(flats, "flats", "flat.count", true);
  check_cases(l, f, "flats");
  if (f.rows != l.n - 1)
    throw Error("flat.count", "a flat of the " + std::to_string(l.n) + "-space has n - 1 points");
  py::array_t<std::int8_t> out(static_cast<py::ssize_t>(l.m));
  std::int8_t* o = out.mutable_data();
  const double *lx = l.a.data(), *fx = f.a.data();
  py::gil_scoped_release release;
  query::with_kernel_and_dimension(k, l.n, [&]<class K, std::size_t n>() {
    for (std::size_t i = 0; i < l.m; ++i)
      o[i] = static_cast<std::int8_t>(side_at<K, n>(lx + i * l.stride, fx + i * f.stride));
    return 0;
  });
  return out;
}

template <std::size_t n>
Point<n> batch_point(const Batch& b, std::size_t i, std::size_t r) {
  const double* x = b.a.data() + i * b.stride + r * n;
  Point<n> p;
  for (std::size_t j = 0; j < n; ++j) p[j] = x[j];
  return p;
}

template <std::size_t n>
std::vector<Point<n>> case_points(const Batch& b, std::size_t i) {
  std::vector<Point<n>> v(b.rows);
  for (std::size_t r = 0; r < b.rows; ++r) v[r] = batch_point<n>(b, i, r);
  return v;
}

template <class K, std::size_t n>
std::int8_t stab_case(const Batch& l, std::size_t i, const Face<n>& face) {
  return static_cast<std::int8_t>(stabs<K, n>(batch_point<n>(l, i, 0), batch_point<n>(l, i, 1), face));
}

// The line's points are read in place and a shared face is used in place:
// copying the face (two vectors) and the line's points (one) for every case
// were heap allocations that cost more than stabs against a small face.
template <class K, std::size_t n>
void stabs_loop(const Batch& l, const Batch& f, std::int8_t* o) {
  std::optional<Face<n>> shared;
  if (f.stride == 0) shared = make_face<K, n>(case_points<n>(f, 0));
  for (std::size_t i = 0; i < l.m; ++i) {
    try {
      o[i] = shared ? stab_case<K, n>(l, i, *shared)
                    : stab_case<K, n>(l, i, make_face<K, n>(case_points<n>(f, i)));
    } catch (const Error& e) {
      throw Error(e.rule(), "case " + std::to_string(i) + ": " + e.what());
    }
  }
}

py::array_t<std::int8_t> stabs_many_py(py::handle lines, py::handle faces, std::string_view kernel) {
  const query::Kernel k = read_kernel(kernel);
  const Batch l = read_lines(lines);
  const Batch f = read_batch(faces, "faces", "face.array", true);
  check_cases(l, f, "faces");
  py::array_t<std::int8_t> out(static_cast<py::ssize_t>(l.m));
  std::int8_t* o = out.mutable_data();
  py::gil_scoped_release release;
  query::with_kernel_and_dimension(k, l.n, [&]<class K, std::size_t n>() {
    stabs_loop<K, n>(l, f, o);
    return 0;
  });
  return out;
}

// side and stabs are METH_FASTCALL functions parsing their own arguments:
// pybind11's keyword handling cost 1.6 us a call (docs/python.md), ten
// times the work of side itself.
struct Args {
  PyObject* first = nullptr;
  PyObject* second = nullptr;
  std::string_view kernel = "filtered";
};

bool bad_args(const char* message, const char* name) {
  PyErr_Format(PyExc_TypeError, message, name);
  return false;
}

bool set_arg(Args& a, std::size_t i, PyObject* v, const char* name) {
  if (i == 2) {
    Py_ssize_t size = 0;
    const char* s = PyUnicode_Check(v) ? PyUnicode_AsUTF8AndSize(v, &size) : nullptr;
    if (!s) throw Error("query.kernel", "kernel must be \"double\", \"filtered\" or \"exact\"");
    a.kernel = std::string_view(s, static_cast<std::size_t>(size));
    return true;
  }
  PyObject*& slot = i == 0 ? a.first : a.second;
  if (slot) return bad_args("%s() got multiple values for an argument", name);
  slot = v;
  return true;
}

using Names = const char* const[3];

bool parse(const char* name, const Names& names, PyObject* const* args, Py_ssize_t nargsf, PyObject* kwnames,
           Args& a) {
  const Py_ssize_t nargs = PyVectorcall_NARGS(nargsf);
  if (nargs > 3) return bad_args("%s() takes at most 3 arguments", name);
  for (Py_ssize_t i = 0; i < nargs; ++i)
    if (!set_arg(a, static_cast<std::size_t>(i), args[i], name)) return false;
  const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  for (Py_ssize_t k = 0; k < nkw; ++k) {
    PyObject* key = PyTuple_GET_ITEM(kwnames, k);
    std::size_t i = 0;
    while (i < 3 && PyUnicode_CompareWithASCIIString(key, names[i]) != 0) ++i;
    if (i == 3) return bad_args("%s() got an unexpected keyword argument", name);
    if (i == 2 && nargs > 2) return bad_args("%s() got multiple values for kernel", name);
    if (!set_arg(a, i, args[nargs + k], name)) return false;
  }
  if (!a.first || !a.second) return bad_args("%s() is missing a required argument", name);
  return true;
}

// Runs f with the call's arguments; C++ exceptions become Python ones.
template <class F>
PyObject* fast_call(const char* name, const Names& names, PyObject* const* args, Py_ssize_t nargsf,
                    PyObject* kwnames, F&& f) {
  try {
    Args a;
    if (!parse(name, names, args, nargsf, kwnames, a)) return nullptr;
    return f(a);
  } catch (const Error& e) {
    raise_error(e);
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    raise_error(Error("internal", std::string("internal error, please report it: ") + e.what()));
  }
  return nullptr;
}

constexpr Names side_names = {"line", "flat", "kernel"};
constexpr Names stabs_names = {"line", "face", "kernel"};

PyObject* side_fast(PyObject*, PyObject* const* args, Py_ssize_t nargsf, PyObject* kwnames) {
  return fast_call("side", side_names, args, nargsf, kwnames,
                   [](const Args& a) { return PyLong_FromLong(side_py(a.first, a.second, a.kernel)); });
}

PyObject* stabs_fast(PyObject*, PyObject* const* args, Py_ssize_t nargsf, PyObject* kwnames) {
  return fast_call("stabs", stabs_names, args, nargsf, kwnames,
                   [](const Args& a) { return PyUnicode_FromString(stabs_py(a.first, a.second, a.kernel)); });
}

template <auto f>
PyCFunction fastcall() {
  return reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(f));
}

PyMethodDef fast_methods[] = {
    {"side", fastcall<&side_fast>(), METH_FASTCALL | METH_KEYWORDS,
     "side(line, flat, kernel='filtered')\n--\n\nThe sign (-1, 0, 1) of det(P, Q, R1, ..., R(n-1)) in "
     "homogeneous "
     "form (protocol op `side`)."},
    {"stabs", fastcall<&stabs_fast>(), METH_FASTCALL | METH_KEYWORDS,
     "stabs(line, face, kernel='filtered')\n--\n\nWhere the line PQ meets the convex face: 'interior', "
     "'boundary', 'miss' or 'in_plane' (protocol op `stabs`)."},
    {nullptr, nullptr, 0, nullptr}};

}  // namespace

void bind_predicates(py::module_& m) {
  if (PyModule_AddFunctions(m.ptr(), fast_methods) != 0) throw py::error_already_set();
  m.def("side_many", &side_many_py, py::arg("lines"), py::arg("flats"), py::arg("kernel") = "filtered",
        "side for m cases at once: lines (m, 2, n), flats (m, n-1, n) or one flat (n-1, n); an int8 array "
        "(m,).");
  m.def(
      "stabs_many", &stabs_many_py, py::arg("lines"), py::arg("faces"), py::arg("kernel") = "filtered",
      "stabs for m cases: lines (m, 2, n), faces (m, k, n) or one face (k, n); an int8 array (m,) of indices "
      "into STABS_RESULTS.");
  py::tuple names(4);
  for (std::size_t i = 0; i < 4; ++i) names[i] = py::str(stab_names[i]);
  m.attr("STABS_RESULTS") = names;
}  // namespace

}  // namespace nvis::python
