// gas.drag_exchange (engine/coupling/coupling.hpp): how each particle's
// drag reaches the gas cells (eq. 18) and which porosity its drag law
// sees, through the cell holding its centre or through the porosity
// kernel's weights. Particles placed by hand in the coupling tests' grid,
// the gas uniform at 10 m/s.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coupling_fixture.hpp"
#include "engine/coupling/coupling.hpp"

namespace pneumap {
namespace {

using test::CouplingFixture;
using test::particles_at;

struct Exchange {
  CouplingFixture f;
  GasSolver gas;
  Exchange() : gas(f.grid, settings_at(10.0)) { gas.start_uniform(); }
  static GasSettings settings_at(double U) {
    GasSettings s;
    s.inlet_velocity = U;
    return s;
  }
  // Porosity, drag and the feed for particles p, resting, with mode m and
  // porosity kernel k.
  Coupling feed(Particles& p, DragExchange m, PorosityKernel k) {
    f.params.drag_exchange = m;
    f.params.porosity = k;
    Coupling c(f.grid, f.params);
    p.enable_gas();
    c.update_porosity(p, false);
    c.prepare_drag(p, gas);
    c.feed_gas(p, gas);
    return c;
  }
  double total(const std::vector<double>& field) const {
    double s = 0;
    for (double x : field) s += x;
    return s * f.cell_volume();
  }
};

Particles some_particles() {
  // Inside, against the wall y = 0, near a face, and two sharing cells.
  Particles p = particles_at({{0.05, 0.02}, {0.031, 0.0014}, {0.0639999, 0.0241}, {0.07, 0.03}, {0.071, 0.031}});
  for (std::size_t k = 0; k < p.size(); ++k) p.vx[k] = 0.5 * static_cast<double>(k);
  return p;
}

// What the gas receives is what the particles feel: sum over cells of F dV
// equals sum over particles of beta (u - v), and the cells' drag
// coefficients sum to the particles' beta, in either mode (round-off of
// five terms: 1e-12 relative).
TEST(DragExchange, TheGasReceivesWhatTheParticlesFeel) {
  for (PorosityKernel k : {PorosityKernel::paper_3x3, PorosityKernel::smooth})
    for (DragExchange m : {DragExchange::cell, DragExchange::kernel}) {
      Exchange e;
      Particles p = some_particles();
      e.feed(p, m, k);
      double fx = 0, fy = 0, beta = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        fx += p.gas_beta[i] * (p.gas_ux[i] - p.vx[i]);
        fy += p.gas_beta[i] * (p.gas_uy[i] - p.vy[i]);
        beta += p.gas_beta[i];
      }
      ASSERT_GT(fx, 0);
      EXPECT_NEAR(e.total(e.gas.drag_x), fx, 1e-12 * fx);
      EXPECT_NEAR(e.total(e.gas.drag_y), fy, 1e-12 * fx);
      EXPECT_NEAR(e.total(e.gas.drag_coefficient), beta, 1e-12 * beta);
    }
}

// kernel: a lone particle's drag goes where its volume went, cell for
// cell (the drag's share of a cell equals its share of the solid), and
// the porosity its drag law saw is the mean of those cells' porosities
// weighted by the same shares. cell: all of it in the cell holding the
// centre, whose porosity it saw.
TEST(DragExchange, KernelSharesTheDragAsTheVolume) {
  for (PorosityKernel k : {PorosityKernel::paper_3x3, PorosityKernel::smooth}) {
    Exchange e;
    Particles p = particles_at({{0.0639999, 0.0241}});
    const Coupling c = e.feed(p, DragExchange::kernel, k);
    const double fx = p.gas_beta[0] * (p.gas_ux[0] - p.vx[0]);
    double seen = 0;
    int cells = 0;
    for (std::size_t cell = 0; cell < c.solid_volume().size(); ++cell) {
      const double share = c.solid_volume()[cell] / e.f.params.particle_volume;
      EXPECT_NEAR(e.gas.drag_x[cell] * e.f.cell_volume() / fx, share, 1e-12) << "cell " << cell;
      seen += share * c.porosity()[cell];
      cells += share > 0;
    }
    EXPECT_EQ(cells, 9);
    EXPECT_NEAR(p.gas_porosity[0], seen, 1e-14);

    Exchange one;
    Particles q = particles_at({{0.0639999, 0.0241}});
    const Coupling cc = one.feed(q, DragExchange::cell, k);
    const int holder = cc.cell_of(0.0639999, 0.0241);
    EXPECT_NEAR(one.gas.drag_x[holder] * one.f.cell_volume(), q.gas_beta[0] * (q.gas_ux[0] - q.vx[0]), 1e-12 * fx);
    EXPECT_EQ(q.gas_porosity[0], cc.porosity()[holder]);
  }
}

// With the smooth kernel and kernel exchange a centre crossing a face
// moves nothing the gas receives by more than its displacement allows
// (1e-9 m either side of the face x = 0.064: the fields change by under
// 1e-6 of the particle's drag); eq. 18 as written moves the whole drag
// from one cell to the next.
TEST(DragExchange, SmoothKernelExchangeIsContinuousAcrossAFace) {
  auto field = [](DragExchange m, double x) {
    Exchange e;
    Particles p = particles_at({{x, 0.022}});
    e.feed(p, m, PorosityKernel::smooth);
    return std::pair{e.gas.drag_x, p.gas_beta[0] * (p.gas_ux[0] - p.vx[0]) / e.f.cell_volume()};
  };
  for (DragExchange m : {DragExchange::kernel, DragExchange::cell}) {
    const auto [before, scale] = field(m, 0.064 - 1e-9);
    const std::vector<double> after = field(m, 0.064 + 1e-9).first;
    double jump = 0;
    for (std::size_t c = 0; c < before.size(); ++c) jump = std::max(jump, std::abs(after[c] - before[c]));
    if (m == DragExchange::kernel) EXPECT_LT(jump, 1e-6 * scale);
    else EXPECT_NEAR(jump, scale, 1e-6 * scale);
  }
}

}  // namespace
}  // namespace pneumap
