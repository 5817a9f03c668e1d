// The gas step alone on the paper's grid, and the pressure-correction
// solvers it could use.
//
// Sample runs:
//   cmake --build build --target gas_step
//   taskset -c 1 build/bench/gas_step --benchmark_min_time=2
//   taskset -c 1 build/bench/gas_step --benchmark_filter=Pressure
//
// 1. BM_GasStep: the 1.0 m x 0.04 m pipe in 4 mm cells (250 x 10), depth
//    2.8e-3 m, air, uniform inlet U, fluid dt 1e-4 s, gravity across the
//    pipe. A bed of eps 0.45 fills the bottom two rows and half the third
//    over 0.3 m of the pipe (its ends ramped over two cells) and creeps
//    downstream at 0.5 m/s, so the porosity changes every step; the drag on
//    it is Ergun's (a packed bed's) at the slip to the last step's gas,
//    with its coefficient for the semi-implicit term, as the coupling
//    would supply them. The flow develops for 0.1 s (one transit) before
//    timing; refreshing the bed between steps is not timed. Counters:
//    SIMPLE iterations per step, time per iteration. Arguments: the inlet
//    velocity (m/s) and gas.outer_correctors (0: each step iterated to the
//    solver's tolerance, 1e-6; 1: one PISO pass, as DPMFoam).
// 2. BM_GasLength: the same step at 10 m/s in pipes of 250 to 4000 cells
//    (1 to 16 m): time per cell and outer iteration, the gas alone.
// 3. BM_Pressure*: the pressure-correction equation of that pipe (its
//    couplings rho eps_f h d with SIMPLE's d = eps_f h / aP at aP of a
//    u face there) by each candidate: the block-tridiagonal Thomas solver
//    the engine uses, Eigen's SimplicialLDLT (AMD ordering, symbolic
//    analysis once) and ConjugateGradient (incomplete Cholesky), and ADI
//    line-by-line (TDMA along rows and columns alternately, Gauss-Seidel
//    between lines). A fluid step factorises once and solves once per
//    SIMPLE iteration; the iterative ones are run to 1e-7 of the largest
//    source (the source here is ~1e-3 of the inflow, so 1e-10 of it: what
//    continuity at 1e-8 of the inflow, tests/gas_continuity, needs).

#include <benchmark/benchmark.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/gas/gas_pressure.hpp"
#include "engine/gas/gas_solver.hpp"

namespace {

using pneumap::GasGrid;
using pneumap::GasSettings;
using pneumap::GasSolver;

constexpr double kDt = 1e-4;
constexpr double kBedSpeed = 0.5;  // m/s
constexpr double kDiameter = 2.8e-3;

GasGrid pipe_grid(int nx = 250) {
  GasGrid g;
  g.nx = nx;
  g.ny = 10;
  g.h = 4e-3;
  g.thickness = 2.8e-3;
  return g;
}

// eps of cell (i, j) at time t: the creeping bed.
double bed_porosity(const GasGrid& g, int i, int j, double t) {
  const double x = (i + 0.5) * g.h;
  const double start = std::fmod(0.3 + kBedSpeed * t, 1.0);
  const double into = std::fmod(x - start + 2.0, 1.0);  // distance behind the bed's upstream end
  if (into >= 0.3) return 1.0;
  const double ramp = std::clamp(std::min(into, 0.3 - into) / (2 * g.h), 0.0, 1.0);
  const double fill = j < 2 ? 1.0 : j == 2 ? 0.5 : 0.0;
  return 1.0 - 0.55 * ramp * fill;
}

void feed_bed(GasSolver& gas, double t) {
  const GasGrid& g = gas.grid();
  const double mu = gas.settings().viscosity, rho = gas.settings().density;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int c = g.cell(i, j);
      const double eps = bed_porosity(g, i, j, t), solid = 1 - eps;
      gas.porosity[c] = eps;
      double ux, uy;
      gas.cell_velocity(i, j, ux, uy);
      const double sx = ux - (solid > 0 ? kBedSpeed : 0.0), sy = uy;
      // Ergun per unit volume: 150 mu (1-eps)^2/(eps^3 d^2) + 1.75 rho (1-eps) |s| / (eps^3 d).
      const double beta = solid > 0 ? 150 * mu * solid * solid / (eps * eps * eps * kDiameter * kDiameter) +
                                          1.75 * rho * solid * std::hypot(sx, sy) / (eps * eps * eps * kDiameter)
                                    : 0.0;
      gas.drag_x[c] = beta * sx;
      gas.drag_y[c] = beta * sy;
      gas.drag_coefficient[c] = beta;
    }
}

