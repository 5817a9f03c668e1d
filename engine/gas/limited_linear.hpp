#pragma once
// Private to the gas solver: the limited linear face value of the momentum
// equations' convection (GasConvection::limited_linear, gas_solver.hpp).
//
// At a face with upstream node U, downstream node D and the node UU
// upstream of U, the linear (central) value (u_U + u_D) / 2 is limited by
// van Leer's harmonic limiter (van Leer 1974; Sweby 1984's psi(r) =
// (r + |r|) / (1 + |r|), r = (u_U - u_UU) / (u_D - u_U)):
//
//   u_face = u_U + psi(r) (u_D - u_U) / 2 = u_U + a b / (a + b)
//            where a = u_U - u_UU and b = u_D - u_U have one sign,
//   u_face = u_U (upwind) where they differ or one is 0 (an extremum).
//
// psi(1) = 1 (the central value on a straight line: second order where the
// field is smooth), psi <= 2r and psi <= 2 (inside Sweby's TVD region: the
// face value lies between u_U and u_D, and between u_U and 2 u_U - u_UU, so
// no new extremum appears).

namespace pneumap::gas_detail {

// u_face - u_U.
inline double limited_linear_correction(double far_upwind, double upwind, double downwind) {
  const double a = upwind - far_upwind, b = downwind - upwind;
  return a * b > 0 ? a * b / (a + b) : 0.0;
}

// The deferred (limited) part of the convection on an ni x nj array of
// nodes x (index i + ni j): for every face between two neighbours, F its
// mass flux from the lower to the higher index (flux_x(i, j) between
// (i, j) and (i + 1, j), flux_y(i, j) between (i, j) and (i, j + 1)), the
// face carries F (u_face - u_U) more than upwind; out[k] receives the net
// inflow of that into node k's control volume (the source the upwind
// matrix lacks). Faces whose far-upwind node lies beyond the array carry
// upwind alone.
template <class FluxX, class FluxY>
void limited_linear_sources(const double* x, int ni, int nj, FluxX flux_x, FluxY flux_y, double* out) {
  for (int k = 0; k < ni * nj; ++k) out[k] = 0.0;
  for (int j = 0; j < nj; ++j) {
    const double* r = x + ni * j;
    double* o = out + ni * j;
    for (int i = 0; i + 1 < ni; ++i) {
      const double F = flux_x(i, j);
      double extra = 0;
      if (F > 0 && i > 0) extra = F * limited_linear_correction(r[i - 1], r[i], r[i + 1]);
      else if (F < 0 && i + 2 < ni) extra = F * limited_linear_correction(r[i + 2], r[i + 1], r[i]);
      o[i] -= extra;
      o[i + 1] += extra;
    }
  }
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const int k = i + ni * j;
      const double F = flux_y(i, j);
      double extra = 0;
      if (F > 0 && j > 0) extra = F * limited_linear_correction(x[k - ni], x[k], x[k + ni]);
      else if (F < 0 && j + 2 < nj) extra = F * limited_linear_correction(x[k + 2 * ni], x[k + ni], x[k]);
      out[k] -= extra;
      out[k + ni] += extra;
    }
}

}  // namespace pneumap::gas_detail
