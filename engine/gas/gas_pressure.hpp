#pragma once
// Private to the gas solver: the pressure-correction equation of SIMPLE
// (Patankar 1980, 6.7-2) on the nx x ny cells, cell index c = i + nx j,
//
//   aP p'_P = aE p'_E + aW p'_W + aN p'_N + aS p'_S + b,
//   aP = sum of the couplings + a_fixed,
//
// symmetric positive definite once a face holds p' = 0 beyond it (the pipe
// outlet) or one cell is pinned (the closed cavity).
//
// Solved exactly by the line method made direct: the block-tridiagonal
// Thomas algorithm along x, a block being one column of ny cells (the
// short way across the pipe), run from both ends towards the middle
// column (two independent chains, which a core overlaps). Factorising
// keeps each column's Schur complement inverse G_i (ny x ny); a solve is
// then two matrix-vector products per column. bench/gas_step.cpp measures it against Eigen's
// SimplicialLDLT and ConjugateGradient and against ADI line-by-line
// iteration on the 250 x 10 pipe. There (2-core AMD EPYC, one core),
// 2026-12-13, the one-ended sweep: factorise 51 us, solve 8.8 us;
// SimplicialLDLT 144 us and 35 us; CG with incomplete Cholesky 175
// iterations, 5-6 ms a solve; ADI stalls (residual 3e-3 of the source
// after 200 sweeps, 11 ms). 2026-12-17, a slower day, this two-ended one:
// 83 us and 13.5 us, against SimplicialLDLT's 247 us and 50 us; that
// evening the block product with its k loop outside the lanes, 12.8 us a
// solve against 15.7 a minute before. Even with the chains' dependencies
// cut (a timing experiment, wrong results) it took 13 us: the solve is
// bound by throughput (it reads the inverses, 2 x 240 kB here, once each
// way), not by the chains' latency. Cost
// grows as nx ny^3 to factorise and nx ny^2 to solve: meant for grids
// whose columns are short (the cavity's 64 x 64 is still quick).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pneumap::gas_detail {

// Zeroed doubles starting on a 64-byte boundary, so that whole vector
// registers load and store in one piece (std::vector's 16-byte alignment
// lets generic AVX2 tuning split them, and the split stores then stall the
// loads that follow).
class AlignedDoubles {
 public:
  void assign(std::size_t n) { raw_.assign(n + 8, 0.0); }
  double* data() { return raw_.data() + offset(); }
  const double* data() const { return raw_.data() + offset(); }
  double& operator[](std::size_t k) { return data()[k]; }
  double operator[](std::size_t k) const { return data()[k]; }

 private:
  std::size_t offset() const {
    return (64 - reinterpret_cast<std::uintptr_t>(raw_.data()) % 64) % 64 / sizeof(double);
  }
  std::vector<double> raw_;
};

class PressureCorrection {
 public:
  PressureCorrection(int nx, int ny);

  // Coupling of cell c with its east neighbour (0 on the last column) and
  // with its north neighbour (0 on the last row), and the diagonal from
  // faces beyond which p' = 0. Written by the gas solver, then factorize().
  std::vector<double> a_east, a_north, a_fixed;
  int pinned = -1;  // a cell held at p' = 0, or -1

  void factorize();
  bool ok() const { return ok_; }
  // x = A^-1 b. Both in cell order, index i + nx j, as the gas solver's
  // fields (the blocks gather each column's cells as they go); b and x
  // may not alias.
  void solve(const std::vector<double>& b, std::vector<double>& x);
  // With n > 1 the two chains of the factorisation and the solve (from the
  // west and from the east) run on two threads; the same arithmetic.
  void set_threads(int n) { threads_ = n; }

 private:
  double coupling_east(int c) const;
  double coupling_north(int c) const;
  void column_block(int i, double* diag, double* north);
  template <int LANES> void factorize_with();
  template <int LANES> void solve_with(const std::vector<double>& b, std::vector<double>& x);

  int nx_, ny_;
  int ld_;                        // ny rounded up to whole vector registers (ld_lanes of them)
  AlignedDoubles east_;      // E_i: a_east with the pinned cell cut out, ld per column
  AlignedDoubles inverse_;   // G_i: ny rows of ld, block i at i ny ld
  AlignedDoubles forward_;   // y_i of the forward sweep, ld per column
  AlignedDoubles units_;     // e_k, ny rows of ld
  AlignedDoubles column_;    // ld
  std::vector<double> diag_, north_;  // ny: the column's tridiagonal block
  AlignedDoubles carry_;              // ld
  AlignedDoubles gathered_;           // the source in column order, ld per column
  bool ok_ = false;
  int threads_ = 1;
};

}  // namespace pneumap::gas_detail
