// Particle <-> grid transfer (core/fluid/particle_fields.h), against results known without the code:
//  - a particle's deposited solids volume sums to its volume (every mapping, walls and periodic wrap);
//  - per species, the cell's phi / sum(phi_i / d_i) is the Sauter mean (V1 + V2) / (V1/d1 + V2/d2);
//  - the Gaussian kernel puts Phi((b - x)/sigma) - Phi((a - x)/sigma) into cell [a, b] (normal integral);
//  - interpolation reproduces a linear field exactly for symmetric weights and for hand-made weights,
//    and adds the hydrostatic -rho g to d p / d z;
//  - the deposited K_i, K_i v_i sum (times the cell volume) to sum K_i and sum K_i v_i;
//  - a particle mapped beyond a block's halo is reported with the cell it reached (also by the kernel's
//    separable fast path, which must give the cells and weights of map_particle + local_of_global);
//  - the default kernel width (mapping kernel auto) is the smallest edge of the directions with more than one cell.
#include "fluid/block.h"
#include "fluid/particle_fields.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fluidbed::fluid;

namespace {

constexpr double kPi = 3.14159265358979323846;
const double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

double total(const Block &b, const std::vector<double> &f)
{
  double s = 0.0;
  for (std::size_t c : b.owned_cells()) s += f[c];
  return s;
}

// deposit one sphere of radius r at x on a single-rank block (ghost deposits folded back by a local halo)
double deposited_volume(const Grid &g, const MappingParams &m, const double x[3], double r)
{
  Block b = Block::whole(g, {{4, 4, 4}});
  LocalHaloExchange halo(b);
  ParticleFields f;
  f.begin(b.size(), 1, 1);
  std::vector<CellWeight> w;
  std::size_t bad = 0;
  const double semi[3] = {r, r, r};
  EXPECT_TRUE(map_to_block(g, b, m, x, semi, kIdentity, w, bad));
  const double V = 4.0 / 3.0 * kPi * r * r * r;
  f.add({0, V, 2 * r, 2 * r}, w);
  f.finish();
  auto fields = f.fields();
  halo.reverse(fields);
  return total(b, f.solids()) / V;
}

}  // namespace

TEST(ParticleFields, SingleParticleVolumeIsConservedByEveryMapping)
{
  const Grid g({6, 4, 8}, {0, 0, 0}, {0.06, 0.04, 0.08}, {true, false, false});
  for (Mapping kind : {Mapping::Centre, Mapping::Divided, Mapping::Kernel}) {
    MappingParams m;
    m.kind = kind;
    m.sigma = 0.008;
    // inside, next to a wall (mirror) and across the periodic x boundary
    for (const auto &x : {std::array<double, 3>{0.031, 0.017, 0.043}, std::array<double, 3>{0.012, 0.002, 0.003},
                          std::array<double, 3>{0.0595, 0.02, 0.04}})
      EXPECT_NEAR(deposited_volume(g, m, x.data(), 0.004), 1.0, 1e-12) << "mapping " << int(kind);
  }
}

TEST(ParticleFields, SpeciesSumsGiveTheSauterMeanDiameter)
{
  const Grid g({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false});
  const Block b = Block::whole(g);
  ParticleFields f;
  f.begin(b.size(), 2, 3);
  const std::vector<CellWeight> cell0{{b.local(0, 0, 0), 1.0}};
  const double V1 = 0.01, d1 = 0.2, V2 = 0.03, d2 = 0.1, V3 = 0.02;
  f.add({0, V1, d1, 2 * d1}, cell0);
  f.add({0, V2, d2, 2 * d2}, cell0);
  f.add({1, V3, 0.3, 0.3}, cell0);
  f.finish();
  f.to_fractions(b.owned_cells(), g.cell_volume());
  LocalFluid out;
  f.interpolate(cell0.data(), cell0.size(), std::vector<double>(b.size(), 0.5),
                {std::vector<double>(b.size(), 0.0), std::vector<double>(b.size(), 0.0),
                 std::vector<double>(b.size(), 0.0)},
                {std::vector<double>(b.size(), 0.0), std::vector<double>(b.size(), 0.0),
                 std::vector<double>(b.size(), 0.0)},
                0.0, out);
  ASSERT_EQ(out.mix.species.size(), 2u);
  const double Vc = g.cell_volume();
  EXPECT_NEAR(out.mix.species[0].phi, (V1 + V2) / Vc, 1e-15);
  EXPECT_NEAR(out.mix.species[0].d_v, (V1 + V2) / (V1 / d1 + V2 / d2), 1e-15);
  EXPECT_NEAR(out.mix.species[0].d_p, (V1 + V2) / (V1 / (2 * d1) + V2 / (2 * d2)), 1e-15);
  EXPECT_NEAR(out.mix.species[1].phi, V3 / Vc, 1e-15);
  EXPECT_NEAR(f.solids()[b.local(0, 0, 0)], V1 + V2 + V3, 1e-15);
}

