#pragma once
// A seeded loop whose case count comes from the environment
// (NVIS_CHECK_CASES, NVIS_TEST_ITERATIONS, NVIS_VIS_SAMPLES) proves nothing
// when it runs no case, or skips every case it draws: such a run fails
// instead of passing.
#include <catch2/catch.hpp>
#include <cstddef>

namespace nvis_test {

inline void require_ran(std::size_t ran, const char* what) {
  INFO(what << ": no case was checked (a case count of 0, or every draw skipped)");
  REQUIRE(ran > 0);
}

}  // namespace nvis_test
