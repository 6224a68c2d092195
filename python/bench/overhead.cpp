// The C++ side of the per-call overhead table of docs/python.md: the same
// inputs as python/bench/overhead.py (which writes them to a JSON file and
// runs this program on it), timed as C++ loops. Prints one JSON object of
// medians over repeated runs, in nanoseconds per call.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/stabs.hpp"
#include "nvis/instances.hpp"
#include "nvis/visibility/visibility.hpp"
#include "query/op.hpp"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

template <class F>
double median_ns(int runs, std::size_t calls, F&& f) {
  std::vector<double> per_call;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    f();
    per_call.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / double(calls));
  }
  std::nth_element(per_call.begin(), per_call.begin() + runs / 2, per_call.end());
  return per_call[runs / 2];
}

nvis::HPoint<3> hpoint(const json& p) {
  return nvis::homogeneous<3>(p.get<nvis::Point<3>>());
}

// The loops take their inputs prebuilt (homogeneous points, faces), so they
// time the predicate alone: the Python batches also read and check arrays.
// answer(i) is case i's answer; the timed loop sums them (so they are
// computed), and one more pass lists them for overhead.py to compare with
// its own (same inputs, same kernel).
template <class F>
json time_cases(std::size_t m, int runs, int repeat, F&& answer) {
  long sum = 0;
  const double ns = median_ns(runs, m * repeat, [&] {
    for (int k = 0; k < repeat; ++k)
      for (std::size_t i = 0; i < m; ++i) sum += answer(i);
  });
  std::vector<int> answers(m);
  for (std::size_t i = 0; i < m; ++i) answers[i] = answer(i);
  std::cerr << "checksum " << sum << "\n";
  return {{"ns", ns}, {"answers", answers}};
}

json time_side(const json& cases, int runs, int repeat) {
  std::vector<std::array<nvis::HPoint<3>, 2>> lines;
  std::vector<nvis::Flat<3>> flats;
  for (const auto& c : cases) {
    lines.push_back({hpoint(c["line"][0]), hpoint(c["line"][1])});
    flats.push_back({{hpoint(c["flat"][0]), hpoint(c["flat"][1])}});
  }
  return time_cases(lines.size(), runs, repeat, [&](std::size_t i) {
    return nvis::to_int(nvis::side<nvis::Filtered, 3>(lines[i][0], lines[i][1], flats[i]));
  });
}

std::vector<nvis::Point<3>> points(const json& face) {
  return face.get<std::vector<nvis::Point<3>>>();
}

using Lines = std::vector<std::array<nvis::Point<3>, 2>>;

// stabs of every line against one face, built once.
json time_stabs_shared(const json& lines, const json& face, int runs, int repeat) {
  const auto ls = lines.get<Lines>();
  const auto f = nvis::make_face<nvis::Filtered, 3>(points(face));
  return time_cases(ls.size(), runs, repeat, [&](std::size_t i) {
    return static_cast<int>(nvis::stabs<nvis::Filtered, 3>(ls[i][0], ls[i][1], f));
  });
}

// stabs of line i against face i: each face is built in the loop, as a
// caller holding points must.
json time_stabs_each(const json& lines, const json& faces, int runs, int repeat) {
  const auto ls = lines.get<Lines>();
  std::vector<std::vector<nvis::Point<3>>> fs;
  for (const auto& f : faces) fs.push_back(points(f));
  if (fs.size() != ls.size()) throw std::runtime_error("stabs: as many faces as lines expected");
  return time_cases(ls.size(), runs, repeat, [&](std::size_t i) {
    return static_cast<int>(
        nvis::stabs<nvis::Filtered, 3>(ls[i][0], ls[i][1], nvis::make_face<nvis::Filtered, 3>(fs[i])));
  });
}

json time_visible(const json& scene, int runs) {
  const auto a = points(scene["a"]), b = points(scene["b"]);
  std::vector<std::vector<nvis::Point<3>>> occ;
  for (const auto& o : scene["occluders"]) occ.push_back(points(o));
  const double direct = median_ns(runs, 1, [&] { (void)nvis::visibility<nvis::Filtered, 3>(a, b, occ); });
  const json body = {{"a", scene["a"]}, {"b", scene["b"]}, {"occluders", scene["occluders"]}};
  const double via_op = median_ns(runs, 1, [&] {
    (void)nvis::query::answer_visible(nvis::query::Query{body, nvis::query::Kernel::Filtered});
  });
  return {{"visible_ns", direct}, {"visible_op_ns", via_op}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: nvis_py_overhead INPUTS.json   (written by python/bench/overhead.py)\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  const json inputs = json::parse(in);
  const int runs = inputs["runs"];
  json out = time_visible(inputs["visible"], runs);
  const int repeat = inputs["repeat"];
  out["side"] = time_side(inputs["side"], runs, repeat);
  const json& st = inputs["stabs"];
  out["stabs_shared"] = time_stabs_shared(st["lines"], st["face"], runs, repeat);
  out["stabs_each"] = time_stabs_each(st["lines"], st["faces"], runs, repeat);
  std::cout << out.dump() << "\n";
}