TEST(ParticleFields, KernelWeightIsTheNormalIntegralOverTheCell)
{
  // far from the walls and with a wide truncation the cell weights are products of 1-D normal integrals
  const Grid g({21, 21, 21}, {0, 0, 0}, {2.1, 2.1, 2.1}, {false, false, false});
  MappingParams m;
  m.kind = Mapping::Kernel;
  m.sigma = 0.13;
  m.cutoff = 6.0;
  const double x[3] = {1.037, 1.061, 0.998};
  std::vector<CellWeight> w;
  const double semi[3] = {0.01, 0.01, 0.01};
  map_particle(g, m, x, semi, kIdentity, w);
  auto normal = [&](int d, int i) {
    const double a = g.lo[d] + i * g.h[d], b = a + g.h[d];
    return 0.5 * (std::erf((b - x[d]) / (std::sqrt(2.0) * m.sigma)) - std::erf((a - x[d]) / (std::sqrt(2.0) * m.sigma)));
  };
  int checked = 0;
  for (const CellWeight &cw : w) {
    const int i = int(cw.cell % 21), j = int(cw.cell / 21 % 21), k = int(cw.cell / 441);
    if (std::abs(i - 10) > 2 || std::abs(j - 10) > 2 || std::abs(k - 10) > 2) continue;
    EXPECT_NEAR(cw.w, normal(0, i) * normal(1, j) * normal(2, k), 1e-12);
    checked++;
  }
  EXPECT_EQ(checked, 125);
}

TEST(ParticleFields, InterpolationIsExactForLinearFields)
{
  const Grid g({9, 9, 9}, {0, 0, 0}, {0.9, 0.9, 0.9}, {false, false, false});
  const Block b = Block::whole(g);
  std::vector<double> eps(b.size());
  std::array<std::vector<double>, 3> u, gp;
  for (int m = 0; m < 3; m++) u[m].assign(b.size(), 0.0), gp[m].assign(b.size(), 0.0);
  auto lin = [](const double *x) { return 0.3 + 2.0 * x[0] - 1.5 * x[1] + 0.7 * x[2]; };
  for (std::size_t c = 0; c < b.size(); c++) {
    int ijk[3];
    b.coords(c, ijk);
    const double xc[3] = {g.centre(0, ijk[0]), g.centre(1, ijk[1]), g.centre(2, ijk[2])};
    eps[c] = lin(xc);
    u[1][c] = 2.0 * lin(xc);
    gp[2][c] = lin(xc);
  }
  ParticleFields f;
  f.begin(b.size(), 0, 0);
  f.finish();
  // symmetric weights: a sphere at a cell centre, divided (symmetric lattice) and kernel mappings
  const double x[3] = {g.centre(0, 4), g.centre(1, 3), g.centre(2, 5)};
  const double semi[3] = {0.12, 0.12, 0.12};
  for (Mapping kind : {Mapping::Divided, Mapping::Kernel}) {
    MappingParams m;
    m.kind = kind;
    m.sigma = 0.1;
    std::vector<CellWeight> w;
    std::size_t bad;
    ASSERT_TRUE(map_to_block(g, b, m, x, semi, kIdentity, w, bad));
    LocalFluid out;
    f.interpolate(w.data(), w.size(), eps, u, gp, 9810.0, out);
    EXPECT_NEAR(out.eps, lin(x), 1e-12) << int(kind);
    EXPECT_NEAR(out.u[1], 2.0 * lin(x), 1e-12);
    EXPECT_NEAR(out.gradp[2], lin(x) - 9810.0, 1e-9);  // hydrostatic part of the total pressure
    EXPECT_TRUE(out.mix.species.empty());
  }
  // hand-made weights between two neighbours along x: linear interpolation
  const std::vector<CellWeight> two{{b.local(2, 3, 3), 0.25}, {b.local(3, 3, 3), 0.75}};
  LocalFluid out;
  f.interpolate(two.data(), two.size(), eps, u, gp, 0.0, out);
  const double xp[3] = {g.centre(0, 2) + 0.75 * g.h[0], g.centre(1, 3), g.centre(2, 3)};
  EXPECT_NEAR(out.eps, lin(xp), 1e-14);
}