void BM_GasStep(benchmark::State& state) {
  GasSettings s;
  s.inlet_velocity = static_cast<double>(state.range(0));
  s.gravity[1] = -9.81;
  s.outer_correctors = static_cast<int>(state.range(1));
  GasSolver gas(pipe_grid(), s);
  gas.start_uniform();
  double t = 0;
  for (int n = 0; n < 1000; ++n, t += kDt) {
    feed_bed(gas, t);
    gas.step(kDt);
  }
  long iterations = 0, steps = 0, unconverged = 0;
  const long factorised_before = gas.factorisations(), kept_before = gas.unextrapolated_starts(),
             predicted_before = gas.predicted_starts();
  for (auto _ : state) {
    state.PauseTiming();
    feed_bed(gas, t);
    t += kDt;
    state.ResumeTiming();
    const pneumap::GasStepReport r = gas.step(kDt);
    benchmark::DoNotOptimize(gas.u.data());
    iterations += r.iterations;
    unconverged += !r.converged;
    ++steps;
  }
  state.counters["iterations_per_step"] = static_cast<double>(iterations) / steps;
  state.counters["time_per_iteration"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["unconverged_steps"] = static_cast<double>(unconverged);
  state.counters["unextrapolated_starts"] = static_cast<double>(gas.unextrapolated_starts() - kept_before) / steps;
  state.counters["factorisations_per_step"] = static_cast<double>(gas.factorisations() - factorised_before) / steps;
  state.counters["predicted_starts"] = static_cast<double>(gas.predicted_starts() - predicted_before) / steps;
}
BENCHMARK(BM_GasStep)->Args({10, 0})->Args({30, 0})->Args({10, 1})->Args({30, 1})->Unit(benchmark::kMicrosecond);

// The same step at 10 m/s in pipes of 250 to 4000 cells (1 to 16 m, the
// bed repeating every metre): whether the gas's cost is linear in its
// cells without particles beside it (bench/scaling.sh measures it in
// coupled runs). Counter: time per cell and outer iteration.
void BM_GasLength(benchmark::State& state) {
  GasSettings s;
  s.inlet_velocity = 10.0;
  s.gravity[1] = -9.81;
  GasSolver gas(pipe_grid(static_cast<int>(state.range(0))), s);
  gas.start_uniform();
  double t = 0;
  for (int n = 0; n < 200; ++n, t += kDt) {
    feed_bed(gas, t);
    gas.step(kDt);
  }
  long iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    feed_bed(gas, t);
    t += kDt;
    state.ResumeTiming();
    iterations += gas.step(kDt).iterations;
    benchmark::DoNotOptimize(gas.u.data());
  }
  const double cells = static_cast<double>(gas.grid().nx) * gas.grid().ny;
  state.counters["iterations_per_step"] = static_cast<double>(iterations) / state.iterations();
  state.counters["time_per_cell_iteration"] = benchmark::Counter(
      static_cast<double>(iterations) * cells, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GasLength)->Arg(250)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMicrosecond);

// The pressure-correction couplings of the bed pipe at 10 m/s.
struct Couplings {
  int nx, ny;
  std::vector<double> east, north, fixed;  // cell order i + nx j
  std::vector<double> source;              // a continuity imbalance to remove, cell order
};

