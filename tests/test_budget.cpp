// nvis::Budget (kernels/include/nvis/kernels/budget.hpp): limits are
// validated, work is counted deterministically and a work limit is exact, a
// CPU-time limit stops the library's long loops promptly, scopes nest and
// end, and a computation within its limits gives the answer it gives
// without them.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/lattice.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/testing/error_rule.hpp"
#include "nvis/testing/walls.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using nvis_test::rule_of;

namespace {

double unit(std::uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) * 0x1p-53;
}

// k random points of x_5 = h: two 4-polytopes of 7 vertices have a minimal
// polytope whose hull alone takes minutes.
std::vector<Point<5>> face5(std::uint64_t& state, int k, double h) {
  std::vector<Point<5>> f;
  for (int i = 0; i < k; ++i) f.push_back({unit(state), unit(state), unit(state), unit(state), h});
  return f;
}

// The f-vectors of the minimal polytope of two squares of the 3-space, one
// turned: faces, a hull, a face lattice and their loops, a millisecond.
std::vector<std::vector<std::size_t>> small_job() {
  const auto A = make_face<Filtered, 3>({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  const auto B = make_face<Filtered, 3>({{1, -0.5, 1}, {2.5, 1, 1}, {1, 2.5, 1}, {-0.5, 1, 1}});
  std::vector<std::vector<std::size_t>> out;
  for (const auto& c : minimal_polytope<Filtered, 3>(A, B).polytopes()) out.push_back(f_vector(c));
  return out;
}

double thread_seconds() {
  return std::chrono::duration<double>(ThreadCpuClock::now().time_since_epoch()).count();
}

}  // namespace

TEST_CASE("budget limits are validated") {
  Budget b;
  CHECK(rule_of([&] { b.limit_cpu_seconds(0); }) == "limit.invalid");
  CHECK(rule_of([&] { b.limit_cpu_seconds(-1); }) == "limit.invalid");
  CHECK(rule_of([&] { b.limit_cpu_seconds(std::nan("")); }) == "limit.invalid");
  CHECK(rule_of([&] { b.limit_cpu_seconds(std::numeric_limits<double>::infinity()); }) == "limit.invalid");
  CHECK(rule_of([&] { b.limit_work(0); }) == "limit.invalid");
  CHECK_FALSE(b.cpu_seconds_limit());
  CHECK_FALSE(b.work_limit());
  b.limit_cpu_seconds(1e300).limit_work(5);
  CHECK(*b.cpu_seconds_limit() == Budget::max_seconds);
  CHECK(*b.work_limit() == 5);
}

TEST_CASE("a work limit allows exactly its units; charges outside any scope are free") {
  charge_budget(std::numeric_limits<std::uint64_t>::max());  // no scope: nothing to charge
  Budget b;
  b.limit_work(10);
  BudgetScope scope(b);
  for (int i = 0; i < 10; ++i) charge_budget();
  CHECK(b.work() == 10);
  CHECK(rule_of([] { charge_budget(); }) == "limit.exceeded");
}

TEST_CASE("scopes nest, and an inner budget cannot lift an outer limit") {
  Budget outer, inner;
  outer.limit_work(100);
  BudgetScope a(outer);
  {
    BudgetScope b(inner);
    charge_budget(60);
    CHECK(inner.work() == 60);
    CHECK(outer.work() == 60);
    CHECK(rule_of([] { charge_budget(60); }) == "limit.exceeded");
  }
  {
    Budget unlimited;
    BudgetScope c(unlimited);
  }
  CHECK(rule_of([] { charge_budget(1); }) == "limit.exceeded");  // the outer scope is current again
}

TEST_CASE("the library's work is counted deterministically, and a work limit is exact") {
  const auto expected = small_job();
  std::uint64_t work[2];
  for (auto& w : work) {
    Budget b;
    BudgetScope scope(b);
    CHECK(small_job() == expected);
    w = b.work();
  }
  CHECK(work[0] == work[1]);
  REQUIRE(work[0] > 100);
  Budget enough, short_by_one;
  enough.limit_work(work[0]);
  short_by_one.limit_work(work[0] - 1);
  {
    BudgetScope scope(enough);
    CHECK(small_job() == expected);
  }
  {
    BudgetScope scope(short_by_one);
    CHECK(rule_of([] { small_job(); }) == "limit.exceeded");
  }
  CHECK(small_job() == expected);  // no scope left behind
}

TEST_CASE("a CPU-time limit stops a long hull promptly") {
  std::uint64_t state = 1;
  const auto A = make_face<Filtered, 5>(face5(state, 7, 0)), B = make_face<Filtered, 5>(face5(state, 7, 1));
  const double limit = 0.1;
  Budget b;
  b.limit_cpu_seconds(limit);
  const double start = thread_seconds();
  {
    BudgetScope scope(b);
    CHECK(rule_of([&] {
            for (const auto& c : minimal_polytope<Filtered, 5>(A, B).polytopes()) f_vector(c);
          }) == "limit.exceeded");
  }
  const double spent = thread_seconds() - start;
  INFO("thread CPU time until limit.exceeded: " << spent << " s");
  CHECK(spent >= limit);
  CHECK(spent < 10 * limit);
}

TEST_CASE("a visibility query under a work limit stops, and within its limits answers as without") {
  // A staggered wall of 32 triangles hides B from A: `none` needs the whole
  // tree, which no pre-pass settles.
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  const auto wall = gen::staggered_wall(4, 0.11, 1);
  REQUIRE(visibility<Filtered, 3>(a, b, wall).visibility == Visibility::None);
  Budget counted;
  {
    BudgetScope scope(counted);
    CHECK(visibility<Filtered, 3>(a, b, wall).visibility == Visibility::None);
  }
  REQUIRE(counted.work() > 100);
  Budget enough, half;
  enough.limit_work(counted.work()).limit_cpu_seconds(1000);
  half.limit_work(counted.work() / 2);
  {
    BudgetScope scope(enough);
    CHECK(visibility<Filtered, 3>(a, b, wall).visibility == Visibility::None);
  }
  BudgetScope scope(half);
  CHECK(rule_of([&] { visibility<Filtered, 3>(a, b, wall); }) == "limit.exceeded");
}
