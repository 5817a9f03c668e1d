#pragma once
// Loops over independent items on `threads` OpenMP threads (sim --threads),
// cut into blocks of kBlock items that the threads take as they come free
// (so that a core that runs slower, as a shared one may, takes fewer).
// The body is a plain loop over one block, [lo, hi): the loop the
// compiler vectorises, the same code on one thread or many. With one
// thread no parallel region is entered: entering one costs about 0.6 us
// even when it runs serialized (GCC 12's libgomp on the 2-core machine),
// a few per cent of a 1000-particle bed's step.

#include <algorithm>

namespace pneumap {

constexpr long kBlock = 1024;

// body(lo, hi) over [0, n) in blocks.
template <class Body>
inline void parallel_blocks(int threads, long n, Body&& body) {
  if (threads <= 1) {
    body(0L, n);
    return;
  }
  const long blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (long b = 0; b < blocks; ++b) body(b * kBlock, std::min(n, (b + 1) * kBlock));
}

// The largest of body(lo, hi) over the blocks (a max is the same in any
// order), or `none` for n = 0.
template <class Body>
inline double parallel_blocks_max(int threads, long n, double none, Body&& body) {
  if (threads <= 1) return n > 0 ? std::max(none, body(0L, n)) : none;
  const long blocks = (n + kBlock - 1) / kBlock;
  double worst = none;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(max : worst)
  for (long b = 0; b < blocks; ++b) worst = std::max(worst, body(b * kBlock, std::min(n, (b + 1) * kBlock)));
  return worst;
}

// a() and b(), two independent tasks (their own outputs and scratch), on
// two threads when there are.
template <class A, class B>
inline void parallel_pair(int threads, A&& a, B&& b) {
  if (threads <= 1) {
    a();
    b();
    return;
  }
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    a();
#pragma omp section
    b();
  }
}

}  // namespace pneumap