Couplings pipe_couplings() {
  const GasGrid g = pipe_grid();
  const GasSettings s;
  const double rho = s.density, h = g.h, U = 10.0;
  // d = eps_f h / aP, aP of a u face = (rho eps h^2 / dt + 2 rho eps U h) / alpha.
  auto coupling = [&](double eps_f) {
    const double aP = (rho * eps_f * h * h / kDt + 2 * rho * eps_f * U * h) / s.relax_velocity;
    return rho * eps_f * h * (eps_f * h / aP);
  };
  Couplings c{g.nx, g.ny, {}, {}, {}, {}};
  const int n = g.nx * g.ny;
  c.east.assign(n, 0.0);
  c.north.assign(n, 0.0);
  c.fixed.assign(n, 0.0);
  c.source.assign(n, 0.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int k = g.cell(i, j);
      const double e = bed_porosity(g, i, j, 0.0);
      if (i + 1 < g.nx) c.east[k] = coupling(0.5 * (e + bed_porosity(g, i + 1, j, 0.0)));
      if (i + 1 == g.nx) c.fixed[k] = 2 * coupling(e);
      if (j + 1 < g.ny) c.north[k] = coupling(0.5 * (e + bed_porosity(g, i, j + 1, 0.0)));
      c.source[k] = 1e-4 * std::sin(0.37 * k) * (1 + 10 * (e < 1));  // kg/(m s), rougher in the bed
    }
  return c;
}