TEST(ParticleFields, CoefficientsConserveTheMomentumExchange)
{
  const Grid g({5, 5, 5}, {0, 0, 0}, {0.5, 0.5, 0.5}, {false, false, false});
  Block b = Block::whole(g, {{3, 3, 3}});
  LocalHaloExchange halo(b);
  MappingParams m;
  m.kind = Mapping::Kernel;
  m.sigma = 0.07;
  const double xs[3][3] = {{0.11, 0.27, 0.31}, {0.02, 0.49, 0.25}, {0.4, 0.1, 0.05}};
  const double K[3] = {2.0, 0.5, 7.0};
  const double vv[3][3] = {{1, 0, -1}, {0.5, 0.25, 0}, {0, 0, 3}};
  const double *v[3] = {vv[0], vv[1], vv[2]};
  ParticleFields f;
  f.begin(b.size(), 1, 3);
  for (int i = 0; i < 3; i++) {
    std::vector<CellWeight> w;
    std::size_t bad;
    const double semi[3] = {0.01, 0.01, 0.01};
    ASSERT_TRUE(map_to_block(g, b, m, xs[i], semi, kIdentity, w, bad));
    f.add({0, 1e-6, 0.02, 0.02}, w);
  }
  f.finish();
  std::vector<double> beta(b.size(), 99.0);
  std::array<std::vector<double>, 3> src;
  for (auto &s : src) s.assign(b.size(), 99.0);
  f.deposit_coefficients(3, K, v, g.cell_volume(), beta, src);
  halo.reverse({&beta, &src[0], &src[1], &src[2]});
  EXPECT_NEAR(total(b, beta) * g.cell_volume(), 9.5, 1e-12);
  for (int m2 = 0; m2 < 3; m2++)
    EXPECT_NEAR(total(b, src[m2]) * g.cell_volume(), K[0] * vv[0][m2] + K[1] * vv[1][m2] + K[2] * vv[2][m2], 1e-12);
}

TEST(ParticleFields, CachedWeightsAndSkippedParticles)
{
  const Grid g({2, 2, 2}, {0, 0, 0}, {1, 1, 1}, {false, false, false});
  const Block b = Block::whole(g);
  ParticleFields f;
  f.begin(b.size(), 1, 3);
  f.skip();
  f.add({0, 0.1, 0.5, 0.5}, {{b.local(1, 1, 1), 1.0}});
  f.finish();  // the third particle deposits nothing
  const CellWeight *w;
  std::size_t n;
  ASSERT_TRUE(f.weights(0, w, n));
  EXPECT_EQ(n, 0u);
  ASSERT_TRUE(f.weights(1, w, n));
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(w[0].cell, b.local(1, 1, 1));
  ASSERT_TRUE(f.weights(2, w, n));
  EXPECT_EQ(n, 0u);
  EXPECT_FALSE(f.weights(3, w, n));  // not in the last deposit
}

