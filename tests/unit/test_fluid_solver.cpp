// Unit tests of the fluid-grid core against analytic solutions: Darcy flow through a uniform porous medium
// (pressure gradient = beta U0 / eps^2 from the momentum balance beta u = -eps dp/dz, u = U0/eps),
// plane Poiseuille flow between walls (dp/dz = -12 mu U / W^2, parabolic profile), discrete continuity with
// a time-varying porosity, and the void-fraction mapping kernels (weights sum to one, volume conserved).
#include "fluid/fluid_solver.h"
#include "fluid/void_fraction_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace fluidbed::fluid;

namespace {

FluidSolver make(std::array<int, 3> n, std::array<double, 3> hi, std::array<bool, 3> per, double rho = 1000,
                 double mu = 1e-3)
{
  FluidParams p;
  p.rho = rho;
  p.mu = mu;
  p.tol = 1e-12;
  return FluidSolver(Grid(n, {0, 0, 0}, hi, per), p);
}

}  // namespace

TEST(FluidSolver, DarcyFlowThroughUniformPorousMedium)
{
  // 0.4 porosity everywhere, fixed particles (S = 0), constant beta; periodic x/y so the flow is plug flow.
  auto s = make({2, 2, 20}, {0.01, 0.01, 0.1}, {true, true, false});
  const double V = s.grid().cell_volume(), eps = 0.4, beta = 5.0e5, U0 = 0.002;
  std::vector<double> solids(s.block().size(), (1 - eps) * V);
  s.set_solids_volume(solids);
  s.set_solids_volume(solids);
  std::fill(s.beta.begin(), s.beta.end(), beta);
  StepReport r;
  for (int n = 0; n < 200; n++) r = s.step(1e-3, U0);
  const double dpdz = beta * U0 / (eps * eps);
  // plus the acceleration of the inflow from the plenum (U0) to the interstitial U0/eps in the first cell,
  // eps dp A = rho U0^2 A (1/eps - 1)
  const double accel = 1000.0 * U0 * U0 * (1 / eps - 1) / eps;
  EXPECT_NEAR(s.inlet_dynamic_pressure(), dpdz * 0.1 + accel, 1e-9 * dpdz * 0.1);
  for (std::size_t c : s.block().owned_cells()) {
    int ijk[3];
    s.block().coords(c, ijk);
    EXPECT_NEAR(s.u[2][c], U0 / eps, 1e-10);
    if (ijk[2] >= 2) {
      EXPECT_NEAR(s.gradp[2][c], -dpdz, 1e-8 * dpdz);  // above the two inlet layers
    }
  }
  EXPECT_NEAR(r.outflow, r.inflow, 1e-12 * r.inflow);
  EXPECT_LT(r.continuity, 1e-12);
  EXPECT_TRUE(r.converged);
}

TEST(FluidSolver, PlanePoiseuilleBetweenWalls)
{
  // walls at x = 0 and W, periodic y, no particles: fully developed laminar flow far from the inlet.
  const double W = 0.01, H = 0.2, U0 = 0.01, mu = 1e-3, rho = 1000;
  auto s = make({16, 1, 30}, {W, 0.001, H}, {false, true, false}, rho, mu);
  StepReport r;
  for (int n = 0; n < 2500; n++) r = s.step(0.02, U0);
  const int nx = 16, k = 22;
  // pressure gradient in the developed region vs -12 mu U0 / W^2
  const double dz = s.grid().h[2];
  const double dpdz = (s.layer_pressure(k + 1) - s.layer_pressure(k - 1)) / (2 * dz);
  EXPECT_NEAR(dpdz, -12 * mu * U0 / (W * W), 0.015 * 12 * mu * U0 / (W * W));  // first-order wall shear: -0.75% at 16 cells
  for (int i = 0; i < nx; i++) {
    const double x = s.grid().centre(0, i);
    const double exact = 6 * U0 * x * (W - x) / (W * W);
    EXPECT_NEAR(s.u[2][s.cell(i, 0, k)], exact, 0.01 * 1.5 * U0) << "cell " << i;
  }
  EXPECT_NEAR(r.outflow, r.inflow, 1e-9 * r.inflow);
}

TEST(FluidSolver, ContinuityWithChangingPorosity)
{
  // a porosity wave moving through the column: the discrete continuity equation holds to solver tolerance,
  // and outflow = inflow - d/dt(total fluid volume).
  auto s = make({4, 1, 16}, {0.02, 0.005, 0.08}, {false, true, false});
  const double V = s.grid().cell_volume();
  std::vector<double> solids(s.block().size());
  double prev_fluid = 0.0;
  for (int n = 0; n < 50; n++) {
    for (int k = 0; k < 16; k++)
      for (int i = 0; i < 4; i++) {
        const double z = s.grid().centre(2, k), zc = 0.02 + 0.0005 * n;
        solids[s.cell(i, 0, k)] = V * 0.5 * std::exp(-std::pow((z - zc) / 0.01, 2)) * (1 + 0.1 * i);
      }
    s.set_solids_volume(solids);
    std::fill(s.beta.begin(), s.beta.end(), 1e4);
    auto r = s.step(1e-3, 0.005);
    const double fluid = s.total(s.eps) * V;
    EXPECT_LT(r.continuity, 1e-10);
    if (n > 0) {
      EXPECT_NEAR(r.inflow - r.outflow, (fluid - prev_fluid) / 1e-3, 1e-9);
    }
    prev_fluid = fluid;
  }
}

