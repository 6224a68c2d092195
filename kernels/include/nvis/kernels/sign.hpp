#pragma once
// The result type of every predicate: the sign of a real number.

namespace nvis {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

constexpr int to_int(Sign s) { return static_cast<int>(s); }

constexpr Sign operator-(Sign s) { return static_cast<Sign>(-to_int(s)); }

constexpr Sign operator*(Sign a, Sign b) { return static_cast<Sign>(to_int(a) * to_int(b)); }

template <class T>
constexpr Sign sign_of(const T& x) {
  return x > 0 ? Sign::Positive : (x < 0 ? Sign::Negative : Sign::Zero);
}

}  // namespace nvis
