#include "engine/gas/gas_pressure.hpp"

#include "engine/parallel.hpp"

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
  // S_i = T_i - E_a G_a E_a - E_b G_b E_b written over G (ny rows of ld),
  // with (G_a, e_a) and (G_b, e_b) the inverses already made of the
  // neighbouring columns and their couplings to this one (either may be
  // null: none on that side, or not yet eliminated),
  // then G = S_i^-1 in place by Gauss-Jordan elimination: S_i is SPD and
  // diagonally dominant, so no pivoting; each step is ny - 1 independent
  // row updates. Single elements are set through the unit rows e_k
  // (units, ny rows of ld) rather than by scalar stores, which would stall
  // the whole-row loads that follow. Returns false on a non-positive pivot.
  static bool schur_inverse(double* G, const double* G_a, const double* e_a, const double* G_b,
                            const double* e_b, const double* t_diag, const double* t_north, const double* units,
                            int ny, int ld_runtime) {
    const int ld = LANES > 0 ? kWidth * LANES : ld_runtime;
    const int lanes = ld / kWidth;
    for (int j = 0; j < ny; ++j) {
      double* g = G + ld * j;
      const double eaj = G_a ? e_a[j] : 0.0, ebj = G_b ? e_b[j] : 0.0;
      const double dj = t_diag[j];
      const double nj = j + 1 < ny ? t_north[j] : 0.0, sj = j > 0 ? t_north[j - 1] : 0.0;
      for (int l = 0; l < lanes; ++l) {
        Lane row = dj * load(units + ld * j + kWidth * l);
        if (j + 1 < ny) row -= nj * load(units + ld * (j + 1) + kWidth * l);
        if (j > 0) row -= sj * load(units + ld * (j - 1) + kWidth * l);
        if (G_a) row -= eaj * load(G_a + ld * j + kWidth * l) * load(e_a + kWidth * l);
        if (G_b) row -= ebj * load(G_b + ld * j + kWidth * l) * load(e_b + kWidth * l);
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
  // accumulators per lane to halve the dependency chain: lane l sums the
  // even k in one and the odd k in the other, then adds the two. The
  // k loop is the outer one, so that each in[k] is broadcast once for all
  // the lanes (the solve's chains wait on these loads).
  [[gnu::always_inline]] static void multiply_add(const double* G, const double* in, const double* base, double* out, int ny,
                           int ld_runtime) {
    if constexpr (LANES == 0) {
      const int ld = ld_runtime, lanes = ld / kWidth;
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
    } else {
      constexpr int ld = kWidth * LANES;
      Lane even[LANES], odd[LANES];
      for (int l = 0; l < LANES; ++l) {
        even[l] = base ? load(base + kWidth * l) : Lane{};
        odd[l] = Lane{};
      }
      int k = 0;
#pragma GCC unroll 8
      for (; k + 1 < ny; k += 2) {
        const double a = in[k], b = in[k + 1];
        for (int l = 0; l < LANES; ++l) {
          even[l] += load(G + ld * k + kWidth * l) * a;
          odd[l] += load(G + ld * (k + 1) + kWidth * l) * b;
        }
      }
      if (k < ny)
        for (int l = 0; l < LANES; ++l) even[l] += load(G + ld * k + kWidth * l) * in[k];
      for (int l = 0; l < LANES; ++l) store(out + kWidth * l, even[l] + odd[l]);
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
  diag_.assign(2 * ny, 0.0);  // one column's block from each end
  north_.assign(2 * ny, 0.0);
  carry_.assign(2 * ld_);
  column_.assign(2 * ld_);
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

// Both sweeps run from the two ends of the pipe towards the middle column
// m = nx / 2 (a twisted factorisation): column i < m is eliminated from
// the west, S_i = T_i - E_{i-1} G_{i-1} E_{i-1}; column i > m from the
// east, S_i = T_i - E_i G_{i+1} E_i; the middle one from both. The two
// halves are independent chains, which a core overlaps (the solve is
// latency-bound: each column waits for the last), and each step of the
// loops below does one column of each.

// Steps first .. west_end - 1 of the west chain and first .. east_end - 1
// of the east one: on two threads when there are, else interleaved, a step
// of each in turn (the chains are latency-bound: one core overlaps them,
// which it does only when both steps are inlined into one loop body: as
// calls the solve took 16 % longer).
namespace {
template <class West, class East>
[[gnu::always_inline]] inline void run_chains(int threads, int first, int west_end, int east_end, West&& west, East&& east) {
  if (threads > 1) {
    parallel_pair(
        threads, [&] { for (int k = first; k < west_end; ++k) west(k); },
        [&] { for (int k = first; k < east_end; ++k) east(k); });
    return;
  }
  for (int k = first; k < std::max(west_end, east_end); ++k) {
    if (k < west_end) west(k);
    if (k < east_end) east(k);
  }
}
}  // namespace

// The column's tridiagonal block T_i (diagonal, north couplings) and its
// east coupling E_i, padded.
void PressureCorrection::column_block(int i, double* diag, double* north) {
  const int nx = nx_, ny = ny_;
  double* e = east_.data() + static_cast<std::size_t>(i) * ld_;
  for (int j = 0; j < ny; ++j) {
    const int c = i + nx * j;
    e[j] = coupling_east(c);
    double d = a_fixed[c] + a_east[c] + a_north[c];
    if (i > 0) d += a_east[c - 1];
    if (j > 0) d += a_north[c - nx];
    diag[j] = c == pinned ? 1.0 : d;
    north[j] = j + 1 < ny ? coupling_north(c) : 0.0;
  }
}

template <int LANES>
void PressureCorrection::factorize_with() {
  const int nx = nx_, ny = ny_, ld = ld_, m = nx / 2;
  const std::size_t block = static_cast<std::size_t>(ny) * ld;
  double* west_diag = diag_.data();
  double* west_north = north_.data();
  double* east_diag = diag_.data() + ny;
  double* east_north = north_.data() + ny;
  auto G = [&](int i) { return inverse_.data() + static_cast<std::size_t>(i) * block; };
  auto E = [&](int i) { return east_.data() + static_cast<std::size_t>(i) * ld; };
  bool ok_west = true, ok_east = true;
  const auto from_west = [&](int k) __attribute__((always_inline)) {  // column k
    column_block(k, west_diag, west_north);
    ok_west = Blocks<LANES>::schur_inverse(G(k), k > 0 ? G(k - 1) : nullptr, k > 0 ? E(k - 1) : nullptr, nullptr,
                                           nullptr, west_diag, west_north, units_.data(), ny, ld) && ok_west;
  };
  const auto from_east = [&](int k) __attribute__((always_inline)) {  // column nx - 1 - k
    const int i = nx - 1 - k;
    column_block(i, east_diag, east_north);
    ok_east = Blocks<LANES>::schur_inverse(G(i), nullptr, nullptr, k > 0 ? G(i + 1) : nullptr, E(i), east_diag,
                                           east_north, units_.data(), ny, ld) && ok_east;
  };
  run_chains(threads_, 0, m, nx - 1 - m, from_west, from_east);
  ok_ = ok_west && ok_east;
  column_block(m, west_diag, west_north);
  ok_ = Blocks<LANES>::schur_inverse(G(m), m > 0 ? G(m - 1) : nullptr, m > 0 ? E(m - 1) : nullptr,
                                     m + 1 < nx ? G(m + 1) : nullptr, E(m), west_diag, west_north, units_.data(),
                                     ny, ld) && ok_;
}

template <int LANES>
void PressureCorrection::solve_with(const std::vector<double>& b, std::vector<double>& x) {
  const int nx = nx_, ny = ny_, ld = ld_, m = nx / 2;
  const int lanes = LANES > 0 ? LANES : ld / kWidth;
  const std::size_t block = static_cast<std::size_t>(ny) * ld;
  auto G = [&](int i) { return inverse_.data() + static_cast<std::size_t>(i) * block; };
  auto E = [&](int i) { return east_.data() + static_cast<std::size_t>(i) * ld; };
  auto Y = [&](int i) { return forward_.data() + static_cast<std::size_t>(i) * ld; };
  // The source in column order, each column padded to whole registers
  // (the padding stays 0): one pass of strided reads, off the chains below.
  double* bc = gathered_.data();
  for (int j = 0; j < ny; ++j) {
    const double* row = b.data() + static_cast<std::size_t>(nx) * j;
    for (int i = 0; i < nx; ++i) bc[static_cast<std::size_t>(i) * ld + j] = row[i];
  }
  if (pinned >= 0) bc[static_cast<std::size_t>(pinned % nx) * ld + pinned / nx] = 0.0;
  auto B = [&](int i) { return bc + static_cast<std::size_t>(i) * ld; };
  // r = b_i + e o y (whole registers: E's padding is 0, so is r's).
  auto carry = [&](double* r, const double* bi, const double* e, const double* y) {
    for (int l = 0; l < lanes; ++l)
      store(r + kWidth * l, load(bi + kWidth * l) + load(e + kWidth * l) * load(y + kWidth * l));
  };
  double* rw = carry_.data();
  double* re = carry_.data() + ld;
  // Towards the middle: y_i = G_i (b_i + E_{i-1} y_{i-1}) from the west,
  // y_i = G_i (b_i + E_i y_{i+1}) from the east.
  const auto west_forward = [&](int k) __attribute__((always_inline)) {
    if (k > 0) carry(rw, B(k), E(k - 1), Y(k - 1));
    Blocks<LANES>::multiply_add(G(k), k > 0 ? rw : B(k), nullptr, Y(k), ny, ld);
  };
  const auto east_forward = [&](int k) __attribute__((always_inline)) {
    const int i = nx - 1 - k;
    if (k > 0) carry(re, B(i), E(i), Y(i + 1));
    Blocks<LANES>::multiply_add(G(i), k > 0 ? re : B(i), nullptr, Y(i), ny, ld);
  };
  run_chains(threads_, 0, m, nx - 1 - m, west_forward, east_forward);
  // The middle column from both sides: x_m = G_m (b_m + E_{m-1} y_{m-1} + E_m y_{m+1}).
  double* tw = column_.data();
  double* te = column_.data() + ld;
  for (int l = 0; l < lanes; ++l) {
    Lane r = load(B(m) + kWidth * l);
    if (m > 0) r += load(E(m - 1) + kWidth * l) * load(Y(m - 1) + kWidth * l);
    if (m + 1 < nx) r += load(E(m) + kWidth * l) * load(Y(m + 1) + kWidth * l);
    store(rw + kWidth * l, r);
  }
  Blocks<LANES>::multiply_add(G(m), rw, nullptr, tw, ny, ld);
  for (int l = 0; l < lanes; ++l) store(te + kWidth * l, load(tw + kWidth * l));
  auto put = [&](int i, const double* t) {  // a column's cells go out to x, nx apart, off the chain
    double* xi = x.data() + i;
    for (int j = 0; j < ny; ++j) xi[static_cast<std::size_t>(nx) * j] = t[j];
  };
  put(m, tw);
  // Outwards: x_i = y_i + G_i E_i x_{i+1} to the west, x_i = y_i +
  // G_i E_{i-1} x_{i-1} to the east (tw, te: the column just solved).
  const auto west_back = [&](int k) __attribute__((always_inline)) {
    const int i = m - k;
    for (int l = 0; l < lanes; ++l) store(rw + kWidth * l, load(E(i) + kWidth * l) * load(tw + kWidth * l));
    Blocks<LANES>::multiply_add(G(i), rw, Y(i), tw, ny, ld);
    put(i, tw);
  };
  const auto east_back = [&](int k) __attribute__((always_inline)) {
    const int i = m + k;
    for (int l = 0; l < lanes; ++l) store(re + kWidth * l, load(E(i - 1) + kWidth * l) * load(te + kWidth * l));
    Blocks<LANES>::multiply_add(G(i), re, Y(i), te, ny, ld);
    put(i, te);
  };
  run_chains(threads_, 1, m + 1, nx - m, west_back, east_back);
}

}  // namespace pneumap::gas_detail