TEST(ParticleFields, ParticleBeyondTheHaloIsReported)
{
  const Grid g({8, 2, 2}, {0, 0, 0}, {0.8, 0.2, 0.2}, {false, false, false});
  CellBox own;
  own.lo = {0, 0, 0};
  own.hi = {4, 2, 2};
  const Block b(g, own, {{1, 1, 1}});
  MappingParams m;  // centre
  const double x[3] = {0.75, 0.05, 0.05}, semi[3] = {0.01, 0.01, 0.01};
  std::vector<CellWeight> w;
  std::size_t bad = 0;
  EXPECT_FALSE(map_to_block(g, b, m, x, semi, kIdentity, w, bad));
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(bad, g.index(7, 0, 0));
}

// The kernel's separable path of map_to_block against the definition: map_particle's global cells and
// weights, each cell turned into the block's local index by local_of_global. A rank block in the middle
// of a grid with a periodic x, walls in y and z, particles near the walls (mirrored weights), across the
// periodic seam and in the interior; equal to the bit.
TEST(ParticleFields, KernelFastPathGivesTheCellsAndWeightsOfTheDefinition)
{
  const Grid g({12, 6, 20}, {0, 0, 0}, {0.12, 0.06, 0.2}, {true, false, false});
  CellBox own;
  own.lo = {0, 0, 5};
  own.hi = {6, 6, 15};
  const Block b(g, own, {{4, 4, 4}});
  MappingParams m;
  m.kind = Mapping::Kernel;
  m.sigma = 0.011;
  const double semi[3] = {0.002, 0.002, 0.002};
  const double xs[][3] = {{0.003, 0.004, 0.09}, {0.059, 0.03, 0.1}, {0.001, 0.058, 0.13}, {0.03, 0.03, 0.07}};
  for (const auto &x : xs) {
    std::vector<CellWeight> fast, ref;
    std::size_t bad = 0;
    ASSERT_TRUE(map_to_block(g, b, m, x, semi, kIdentity, fast, bad));
    map_particle(g, m, x, semi, kIdentity, ref);
    ASSERT_EQ(fast.size(), ref.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < ref.size(); k++) {
      std::size_t local = 0;
      ASSERT_TRUE(b.local_of_global(ref[k].cell, local));
      EXPECT_EQ(fast[k].cell, local);
      EXPECT_EQ(fast[k].w, ref[k].w);  // the same operations: bit-equal
      sum += fast[k].w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
  // beyond the halo: the same cell is reported as by the definition (the first one outside)
  const double far[3] = {0.03, 0.03, 0.04};
  std::vector<CellWeight> w;
  std::size_t bad = 0;
  EXPECT_FALSE(map_to_block(g, b, m, far, semi, kIdentity, w, bad));
  std::vector<CellWeight> ref;
  map_particle(g, m, far, semi, kIdentity, ref);
  std::size_t first_out = 0, local = 0;
  for (const auto &cw : ref)
    if (!b.local_of_global(cw.cell, local)) {
      first_out = cw.cell;
      break;
    }
  EXPECT_EQ(bad, first_out);
}

TEST(ParticleFields, AutoKernelWidthIsTheSmallestEdgeOfTheResolvedDirections)
{
  // edges 3 mm (x, 8 cells), 7.2 mm (y, one cell: the slot thickness), 3 mm (z, 50 cells)
  EXPECT_DOUBLE_EQ(auto_kernel_sigma(Grid({8, 1, 50}, {0, 0, 0}, {0.024, 0.0072, 0.15}, {false, true, false})), 0.003);
  // anisotropic cells (the thesis Ch. 4 grid): x 14.1 mm, z 13.9 mm -> z; y (38.1 mm, one cell) is ignored
  EXPECT_DOUBLE_EQ(auto_kernel_sigma(Grid({9, 1, 216}, {0, 0, 0}, {0.127, 0.0381, 3.0}, {false, true, false})),
                   3.0 / 216);
  // a thin one-cell direction is ignored: y 1 mm with one cell, x 5 mm with 4 cells
  EXPECT_DOUBLE_EQ(auto_kernel_sigma(Grid({4, 1, 2}, {0, 0, 0}, {0.02, 0.001, 0.2}, {false, false, false})), 0.005);
  // every direction one cell: the smallest edge
  EXPECT_DOUBLE_EQ(auto_kernel_sigma(Grid({1, 1, 1}, {0, 0, 0}, {0.3, 0.2, 0.4}, {false, false, false})), 0.2);
}
