#include "quadtune/optimizers/gram_accumulation.h"

// CMakeLists.txt compiles this file with GCC's SLP vectoriser, which the project otherwise turns
// off: it vectorises the unrolled loops below (8.8x the generic loop for n = 12, the same bits).

namespace quadtune {
namespace {

void generic(const double* jacobian, const double* r, std::size_t rows, std::size_t n, double* gram,
             double* cross) {
  for (std::size_t i = 0; i < rows; ++i) {
    const double* row = jacobian + i * n;
    const double ri = r[i];
    for (std::size_t j = 0; j < n; ++j) cross[j] += row[j] * ri;
    for (std::size_t j = 0; j < n; ++j) {
      const double rj = row[j];
      double* out = gram + j * n;
      for (std::size_t k = 0; k < n; ++k) out[k] += rj * row[k];
    }
  }
}

template <std::size_t N>
void fixed(const double* jacobian, const double* r, std::size_t rows, double* gram, double* cross) {
  double g[N][N], c[N];
  for (std::size_t j = 0; j < N; ++j) {
    c[j] = cross[j];
    for (std::size_t k = j; k < N; ++k) g[j][k] = gram[j * N + k];
  }
  for (std::size_t i = 0; i < rows; ++i) {
    const double* row = jacobian + i * N;
    const double ri = r[i];
#pragma GCC unroll 32
    for (std::size_t j = 0; j < N; ++j) c[j] += row[j] * ri;
#pragma GCC unroll 32
    for (std::size_t j = 0; j < N; ++j) {
      const double rj = row[j];
#pragma GCC unroll 32
      for (std::size_t k = j; k < N; ++k) g[j][k] += rj * row[k];
    }
  }
  for (std::size_t j = 0; j < N; ++j) {
    cross[j] = c[j];
    for (std::size_t k = j; k < N; ++k) gram[j * N + k] = gram[k * N + j] = g[j][k];
  }
}

}  // namespace

void accumulate_normal_equations(const double* jacobian, const double* r, std::size_t rows,
                                 std::size_t n, double* gram, double* cross) {
  switch (n) {
    case 3:
      return fixed<3>(jacobian, r, rows, gram, cross);
    case 12:
      return fixed<12>(jacobian, r, rows, gram, cross);
    case 18:
      return fixed<18>(jacobian, r, rows, gram, cross);
    default:
      return generic(jacobian, r, rows, n, gram, cross);
  }
}

}  // namespace quadtune
