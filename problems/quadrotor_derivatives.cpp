#include "quadtune/problems/quadrotor_derivatives.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "quadtune/problems/quadrotor_derivative_kernels.h"

namespace quadtune {

namespace derivatives_detail {
#define QUADTUNE_EXTERN_KERNELS(N)                                                             \
  extern template bool residual_jacobian_n<N>(const QuadrotorTuningProblem&,                   \
                                              std::span<const double>, std::span<double>,      \
                                              std::span<double>, double&);                     \
  extern template double gradient_n<N>(const QuadrotorTuningProblem&, std::span<const double>, \
                                       std::span<double>)
QUADTUNE_EXTERN_KERNELS(3);
QUADTUNE_EXTERN_KERNELS(12);
QUADTUNE_EXTERN_KERNELS(18);
#undef QUADTUNE_EXTERN_KERNELS
}  // namespace derivatives_detail

namespace {

using derivatives_detail::gradient_n;
using derivatives_detail::residual_jacobian_n;

// Jets have a compile-time size: one instantiation per problem dimension.
template <class Visit>
auto with_dimension(std::size_t dimension, Visit&& visit) {
  switch (dimension) {
    case 3:
      return visit(std::integral_constant<int, 3>{});
    case 12:
      return visit(std::integral_constant<int, 12>{});
    case 18:
      return visit(std::integral_constant<int, 18>{});
  }
  throw std::invalid_argument("no automatic derivatives for a problem of dimension " +
                              std::to_string(dimension));
}

}  // namespace

bool quadrotor_residual_jacobian(const QuadrotorTuningProblem& problem, std::span<const double> x,
                                 std::span<double> residuals, std::span<double> jacobian,
                                 double& objective) {
  return with_dimension(problem.dimension(), [&](auto n) {
    return residual_jacobian_n<decltype(n)::value>(problem, x, residuals, jacobian, objective);
  });
}

double quadrotor_gradient(const QuadrotorTuningProblem& problem, std::span<const double> x,
                          std::span<double> gradient) {
  return with_dimension(problem.dimension(), [&](auto n) {
    return gradient_n<decltype(n)::value>(problem, x, gradient);
  });
}

}  // namespace quadtune
