// The linear spring-dashpot law's contact kernels (kernels_impl.hpp).
#include "engine/contact/kernels_impl.hpp"

namespace pneumap {
template PairKernel pair_kernel_of<LinearSpringDashpot>(unsigned);
template WallKernel wall_kernel_of<LinearSpringDashpot>(unsigned);
}  // namespace pneumap
