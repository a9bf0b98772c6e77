// k-epsilon model: fully developed turbulent plane-channel flow against Dean's (1978) correlation of the
// skin friction, C_f = tau_w / (rho U^2 / 2) = 0.073 Re^(-1/4), Re = U (2h) / nu (bulk velocity, full
// channel height; J. Fluids Eng. 100:215). tau_w is read from the pressure gradient of the developed flow,
// tau_w = -(dp/dz) h. Standard k-epsilon with wall functions is expected within about 10%.
#include "fluid/fluid_solver.h"
#include "fluid/turbulence_k_epsilon.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fluidbed::fluid;

TEST(KEpsilon, PlaneChannelSkinFrictionMatchesDean)
{
  const double W = 0.02, H = 1.6, U = 2.0, rho = 1000, mu = 1e-3;
  FluidParams fp;
  fp.rho = rho;
  fp.mu = mu;
  fp.tol = 1e-10;
  FluidSolver s(Grid({10, 1, 80}, {0, 0, 0}, {W, 0.002, H}, {false, true, false}), fp);
  KEpsilonParams kp;
  kp.inlet_intensity = 0.05;
  kp.inlet_length = 0.07 * W;
  KEpsilon ke(s.block(), kp);
  ke.initialise(U);
  const double dt = 5e-4;
  for (int n = 0; n < 5000; n++) {
    s.step(dt, U);
    ke.step(s, dt, U);
  }
  const double dz = s.grid().h[2];
  const int k1 = 55, k2 = 75;
  const double dpdz = (s.layer_pressure(k2) - s.layer_pressure(k1)) / ((k2 - k1) * dz);
  const double tauw = -dpdz * 0.5 * W;
  const double cf = tauw / (0.5 * rho * U * U);
  const double re = U * W / (mu / rho);
  const double dean = 0.073 * std::pow(re, -0.25);
  std::printf("channel Re %.0f: C_f = %.5f, Dean %.5f (%.1f%%), centre/bulk velocity %.3f\n", re, cf, dean,
              100 * (cf / dean - 1), s.u[2][s.cell(4, 0, 70)] / U);
  EXPECT_NEAR(cf, dean, 0.12 * dean);
  // turbulent: the eddy viscosity in the core is much larger than the molecular one
  EXPECT_GT(ke.mut[s.cell(4, 0, 70)], 10 * mu);
  // the mean velocity profile is flatter than the laminar parabola (centre/bulk < 1.5; Dean: ~1.15)
  EXPECT_LT(s.u[2][s.cell(4, 0, 70)] / U, 1.3);
  EXPECT_GT(s.u[2][s.cell(4, 0, 70)] / U, 1.0);
}

TEST(KEpsilon, BadInputIsRejected)
{
  KEpsilonParams kp;
  kp.inlet_length = 0.0;
  EXPECT_THROW(KEpsilon(Grid({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false}), kp), std::invalid_argument);
}
