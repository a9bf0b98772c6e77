// Domain decomposition of the fluid grid (core/fluid/block.h): the halo patterns of several ranks are built
// independently and then executed in one process (each rank's send list paired with its peer's receive list),
// against a brute-force reference: after a forward exchange every ghost cell holds the value of the cell it
// images (periodic wrap included); after a reverse exchange every owned cell has received exactly one
// contribution per ghost image of it on any rank. Decompositions include uneven boxes, ranks that own no
// cell, a single periodic cell and halos wider than a neighbour's box.
#include "fluid/block.h"
#include "fluid/fluid_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace fluidbed::fluid;

namespace {

// split n cells among p ranks at the given cut positions
std::vector<CellBox> tensor_boxes(const Grid &g, const std::array<std::vector<int>, 3> &cuts)
{
  std::vector<CellBox> boxes;
  for (std::size_t k = 0; k + 1 < cuts[2].size(); k++)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); j++)
      for (std::size_t i = 0; i + 1 < cuts[0].size(); i++) {
        CellBox b;
        b.lo = {cuts[0][i], cuts[1][j], cuts[2][k]};
        b.hi = {cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]};
        boxes.push_back(b);
      }
  (void) g;
  return boxes;
}

double value_of(const Grid &g, int i, int j, int k) { return 1.0 + double(g.index(i, j, k)); }

// run one exchange over all ranks; reverse: add ghosts into owners
void execute(const std::vector<HaloPattern> &pats, std::vector<std::vector<double>> &fields, bool reverse)
{
  const int nr = int(pats.size());
  std::vector<std::vector<double>> before = fields;
  for (int r = 0; r < nr; r++)
    for (const HaloPeer &peer : pats[r].peers) {
      // the matching entry of the peer
      const HaloPeer *other = nullptr;
      for (const HaloPeer &q : pats[peer.rank].peers)
        if (q.rank == r) other = &q;
      ASSERT_NE(other, nullptr);
      ASSERT_EQ(peer.recv.size(), other->send.size()) << "rank " << r << " from " << peer.rank;
      for (std::size_t m = 0; m < peer.recv.size(); m++) {
        if (reverse) fields[peer.rank][other->send[m]] += before[r][peer.recv[m]];
        else fields[r][peer.recv[m]] = before[peer.rank][other->send[m]];
      }
    }
}

void check_decomposition(const Grid &g, const std::vector<CellBox> &boxes, std::array<int, 3> halo)
{
  const int nr = int(boxes.size());
  std::vector<Block> blocks;
  for (const CellBox &b : boxes) blocks.emplace_back(g, b, halo);
  const int wmax = std::max(halo[0], std::max(halo[1], halo[2]));
  for (int width : {1, wmax}) {
    std::vector<HaloPattern> pats;
    for (int r = 0; r < nr; r++) pats.push_back(build_halo_pattern(g, boxes, r, halo, width));
    // forward: ghosts get the owner's value
    std::vector<std::vector<double>> f(nr);
    for (int r = 0; r < nr; r++) {
      f[r].assign(blocks[r].size(), -1.0);
      for (std::size_t c : blocks[r].owned_cells()) {
        int q[3];
        blocks[r].coords(c, q);
        f[r][c] = value_of(g, q[0], q[1], q[2]);
      }
    }
    execute(pats, f, false);
    std::map<std::size_t, int> images;  // global cell -> number of ghost images within width
    for (int r = 0; r < nr; r++) {
      const Block &b = blocks[r];
      for (std::size_t c = 0; c < b.size(); c++) {
        int q[3], w[3];
        b.coords(c, q);
        bool exists = true, near = true;
        for (int d = 0; d < 3; d++) {
          w[d] = b.wrap(d, q[d]);
          exists = exists && w[d] >= 0;
          const int lim = std::min(width, halo[d]);
          near = near && q[d] >= b.owned().lo[d] - lim && q[d] < b.owned().hi[d] + lim;
        }
        if (b.owns(q[0], q[1], q[2])) continue;
        if (exists && near) {
          EXPECT_EQ(f[r][c], value_of(g, w[0], w[1], w[2])) << "rank " << r << " ghost " << q[0] << "," << q[1]
                                                            << "," << q[2] << " width " << width;
          images[g.index(w[0], w[1], w[2])]++;
        } else {
          EXPECT_EQ(f[r][c], -1.0) << "rank " << r << " cell outside the pattern was written";
        }
      }
    }
    // reverse: every ghost image contributes 1 to its owner
    for (int r = 0; r < nr; r++) {
      const Block &b = blocks[r];
      for (std::size_t c = 0; c < b.size(); c++) {
        int q[3];
        b.coords(c, q);
        f[r][c] = b.owns(q[0], q[1], q[2]) ? 0.0 : 1.0;
      }
    }
    execute(pats, f, true);
    for (int r = 0; r < nr; r++)
      for (std::size_t c : blocks[r].owned_cells()) {
        int q[3];
        blocks[r].coords(c, q);
        const std::size_t gc = g.index(q[0], q[1], q[2]);
        EXPECT_EQ(f[r][c], double(images.count(gc) ? images[gc] : 0)) << "owned cell " << gc << " width " << width;
      }
  }
}

}  // namespace