void BM_PressureBlockThomasFactorize(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  pneumap::gas_detail::PressureCorrection pc(c.nx, c.ny);
  pc.a_east = c.east;
  pc.a_north = c.north;
  pc.a_fixed = c.fixed;
  for (auto _ : state) {
    pc.factorize();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PressureBlockThomasFactorize)->Unit(benchmark::kMicrosecond);

void BM_PressureBlockThomasSolve(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  pneumap::gas_detail::PressureCorrection pc(c.nx, c.ny);
  pc.a_east = c.east;
  pc.a_north = c.north;
  pc.a_fixed = c.fixed;
  pc.factorize();
  std::vector<double> x(c.source.size());
  for (auto _ : state) {
    pc.solve(c.source, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_PressureBlockThomasSolve)->Unit(benchmark::kMicrosecond);

Eigen::SparseMatrix<double> assemble(const Couplings& c) {
  std::vector<Eigen::Triplet<double>> t;
  const int nx = c.nx, ny = c.ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      double diag = c.fixed[k] + c.east[k] + c.north[k];
      if (i > 0) diag += c.east[k - 1];
      if (j > 0) diag += c.north[k - nx];
      t.emplace_back(k, k, diag);
      if (i + 1 < nx) {
        t.emplace_back(k, k + 1, -c.east[k]);
        t.emplace_back(k + 1, k, -c.east[k]);
      }
      if (j + 1 < ny) {
        t.emplace_back(k, k + nx, -c.north[k]);
        t.emplace_back(k + nx, k, -c.north[k]);
      }
    }
  Eigen::SparseMatrix<double> A(nx * ny, nx * ny);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::VectorXd cell_order(const Couplings& c) {
  Eigen::VectorXd b(c.nx * c.ny);
  for (int j = 0; j < c.ny; ++j)
    for (int i = 0; i < c.nx; ++i) b[i + c.nx * j] = c.source[i + c.nx * j];
  return b;
}

void BM_PressureEigenLdltFactorize(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  const Eigen::SparseMatrix<double> A = assemble(c);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(A);
  for (auto _ : state) {
    ldlt.factorize(A);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PressureEigenLdltFactorize)->Unit(benchmark::kMicrosecond);

void BM_PressureEigenLdltSolve(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  const Eigen::SparseMatrix<double> A = assemble(c);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  const Eigen::VectorXd b = cell_order(c);
  Eigen::VectorXd x(b.size());
  for (auto _ : state) {
    x = ldlt.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_PressureEigenLdltSolve)->Unit(benchmark::kMicrosecond);

void BM_PressureEigenCgSolve(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  const Eigen::SparseMatrix<double> A = assemble(c);
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      cg;
  cg.setTolerance(1e-7);  // Eigen's is relative to |b| in the 2-norm
  cg.compute(A);
  const Eigen::VectorXd b = cell_order(c);
  Eigen::VectorXd x(b.size());
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    x = cg.solve(b);  // from zero: SIMPLE's p' starts at zero each iteration
    benchmark::DoNotOptimize(x.data());
    iterations += cg.iterations();
    ++solves;
  }
  state.counters["cg_iterations"] = static_cast<double>(iterations) / solves;
}
BENCHMARK(BM_PressureEigenCgSolve)->Unit(benchmark::kMicrosecond);

// ADI: TDMA along every row (250), then along every column (10), each line
// with its neighbours' latest values. It stalls on this system: the mode
// smooth along the pipe and across it decays by about 1 - lambda/2 a sweep,
// lambda ~ (pi / 2 nx)^2 the smallest eigenvalue of the rows' own operator,
// which the line solves leave untouched (Patankar's block correction
// exists for this). So it runs a fixed 200 sweeps, reporting the time and
// how far the largest residual got relative to the largest source.
void tdma(int n, const double* a, const double* bdiag, const double* cc, const double* d, double* x, double* cp,
          double* dp) {
  cp[0] = cc[0] / bdiag[0];
  dp[0] = d[0] / bdiag[0];
  for (int k = 1; k < n; ++k) {
    const double m = 1.0 / (bdiag[k] - a[k] * cp[k - 1]);
    cp[k] = cc[k] * m;
    dp[k] = (d[k] - a[k] * dp[k - 1]) * m;
  }
  x[n - 1] = dp[n - 1];
  for (int k = n - 2; k >= 0; --k) x[k] = dp[k] - cp[k] * x[k + 1];
}

void BM_PressureAdiSolve(benchmark::State& state) {
  const Couplings c = pipe_couplings();
  const int nx = c.nx, ny = c.ny, n = nx * ny;
  std::vector<double> diag(n), b(n), x(n);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      diag[k] = c.fixed[k] + c.east[k] + c.north[k] + (i > 0 ? c.east[k - 1] : 0) + (j > 0 ? c.north[k - nx] : 0);
      b[k] = c.source[k];
    }
  const double bmax = *std::max_element(b.begin(), b.end(), [](double p, double q) { return std::abs(p) < std::abs(q); });
  const int m = std::max(nx, ny);
  std::vector<double> lo(m), di(m), up(m), rhs(m), line(m), cp(m), dp(m);
  auto residual = [&] {
    double worst = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int k = i + nx * j;
        double r = diag[k] * x[k] - b[k];
        if (i > 0) r -= c.east[k - 1] * x[k - 1];
        if (i + 1 < nx) r -= c.east[k] * x[k + 1];
        if (j > 0) r -= c.north[k - nx] * x[k - nx];
        if (j + 1 < ny) r -= c.north[k] * x[k + nx];
        worst = std::max(worst, std::abs(r));
      }
    return worst;
  };
  constexpr int kSweeps = 200;
  for (auto _ : state) {
    std::fill(x.begin(), x.end(), 0.0);
    for (int sweep = 0; sweep < kSweeps; ++sweep) {
      for (int j = 0; j < ny; ++j) {  // rows
        for (int i = 0; i < nx; ++i) {
          const int k = i + nx * j;
          lo[i] = i > 0 ? -c.east[k - 1] : 0;
          up[i] = i + 1 < nx ? -c.east[k] : 0;
          di[i] = diag[k];
          rhs[i] = b[k] + (j > 0 ? c.north[k - nx] * x[k - nx] : 0) + (j + 1 < ny ? c.north[k] * x[k + nx] : 0);
        }
        tdma(nx, lo.data(), di.data(), up.data(), rhs.data(), line.data(), cp.data(), dp.data());
        for (int i = 0; i < nx; ++i) x[i + nx * j] = line[i];
      }
      for (int i = 0; i < nx; ++i) {  // columns
        for (int j = 0; j < ny; ++j) {
          const int k = i + nx * j;
          lo[j] = j > 0 ? -c.north[k - nx] : 0;
          up[j] = j + 1 < ny ? -c.north[k] : 0;
          di[j] = diag[k];
          rhs[j] = b[k] + (i > 0 ? c.east[k - 1] * x[k - 1] : 0) + (i + 1 < nx ? c.east[k] * x[k + 1] : 0);
        }
        tdma(ny, lo.data(), di.data(), up.data(), rhs.data(), line.data(), cp.data(), dp.data());
        for (int j = 0; j < ny; ++j) x[i + nx * j] = line[j];
      }
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["sweeps"] = kSweeps;
  state.counters["residual_over_source"] = residual() / std::abs(bmax);
}
BENCHMARK(BM_PressureAdiSolve)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
