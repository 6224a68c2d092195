// Once (once.hpp) replaced std::call_once in LazyExact: a Filtered vertex is
// read from several threads at once (the renderer's tiles share one
// structure), so its exact value and its re-derived enclosure must be made
// exactly once, seen whole by every reader, and remade after a throw.
#include <atomic>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/kernels/once.hpp"

using namespace nvis;

namespace {

constexpr int threads = 8;

// Calls f(t) on `threads` threads released together.
template <class F>
void race(F f) {
  std::atomic<bool> go{false};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      while (!go.load()) std::this_thread::yield();
      f(t);
    });
  go = true;
  for (auto& th : pool) th.join();
}

template <class K, std::size_t D>
typename K::template Vec<D> vec(std::array<double, D> x) {
  return K::template make_vec<D>([x](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = T(x[i]);
    return out;
  });
}

}  // namespace

TEST_CASE("Once runs its step once when threads race for it") {
  for (int round = 0; round < 50; ++round) {
    Once once;
    std::atomic<int> runs{0}, seen_done{0};
    race([&](int) {
      once.run([&] { runs.fetch_add(1); });
      seen_done.fetch_add(once.done() ? 1 : 0);
    });
    REQUIRE(runs == 1);
    REQUIRE(seen_done == threads);
  }
}

TEST_CASE("Once runs its step again after the step threw") {
  Once once;
  int runs = 0;
  REQUIRE_THROWS_AS(once.run([&] {
    ++runs;
    throw std::runtime_error("first try fails");
  }),
                    std::runtime_error);
  REQUIRE_FALSE(once.done());
  once.run([&] { ++runs; });
  REQUIRE(once.done());
  once.run([&] { ++runs; });
  REQUIRE(runs == 2);
  REQUIRE(Once(true).done());
}

TEST_CASE("a Filtered chain read from racing threads gives every thread Exact's value") {
  // combine three deep: each exact value needs its parents' first.
  const std::array<double, 3> h{1, -2, 3}, g{-1, 1, 1}, a{3, 1, 1}, b{-1, 2, 1}, c{1, 1, -4};
  const auto e = [](std::array<double, 3> x) { return vec<Exact>(x); };
  const auto f = [](std::array<double, 3> x) { return vec<Filtered>(x); };
  const auto want =
      Exact::combine<3>(e(h), Exact::combine<3>(e(g), Exact::combine<3>(e(h), e(a), e(b)), e(c)), e(a));
  for (int round = 0; round < 20; ++round) {
    const auto fh = f(h), fa = f(a);
    const auto z =
        Filtered::combine<3>(fh, Filtered::combine<3>(f(g), Filtered::combine<3>(fh, fa, f(b)), f(c)), fa);
    std::vector<ExactVector<3>> got(threads);
    race([&](int t) { got[static_cast<std::size_t>(t)] = z.exact(); });
    for (const auto& x : got) REQUIRE(x == want);
    REQUIRE(z.ex->evaluated());
  }
}
