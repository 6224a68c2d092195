#pragma once
// Reading Python arguments without JSON: points from lists, tuples or NumPy
// arrays, each coordinate the double nearest to the Python number (as the
// protocol reads a JSON number), with the protocol's rule names on failure.
#include <pybind11/pybind11.h>

#include <boost/container/small_vector.hpp>
#include <cstddef>
#include <string>
#include <string_view>

#include "nvis/geometry/point.hpp"
#include "nvis/kernels/error.hpp"
#include "query/answer.hpp"

namespace nvis::python {

// k points of the n-space, row-major. Small inline storage: side's six
// points never touch the heap.
struct PointRows {
  boost::container::small_vector<double, 25> xs;
  std::size_t rows = 0;
  std::size_t n = 0;

  template <std::size_t N>
  Point<N> point(std::size_t i) const {
    Point<N> p;
    for (std::size_t j = 0; j < N; ++j) p[j] = xs[i * N + j];
    return p;
  }
};

// What a caller expects of a list of points: `rule` is broken when it is
// not a list (or has not `count` points, when count > 0); `n` = 0 takes the
// dimension from the first point, which must be 2..5.
struct RowsSpec {
  const char* what;
  const char* rule;
  std::size_t count = 0;
  std::size_t n = 0;
};

PointRows read_rows(pybind11::handle obj, const RowsSpec& spec);

// Where a coordinate is, for the error message (built only on failure).
struct Where {
  const char* what;
  std::size_t point = 0;
  std::size_t coord = 0;
  std::string name() const;
};

double read_coordinate(PyObject* x, const Where& where);

query::Kernel read_kernel(std::string_view name);

// Turns nvis::Error (and nothing else) into nvis.Error with its rule.
void register_error(pybind11::module_& m);

// Sets nvis.Error for e as the current Python exception.
void raise_error(const Error& e);

void bind_predicates(pybind11::module_& m);
void bind_ops(pybind11::module_& m);

}  // namespace nvis::python
