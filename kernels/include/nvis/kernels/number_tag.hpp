#pragma once
// A predicate or construction is written once as a generic callable
// `f(As<T>{})` that evaluates a polynomial in the input doubles with the
// number type T; each kernel chooses which T to run it with (CGAL's
// Filtered_predicate pattern).

namespace nvis {

template <class T>
struct As {
  using type = T;
};

}  // namespace nvis
