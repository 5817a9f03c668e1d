#include "engine/gas/gas_pressure.hpp"

#include <algorithm>
#include <cstring>
#include <memory>

namespace pneumap::gas_detail {

namespace {

// One vector register of doubles (8 with AVX-512, 4 with AVX, else 2). A
// block row is ld doubles (ny rounded up to whole registers, rows padded
// with zeros), so the kernels below are whole-register arithmetic
// whatever ny is.
#if defined(__AVX512F__)
constexpr int kWidth = 8;
#elif defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
typedef double Lane __attribute__((vector_size(kWidth * sizeof(double))));
// Every row starts on a register boundary (AlignedDoubles starts on 64
// bytes, ld is whole registers), so every register's worth is aligned.
inline Lane load(const double* p) {
  Lane v;
  std::memcpy(&v, std::assume_aligned<sizeof(Lane)>(p), sizeof v);
  return v;
}
inline void store(double* p, Lane v) { std::memcpy(std::assume_aligned<sizeof(Lane)>(p), &v, sizeof v); }

// The kernels, for LANES = ld/kWidth registers known at compile time (0:
// the runtime ld). l runs over the registers of a row.
template <int LANES>
struct Blocks {
  // S_i = T_i - E_{i-1} G_{i-1} E_{i-1} written over G (ny rows of ld),
  // then G = S_i^-1 in place by Gauss-Jordan elimination: S_i is SPD and
  // diagonally dominant, so no pivoting; each step is ny - 1 independent
  // row updates. Single elements are set through the unit rows e_k
  // (units, ny rows of ld) rather than by scalar stores, which would stall
  // the whole-row loads that follow. Returns false on a non-positive pivot.
  static bool schur_inverse(double* G, const double* G_prev, const double* t_diag, const double* t_north,
                            const double* e_prev, const double* units, int ny, int ld_runtime) {
    const int ld = LANES > 0 ? kWidth * LANES : ld_runtime;
    const int lanes = ld / kWidth;
    for (int j = 0; j < ny; ++j) {
      double* g = G + ld * j;
      const double ej = G_prev ? e_prev[j] : 0.0;
      const double dj = t_diag[j];
      const double nj = j + 1 < ny ? t_north[j] : 0.0, sj = j > 0 ? t_north[j - 1] : 0.0;
      for (int l = 0; l < lanes; ++l) {
        Lane row = dj * load(units + ld * j + kWidth * l);
        if (j + 1 < ny) row -= nj * load(units + ld * (j + 1) + kWidth * l);
        if (j > 0) row -= sj * load(units + ld * (j - 1) + kWidth * l);
        if (G_prev) row -= ej * load(G_prev + ld * j + kWidth * l) * load(e_prev + kWidth * l);
        store(g + kWidth * l, row);
      }
    }
    bool ok = true;
    for (int k = 0; k < ny; ++k) {
      double* gk = G + ld * k;
      const double* uk = units + ld * k;
      const double pivot = gk[k];
      if (!(pivot > 0)) ok = false;
      const double inv = pivot > 0 ? 1.0 / pivot : 0.0;
      // Row k becomes (row k with 1 at k) / pivot; row r loses f times it,
      // with its own entry k taken as 0 first.
      for (int l = 0; l < lanes; ++l) {
        const Lane u = load(uk + kWidth * l);
        store(gk + kWidth * l, (load(gk + kWidth * l) * (1.0 - u) + u) * inv);
      }
      for (int r = 0; r < ny; ++r) {
        if (r == k) continue;
        double* gr = G + ld * r;
        const double f = gr[k];
        for (int l = 0; l < lanes; ++l)
          store(gr + kWidth * l, load(gr + kWidth * l) * (1.0 - load(uk + kWidth * l)) - f * load(gk + kWidth * l));
      }
    }
    return ok;
  }