TEST(FluidBlock, LocalIndexRoundTripAndPeriodicImages)
{
  Grid g({6, 1, 5}, {0, 0, 0}, {0.06, 0.01, 0.05}, {true, true, false});
  CellBox own;
  own.lo = {2, 0, 1};
  own.hi = {4, 1, 3};
  Block b(g, own, {2, 1, 1});
  EXPECT_EQ(b.size(), std::size_t(6 * 3 * 4));
  EXPECT_EQ(b.nowned(), 4u);
  for (std::size_t c = 0; c < b.size(); c++) {
    int q[3];
    b.coords(c, q);
    EXPECT_EQ(b.local(q[0], q[1], q[2]), c);
  }
  std::size_t l;
  // owned cell: its owned image
  ASSERT_TRUE(b.local_of_global(g.index(3, 0, 2), l));
  EXPECT_EQ(l, b.local(3, 0, 2));
  // x = 5 is a ghost at 5 (inside [0, 6) of the ext box) - the first image
  ASSERT_TRUE(b.local_of_global(g.index(5, 0, 1), l));
  EXPECT_EQ(l, b.local(5, 0, 1));
  // x = 0 is the ghost at 0; z = 4 is beyond the ext box [0, 4)
  ASSERT_TRUE(b.local_of_global(g.index(0, 0, 0), l));
  EXPECT_FALSE(b.local_of_global(g.index(0, 0, 4), l));
  EXPECT_EQ(b.wrap(0, -1), 5);
  EXPECT_EQ(b.wrap(2, -1), -1);
  EXPECT_THROW(Block(g, own, {0, 1, 1}), std::invalid_argument);
}

TEST(FluidBlock, SingleRankPeriodicGhostsAreImages)
{
  Grid g({4, 1, 3}, {0, 0, 0}, {1, 1, 1}, {true, true, false});
  check_decomposition(g, {Block::whole(g).owned()}, {1, 1, 1});
  check_decomposition(g, {Block::whole(g).owned()}, {3, 2, 2});  // halo wider than the grid
}

TEST(FluidBlock, UnevenBoxesWithWallsAndPeriodicSides)
{
  Grid g({7, 3, 5}, {0, 0, 0}, {1, 1, 1}, {true, false, false});
  const auto boxes = tensor_boxes(g, {{{0, 3, 7}, {0, 1, 3}, {0, 2, 5}}});
  ASSERT_EQ(boxes.size(), 8u);
  check_decomposition(g, boxes, {1, 1, 1});
  check_decomposition(g, boxes, {2, 3, 2});  // ghosts reach past the neighbour's box
}

TEST(FluidBlock, RanksWithoutCells)
{
  // thin periodic y with one cell layer on two ranks in y: one of them owns nothing
  Grid g({4, 1, 6}, {0, 0, 0}, {1, 1, 1}, {false, true, false});
  const auto boxes = tensor_boxes(g, {{{0, 2, 4}, {0, 1, 1}, {0, 3, 6}}});
  ASSERT_EQ(boxes.size(), 8u);
  check_decomposition(g, boxes, {1, 1, 1});
  check_decomposition(g, boxes, {2, 2, 2});
  EXPECT_THROW(build_halo_pattern(g, {boxes[0]}, 0, {1, 1, 1}, 1), std::invalid_argument);  // not a tiling
}

