#include "engine/contact/kernels.hpp"

namespace pneumap {
namespace {

unsigned bits(const ContactTerms& t, bool ends) {
  return (t.tangential ? 1u : 0u) | (t.tangential && t.cohesion ? 2u : 0u) | (t.rolling ? 4u : 0u) |
         (ends ? 8u : 0u) | (t.onset ? 16u : 0u) |
         (t.central_dashpot ? 32u : 0u);
}

}  // namespace

PairKernel select_pair_kernel(const ContactModel& law, const ContactTerms& terms, bool periodic) {
  return std::visit([&](const auto& l) { return pair_kernel_of<std::decay_t<decltype(l)>>(bits(terms, periodic)); },
                    law);
}

WallKernel select_wall_kernel(const ContactModel& law, const ContactTerms& terms, bool end_walls) {
  return std::visit(
      [&](const auto& l) {
        return wall_kernel_of<std::decay_t<decltype(l)>>(bits(terms, end_walls) | (terms.rough_walls ? 64u : 0u));
      },
      law);
}

}  // namespace pneumap
