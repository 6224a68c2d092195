// Bit growth of exact vertices along chains of splits:
// for n = 2..5, chains of up to NVIS_BIT_LENGTH (default 60) random splits
// that really cut (stability/polytope_inputs.hpp), NVIS_BIT_CHAINS chains
// per n (default 4), replayed with the Exact kernel; the chain keeps its
// polytopes under NVIS_MAX_VERTICES vertices, strictly (polytope_inputs.hpp:
// it ends when no split keeps under the cap). After every split it
// records the largest and mean bit length of the vertices' coordinates and
// the a-priori bound: a vertex of a cone of R^D lies on D-1 independent
// facet hyperplanes, each an input (a facet of the minimal polytope or a
// split hyperplane) of at most b bits, so its primitive vector divides their
// generalized cross product, whose coordinates are (D-1)-minors: by
// Hadamard at most (D-1)(b + log2(D-1)/2) bits.
//
// CSV on stdout (or to the file given as the first argument):
//   n,chain,step,vertices,max_bits,mean_bits,input_bits,bound_bits
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "stability/polytope_inputs.hpp"

namespace {

using namespace nvis;

template <std::size_t D>
std::size_t max_bits(const std::vector<ExactVector<D>>& vs) {
  std::size_t b = 0;
  for (const auto& v : vs) b = std::max(b, bit_length<D>(v));
  return b;
}

template <std::size_t D>
double mean_bits(const std::vector<ExactVector<D>>& vs) {
  double s = 0;
  for (const auto& v : vs) s += static_cast<double>(bit_length<D>(v));
  return vs.empty() ? 0 : s / static_cast<double>(vs.size());
}

double hadamard_bits(std::size_t d, std::size_t b) {
  const double m = static_cast<double>(d - 1);
  return m * (static_cast<double>(b) + std::log2(m) / 2);
}

template <std::size_t n>
void one_chain(std::ostream& out, std::size_t chain, std::size_t length) {
  constexpr std::size_t D = line_space_dim<n>;
  // Two random 4-simplices span about 16,000 facets; n = 5 uses the
  // standard ones (the split flats' random doubles still bring full bits).
  const auto shape = n == 5 ? bench::Shape::Standard : bench::Shape::Random;
  const auto faces = bench::face_pair<n>(shape, 1000 * n + chain);
  // Through random interior points both parts of a 2-neighborly polytope
  // pass the cap after two splits in n = 4, 5, so there the flats pass a
  // quarter of the way from a vertex to an interior point, cutting off small
  // parts that a chain can follow.
  const double toward_vertex = n >= 4 ? 0.25 : 0;
  const auto spec = bench::make_chain<n>(bench::minimal_cone<Filtered, n>(faces), length, 7000 * n + chain,
                                         toward_vertex, 0, true);
  std::optional<LineCone<Exact, n>> cur = bench::minimal_cone<Exact, n>(faces);
  std::size_t input = max_bits<D>(cur->facets());
  for (std::size_t step = 0; step < spec.size() && cur; ++step) {
    const auto h = flat_vec<Exact, n>(spec[step].flat, 1);
    input = std::max(input, bit_length<D>(h));
    cur = bench::follow(split(*cur, h), spec[step].side);
    if (!cur) break;
    out << n << "," << chain << "," << step + 1 << "," << cur->num_vertices() << ","
        << max_bits<D>(cur->vertices()) << "," << mean_bits<D>(cur->vertices()) << "," << input << ","
        << hadamard_bits(D, input) << "\n";
    out.flush();
  }
}

template <std::size_t n>
void dimension(std::ostream& out) {
  const std::size_t chains = gen::env_u64("NVIS_BIT_CHAINS", 4), length = gen::env_u64("NVIS_BIT_LENGTH", 60);
  for (std::size_t c = 0; c < chains; ++c) one_chain<n>(out, c, length);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvis-bit-growth: bit length of exact vertices along chains of splits"};
  std::string csv;
  app.add_option("csv", csv, "CSV file to write (default: standard output)");
  CLI11_PARSE(app, argc, argv);
  std::ofstream file;
  if (!csv.empty()) {
    file.open(csv);
    if (!file) {
      std::fprintf(stderr, "nvis-bit-growth: cannot write %s\n", csv.c_str());
      return 1;
    }
  }
  std::ostream& out = csv.empty() ? std::cout : static_cast<std::ostream&>(file);
  out << "n,chain,step,vertices,max_bits,mean_bits,input_bits,bound_bits\n";
  const std::size_t max_n = gen::env_u64("NVIS_MAX_N", 5);
  dimension<2>(out);
  dimension<3>(out);
  if (max_n >= 4) dimension<4>(out);
  if (max_n >= 5) dimension<5>(out);
  return 0;
}
