// The Hertz-Mindlin law's contact kernels (kernels_impl.hpp), for both of
// its dashpots.
#include "engine/contact/kernels_impl.hpp"

namespace pneumap {
template PairKernel pair_kernel_of<HertzMindlin<true>>(unsigned);
template WallKernel wall_kernel_of<HertzMindlin<true>>(unsigned);
template PairKernel pair_kernel_of<HertzMindlin<false>>(unsigned);
template WallKernel wall_kernel_of<HertzMindlin<false>>(unsigned);
}  // namespace pneumap
