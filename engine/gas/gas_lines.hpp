#pragma once
// Private to the gas solver: a 5-point system on a structured array and its
// line-by-line TDMA sweeps (Patankar 1980, 4.3-2 and 4.4-1),
//
//   aP x_P = aE x_E + aW x_W + aN x_N + aS x_S + b
//
// on an ni x nj array, index i + ni j. Coefficients towards neighbours
// outside the array are zero; a fixed value is a row aP = 1, b = value.
//
// Each sweep solves every line of one direction exactly, with the
// neighbouring lines as they stood before the sweep (Jacobi between lines):
// the lines are then independent, so the TDMA recurrences of all lines run
// side by side instead of one latency-bound chain after another. In the
// pipe the strong coupling is along x (upwind convection at 10 m/s against
// a diffusion six orders smaller), which the row sweep takes exactly.

#include <vector>

namespace pneumap::gas_detail {

struct FivePointSystem {
  int ni = 0, nj = 0;
  std::vector<double> aP, aE, aW, aN, aS, b;

  void resize(int ni_, int nj_) {
    ni = ni_;
    nj = nj_;
    const std::size_t n = static_cast<std::size_t>(ni) * nj;
    for (auto* a : {&aP, &aE, &aW, &aN, &aS, &b, &P_, &Q_}) a->assign(n, 0.0);
  }

  // Every row j solved along i; N/S neighbours from before the sweep
  // (cross_in_b: b holds their terms already).
  void sweep_rows(double* x, bool cross_in_b = false) {
    double* P = P_.data();
    double* Q = Q_.data();
    for (int i = 0; i < ni; ++i) {
      for (int j = 0; j < nj; ++j) {  // independent rows: their chains interleave
        const int k = i + ni * j;
        double rhs = b[k];
        if (!cross_in_b && j > 0) rhs += aS[k] * x[k - ni];
        if (!cross_in_b && j + 1 < nj) rhs += aN[k] * x[k + ni];
        const double wP = i > 0 ? P[k - 1] : 0.0;
        const double wQ = i > 0 ? Q[k - 1] : 0.0;
        const double denom = 1.0 / (aP[k] - aW[k] * wP);
        P[k] = aE[k] * denom;
        Q[k] = (rhs + aW[k] * wQ) * denom;
      }
    }
    for (int j = 0; j < nj; ++j) x[ni - 1 + ni * j] = Q[ni - 1 + ni * j];
    for (int i = ni - 2; i >= 0; --i)
      for (int j = 0; j < nj; ++j) {
        const int k = i + ni * j;
        x[k] = P[k] * x[k + 1] + Q[k];
      }
  }

  // Every column i solved along j; E/W neighbours from before the sweep.
  void sweep_columns(double* x) {
    double* P = P_.data();
    double* Q = Q_.data();
    for (int j = 0; j < nj; ++j) {
      const int row = ni * j;
      for (int i = 0; i < ni; ++i) {  // independent columns: vectorised
        const int k = row + i;
        double rhs = b[k];
        if (i > 0) rhs += aW[k] * x[k - 1];
        if (i + 1 < ni) rhs += aE[k] * x[k + 1];
        const double sP = j > 0 ? P[k - ni] : 0.0;
        const double sQ = j > 0 ? Q[k - ni] : 0.0;
        const double denom = 1.0 / (aP[k] - aS[k] * sP);
        P[k] = aN[k] * denom;
        Q[k] = (rhs + aS[k] * sQ) * denom;
      }
    }
    for (int i = 0; i < ni; ++i) x[i + ni * (nj - 1)] = Q[i + ni * (nj - 1)];
    for (int j = nj - 2; j >= 0; --j)
      for (int i = 0; i < ni; ++i) {
        const int k = i + ni * j;
        x[k] = P[k] * x[k + ni] + Q[k];
      }
  }

 private:
  std::vector<double> P_, Q_;  // the TDMA recurrences of every line
};

}  // namespace pneumap::gas_detail
