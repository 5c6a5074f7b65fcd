// The automatic-derivative kernels on Jet<double, 12>: see quadrotor_derivative_kernels.h.
#include "quadtune/problems/quadrotor_derivative_kernels.h"

namespace quadtune {
QUADTUNE_DERIVATIVE_KERNELS(12);
}  // namespace quadtune