  // out = base + G in (G symmetric: its rows are its columns), with two
  // accumulators per lane to halve the dependency chain.
  static void multiply_add(const double* G, const double* in, const double* base, double* out, int ny,
                           int ld_runtime) {
    const int ld = LANES > 0 ? kWidth * LANES : ld_runtime;
    const int lanes = ld / kWidth;
    for (int l = 0; l < lanes; ++l) {
      Lane even = base ? load(base + kWidth * l) : Lane{}, odd = Lane{};
      int k = 0;
      for (; k + 1 < ny; k += 2) {
        even += load(G + ld * k + kWidth * l) * in[k];
        odd += load(G + ld * (k + 1) + kWidth * l) * in[k + 1];
      }
      if (k < ny) even += load(G + ld * k + kWidth * l) * in[k];
      store(out + kWidth * l, even + odd);
    }
  }
};

}  // namespace

PressureCorrection::PressureCorrection(int nx, int ny) : nx_(nx), ny_(ny), ld_((ny + kWidth - 1) / kWidth * kWidth) {
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  a_east.assign(n, 0.0);
  a_north.assign(n, 0.0);
  a_fixed.assign(n, 0.0);
  east_.assign(static_cast<std::size_t>(nx) * ld_);
  inverse_.assign(n * ld_);
  forward_.assign(static_cast<std::size_t>(nx) * ld_);
  units_.assign(static_cast<std::size_t>(ny) * ld_);
  for (int k = 0; k < ny; ++k) units_[static_cast<std::size_t>(k) * ld_ + k] = 1.0;
  diag_.assign(ny, 0.0);
  north_.assign(ny, 0.0);
  carry_.assign(ld_);
  column_.assign(ld_);
  gathered_.assign(static_cast<std::size_t>(nx) * ld_);
}

// A pinned cell is cut from its neighbours (its p' is 0); they keep the
// coupling on their diagonal, as beside a fixed-pressure face.
double PressureCorrection::coupling_east(int c) const {
  return c == pinned || c + 1 == pinned ? 0.0 : a_east[c];
}
double PressureCorrection::coupling_north(int c) const {
  return c == pinned || c + nx_ == pinned ? 0.0 : a_north[c];
}

void PressureCorrection::factorize() {
  switch (ld_ / kWidth) {
    case 1: factorize_with<1>(); break;
    case 2: factorize_with<2>(); break;
    case 3: factorize_with<3>(); break;
    case 4: factorize_with<4>(); break;
    case 5: factorize_with<5>(); break;
    case 6: factorize_with<6>(); break;
    case 8: factorize_with<8>(); break;
    default: factorize_with<0>(); break;
  }
}

void PressureCorrection::solve(const std::vector<double>& b, std::vector<double>& x) {
  switch (ld_ / kWidth) {
    case 1: solve_with<1>(b, x); break;
    case 2: solve_with<2>(b, x); break;
    case 3: solve_with<3>(b, x); break;
    case 4: solve_with<4>(b, x); break;
    case 5: solve_with<5>(b, x); break;
    case 6: solve_with<6>(b, x); break;
    case 8: solve_with<8>(b, x); break;
    default: solve_with<0>(b, x); break;
  }
}

template <int LANES>
void PressureCorrection::factorize_with() {
  const int nx = nx_, ny = ny_, ld = ld_;
  ok_ = true;
  for (int i = 0; i < nx; ++i) {
    double* e = east_.data() + static_cast<std::size_t>(i) * ld;  // E_i, padded
    for (int j = 0; j < ny; ++j) {
      const int c = i + nx * j;
      e[j] = coupling_east(c);
      double diag = a_fixed[c] + a_east[c] + a_north[c];
      if (i > 0) diag += a_east[c - 1];
      if (j > 0) diag += a_north[c - nx];
      diag_[j] = c == pinned ? 1.0 : diag;
      north_[j] = j + 1 < ny ? coupling_north(c) : 0.0;
    }
    double* G = inverse_.data() + static_cast<std::size_t>(i) * ny * ld;
    const double* G_prev = i > 0 ? G - static_cast<std::size_t>(ny) * ld : nullptr;
    const double* e_prev = i > 0 ? e - ld : nullptr;
    if (!Blocks<LANES>::schur_inverse(G, G_prev, diag_.data(), north_.data(), e_prev, units_.data(), ny, ld))
      ok_ = false;
  }
}

template <int LANES>
void PressureCorrection::solve_with(const std::vector<double>& b, std::vector<double>& x) {
  const int nx = nx_, ny = ny_, ld = ld_;
  const int lanes = ld / kWidth;
  // The source in column order, each column padded to whole registers
  // (the padding stays 0): one pass of strided reads, off the chains below.
  double* bc = gathered_.data();
  for (int j = 0; j < ny; ++j) {
    const double* row = b.data() + static_cast<std::size_t>(nx) * j;
    for (int i = 0; i < nx; ++i) bc[static_cast<std::size_t>(i) * ld + j] = row[i];
  }
  if (pinned >= 0) bc[static_cast<std::size_t>(pinned % nx) * ld + pinned / nx] = 0.0;
  // Forward: y_i = G_i (b_i + E_{i-1} y_{i-1}), whole registers (E's
  // padding is 0, so is the padding of r).
  double* r = carry_.data();
  for (int i = 0; i < nx; ++i) {
    const double* bi = bc + static_cast<std::size_t>(i) * ld;
    double* y = forward_.data() + static_cast<std::size_t>(i) * ld;
    if (i > 0) {
      const double* e = east_.data() + static_cast<std::size_t>(i - 1) * ld;
      const double* prev = y - ld;
      for (int l = 0; l < (LANES > 0 ? LANES : lanes); ++l)
        store(r + kWidth * l, load(bi + kWidth * l) + load(e + kWidth * l) * load(prev + kWidth * l));
      Blocks<LANES>::multiply_add(inverse_.data() + static_cast<std::size_t>(i) * ny * ld, r, nullptr, y, ny, ld);
    } else {
      Blocks<LANES>::multiply_add(inverse_.data(), bi, nullptr, y, ny, ld);
    }
  }
  // Backward: x_i = y_i + G_i E_i x_{i+1}. The column just solved stays in
  // t; its cells go out to x (nx apart) off the chain.
  double* t = column_.data();
  const double* yl = forward_.data() + static_cast<std::size_t>(nx - 1) * ld;
  for (int l = 0; l < (LANES > 0 ? LANES : lanes); ++l) store(t + kWidth * l, load(yl + kWidth * l));
  for (int j = 0; j < ny; ++j) x[(nx - 1) + static_cast<std::size_t>(nx) * j] = t[j];
  for (int i = nx - 2; i >= 0; --i) {
    const double* e = east_.data() + static_cast<std::size_t>(i) * ld;
    for (int l = 0; l < (LANES > 0 ? LANES : lanes); ++l)
      store(r + kWidth * l, load(e + kWidth * l) * load(t + kWidth * l));
    Blocks<LANES>::multiply_add(inverse_.data() + static_cast<std::size_t>(i) * ny * ld, r,
                                forward_.data() + static_cast<std::size_t>(i) * ld, t, ny, ld);
    double* xi = x.data() + i;
    for (int j = 0; j < ny; ++j) xi[static_cast<std::size_t>(nx) * j] = t[j];
  }
}

}  // namespace pneumap::gas_detail
