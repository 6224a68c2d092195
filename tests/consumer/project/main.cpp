// Stabbing a triangle of the 3-space with the certified Filtered kernel,
// and an invalid face rejected with the rule it broke.
#include <iostream>

#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"

int main() {
  using K = nvis::Filtered;
  const auto triangle = nvis::make_face<K, 3>({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}});
  std::cout << to_string(nvis::stabs<K, 3>({0.5, 0.5, -1}, {0.5, 0.5, 1}, triangle)) << ' '
            << to_string(nvis::stabs<K, 3>({1, 0, -1}, {1, 0, 1}, triangle)) << ' '
            << to_string(nvis::stabs<K, 3>({3, 3, -1}, {3, 3, 1}, triangle)) << ' '
            << to_string(nvis::stabs<K, 3>({-1, 0, 0}, {5, 1, 0}, triangle)) << ' ';
  try {
    nvis::make_face<K, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}});
  } catch (const nvis::Error& e) {
    std::cout << e.rule() << '\n';
  }
  return 0;
}