TEST(FluidSolver, BadInputIsRejected)
{
  FluidParams p;
  p.mu = 0.0;
  EXPECT_THROW(FluidSolver(Grid({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false}), p), std::invalid_argument);
  p.mu = 1e-3;
  p.rho = -1;
  EXPECT_THROW(FluidSolver(Grid({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false}), p), std::invalid_argument);
  EXPECT_THROW(Grid({0, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false}), std::invalid_argument);
  EXPECT_THROW(Grid({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, true}), std::invalid_argument);
}

TEST(VoidFractionMapping, WeightsSumToOneAndStayInside)
{
  Grid g({5, 1, 8}, {0, 0, 0}, {0.01, 0.002, 0.016}, {false, true, false});
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double R[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  std::vector<CellWeight> w;
  for (Mapping m : {Mapping::Centre, Mapping::Divided, Mapping::Kernel}) {
    MappingParams mp;
    mp.kind = m;
    mp.sigma = 0.0015;
    for (double x : {0.0001, 0.003, 0.0099})
      for (double z : {0.0002, 0.008, 0.0159}) {
        const double pos[3] = {x, 0.0019, z}, semi[3] = {0.0004, 0.0004, 0.0012};
        map_particle(g, mp, pos, semi, (m == Mapping::Divided ? R : I), w);
        double sum = 0;
        for (auto &cw : w) {
          sum += cw.w;
          EXPECT_LT(cw.cell, g.ncells());
          EXPECT_GE(cw.w, 0.0);
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
      }
  }
}

TEST(VoidFractionMapping, SatellitesAreAnEqualVolumeSampleOfTheSphere)
{
  // centroid 0 and second moment <x^2> = 1/5 of the uniform unit ball (the lattice approximates it)
  const auto &pts = satellite_points(6);
  EXPECT_GT(pts.size(), 100u);
  double m[3] = {0, 0, 0}, m2 = 0;
  for (auto &q : pts) {
    for (int d = 0; d < 3; d++) m[d] += q[d];
    m2 += q[0] * q[0];
  }
  for (double v : m) EXPECT_NEAR(v, 0.0, 1e-12);
  EXPECT_NEAR(m2 / pts.size(), 0.2, 1e-12);
  for (auto &q : pts) EXPECT_LE(q[0] * q[0] + q[1] * q[1] + q[2] * q[2], 1.0 + 1e-12);
}

TEST(VoidFractionMapping, DividedSplitsAParticleOnAFaceInHalves)
{
  Grid g({2, 1, 1}, {0, 0, 0}, {0.02, 0.01, 0.01}, {false, false, false});
  MappingParams mp;
  mp.kind = Mapping::Divided;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, pos[3] = {0.01, 0.005, 0.005}, semi[3] = {0.002, 0.002, 0.002};
  std::vector<CellWeight> w;
  map_particle(g, mp, pos, semi, I, w);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0].w, 0.5, 1e-12);
  mp.kind = Mapping::Kernel;
  mp.sigma = 0.003;
  map_particle(g, mp, pos, semi, I, w);
  double left = 0;
  for (auto &cw : w)
    if (cw.cell == 0) left += cw.w;
  EXPECT_NEAR(left, 0.5, 1e-12);
}

TEST(FluidSolver, MomentumGivenToParticlesEqualsThePressureDropAcrossPorosityJumps)
{
  // Steady flow through fixed particles (S = 0) in a bed only a few cells tall, with porosity jumps from
  // cell to cell (0.4 | 0.55 | 0.8 | 1.0 ...), periodic sides (no wall shear). The particles receive the drag
  // sum_c beta_c u_c V (their interpolated cell velocity) and the dynamic pressure force
  // -sum_c (1 - eps_c) V dp/dz; the fluid's momentum balance says their sum equals the frictional pressure
  // drop times the area (plenum inflow and outflow carry the same momentum flux rho U0^2 A). A face
  // drag that is not the one the particles feel breaks this by several per cent at such jumps.
  auto s = make({2, 2, 20}, {0.01, 0.01, 0.1}, {true, true, false});
  const double V = s.grid().cell_volume(), A = 0.01 * 0.01, U0 = 0.004;
  const double eps_k[4] = {0.4, 0.55, 0.8, 1.0}, beta_k[4] = {8e5, 3e5, 6e4, 0.0};
  std::vector<double> solids(s.block().size(), 0.0);
  for (int k = 0; k < 4; k++)
    for (int j = 0; j < 2; j++)
      for (int i = 0; i < 2; i++) solids[s.cell(i, j, k)] = (1 - eps_k[k]) * V;
  s.set_solids_volume(solids);
  s.set_solids_volume(solids);
  for (int k = 0; k < 4; k++)
    for (int j = 0; j < 2; j++)
      for (int i = 0; i < 2; i++) s.beta[s.cell(i, j, k)] = beta_k[k];
  for (int n = 0; n < 400; n++) s.step(2e-3, U0);
  double drag = 0.0, pg = 0.0;
  for (std::size_t c : s.block().owned_cells()) {
    drag += s.beta[c] * s.u[2][c] * V;
    pg += -(1 - s.eps[c]) * V * s.gradp[2][c];
  }
  const double dpA = s.inlet_dynamic_pressure() * A;
  std::printf("dp A = %.6e N, drag + pressure force on particles = %.6e N (drag %.4e, pressure %.4e)\n", dpA,
              drag + pg, drag, pg);
  EXPECT_NEAR(dpA, drag + pg, 1e-8 * dpA);
  // and the interstitial velocity of each bed cell is the superficial velocity over its porosity
  for (int k = 0; k < 4; k++) EXPECT_NEAR(s.u[2][s.cell(0, 0, k)], U0 / eps_k[k], 1e-9 * U0 / eps_k[k]);
}