TEST(FluidBlock, SolverOnAnOffsetBlockMatchesTheWholeGrid)
{
  // a single rank's block with a wider halo gives the same fluid as the default block
  Grid g({3, 2, 8}, {0, 0, 0}, {0.03, 0.02, 0.08}, {true, false, false});
  FluidParams p;
  p.tol = 1e-13;
  FluidSolver a(g, p);
  Block wide = Block::whole(g, {2, 3, 2});
  FluidSolver b(wide, p, std::make_shared<LocalHaloExchange>(wide));
  std::vector<double> sa(a.block().size(), 0.0), sb(b.block().size(), 0.0);
  for (int k = 0; k < 8; k++)
    for (int j = 0; j < 2; j++)
      for (int i = 0; i < 3; i++) {
        const double v = 1e-7 * (1 + 0.3 * i + 0.2 * j) * std::exp(-0.3 * k);
        sa[a.cell(i, j, k)] = v;
        sb[b.cell(i, j, k)] = v;
      }
  a.set_solids_volume(sa);
  b.set_solids_volume(sb);
  for (std::size_t c : a.block().owned_cells()) a.beta[c] = 2e4;
  for (std::size_t c : b.block().owned_cells()) b.beta[c] = 2e4;
  for (int n = 0; n < 20; n++) {
    a.step(1e-3, 0.004);
    b.step(1e-3, 0.004);
  }
  for (int k = 0; k < 8; k++)
    for (int j = 0; j < 2; j++)
      for (int i = 0; i < 3; i++)
        for (int d = 0; d < 3; d++) {
          EXPECT_NEAR(a.u[d][a.cell(i, j, k)], b.u[d][b.cell(i, j, k)], 1e-12);
          EXPECT_NEAR(a.p[a.cell(i, j, k)], b.p[b.cell(i, j, k)], 1e-9);
        }
}

TEST(FluidBlock, EveryPreconditionerAndDeflationGiveTheSameFluid)
{
  // a porous column with a porosity jump (a bed under a freeboard), walls in x: the pressure system has
  // coefficients that jump by orders of magnitude. Exact (Cholesky) blocks, incomplete Cholesky and
  // Jacobi, each with and without deflation, reach the same solution to the solver tolerance; with
  // deflation the iterative preconditioners need fewer iterations.
  Grid g({6, 1, 60}, {0, 0, 0}, {0.03, 0.005, 0.3}, {false, true, false});
  struct Variant {
    Preconditioner pc;
    int deflation;
  };
  const Variant variants[] = {{Preconditioner::Cholesky, 0}, {Preconditioner::IncompleteCholesky, 0},
                              {Preconditioner::IncompleteCholesky, 16}, {Preconditioner::Jacobi, 0},
                              {Preconditioner::Jacobi, 16}};
  std::vector<std::vector<double>> pressure;
  std::vector<int> iterations;
  for (const Variant &v : variants) {
    FluidParams p;
    p.tol = 1e-12;
    p.precond = v.pc;
    p.deflation = v.deflation;
    FluidSolver s(g, p);
    std::vector<double> solids(s.block().size(), 0.0);
    for (int k = 0; k < 25; k++)
      for (int i = 0; i < 6; i++) solids[s.cell(i, 0, k)] = 0.6 * g.cell_volume() * (1.0 - 0.02 * i);
    s.set_solids_volume(solids);
    for (int k = 0; k < 25; k++)
      for (int i = 0; i < 6; i++) s.beta[s.cell(i, 0, k)] = 3e6;
    StepReport r;
    for (int n = 0; n < 3; n++) r = s.step(1e-3, 0.003);
    EXPECT_TRUE(r.converged);
    iterations.push_back(r.iterations);
    std::vector<double> pr;
    for (std::size_t c : s.block().owned_cells()) pr.push_back(s.p[c]);
    pressure.push_back(pr);
  }
  double pmax = 0.0;
  for (double v : pressure[0]) pmax = std::max(pmax, std::fabs(v));
  ASSERT_GT(pmax, 1.0);
  for (std::size_t k = 1; k < pressure.size(); k++)
    for (std::size_t c = 0; c < pressure[0].size(); c++)
      EXPECT_NEAR(pressure[k][c], pressure[0][c], 1e-9 * pmax) << "variant " << k << " cell " << c;
  EXPECT_LE(iterations[0], 1);               // exact blocks on one rank
  EXPECT_LT(iterations[2], iterations[1]);   // deflation helps incomplete Cholesky
  EXPECT_LT(iterations[4], iterations[3]);   // and Jacobi
  std::printf("iterations: cholesky %d, ic %d, ic+deflation %d, jacobi %d, jacobi+deflation %d\n", iterations[0],
              iterations[1], iterations[2], iterations[3], iterations[4]);
}
