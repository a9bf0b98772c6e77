// The fluid grid over the particles' subdomains (core/fluid/grid_decomposition.h):
//  - the owned boxes of subdomains cut at arbitrary coordinates tile the grid (every cell owned once), and
//    a cell belongs to the subdomain that holds its centre;
//  - the mapping halo is 1 + ceil(reach / h) with the reach of each mapping, and only cut directions keep it;
//  - owned values packed per rank (Block::pack_owned) come back in the whole-grid order.
#include "fluid/grid_decomposition.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fluidbed::fluid;

TEST(GridDecomposition, OwnedBoxesTileTheGrid)
{
  const Grid g({7, 5, 6}, {0.0, 0.0, 0.1}, {0.7, 0.5, 0.7}, {true, false, false});
  // subdomains: x cut at 0.23 and 0.5 (3 ranks), y at 0.25 (2 ranks); z spans a larger box than the grid
  const double xc[4] = {0.0, 0.23, 0.5, 0.7}, yc[3] = {0.0, 0.25, 0.5}, zc[2] = {0.0, 0.8};
  std::vector<int> owner(g.ncells(), -1);
  int rank = 0;
  for (int jy = 0; jy < 2; jy++)
    for (int ix = 0; ix < 3; ix++, rank++) {
      const double lo[3] = {xc[ix], yc[jy], zc[0]}, hi[3] = {xc[ix + 1], yc[jy + 1], zc[1]};
      const bool first[3] = {ix == 0, jy == 0, true}, last[3] = {ix == 2, jy == 1, true};
      const CellBox b = owned_box(g, lo, hi, first, last);
      for (int k = b.lo[2]; k < b.hi[2]; k++)
        for (int j = b.lo[1]; j < b.hi[1]; j++)
          for (int i = b.lo[0]; i < b.hi[0]; i++) {
            EXPECT_EQ(owner[g.index(i, j, k)], -1) << "cell owned twice";
            owner[g.index(i, j, k)] = rank;
            const double x = g.centre(0, i), y = g.centre(1, j);
            EXPECT_TRUE(x >= lo[0] && x < hi[0] && y >= lo[1] && y < hi[1]) << "centre outside the subdomain";
          }
    }
  for (int o : owner) EXPECT_GE(o, 0) << "cell without owner";
}

TEST(GridDecomposition, MappingHaloAndUncutDirections)
{
  const Grid g({10, 10, 20}, {0, 0, 0}, {0.1, 0.2, 0.2}, {false, false, false});  // h = 0.01, 0.02, 0.01
  MappingParams centre, divided, kernel;
  divided.kind = Mapping::Divided;
  kernel.kind = Mapping::Kernel;
  kernel.sigma = 0.011;  // reach 3 sigma = 0.033
  EXPECT_EQ(mapping_halo(g, centre, 0.5, 0.004), (std::array<int, 3>{{2, 2, 2}}));
  EXPECT_EQ(mapping_halo(g, divided, 0.015, 0.004), (std::array<int, 3>{{3, 2, 3}}));  // reach 0.019
  EXPECT_EQ(mapping_halo(g, kernel, 0.5, 0.0), (std::array<int, 3>{{5, 3, 5}}));       // reach 0.033
  CellBox a, b;
  a.lo = {0, 0, 0};
  a.hi = {10, 10, 8};
  b.lo = {0, 0, 8};
  b.hi = {10, 10, 20};
  EXPECT_EQ(trim_uncut_halo(g, {a, b}, {{5, 3, 5}}), (std::array<int, 3>{{1, 1, 5}}));
}

TEST(GridDecomposition, OwnedValuesInTheWholeGridOrder)
{
  const Grid g({4, 3, 5}, {0, 0, 0}, {1, 1, 1}, {false, true, false});
  std::vector<CellBox> boxes(3);
  boxes[0].lo = {0, 0, 0}, boxes[0].hi = {3, 3, 2};
  boxes[1].lo = {3, 0, 0}, boxes[1].hi = {4, 3, 2};
  boxes[2].lo = {0, 0, 2}, boxes[2].hi = {4, 3, 5};
  // two fields with known global values f0 = index, f1 = -2 index
  std::vector<double> concatenated;
  for (const CellBox &box : boxes) {
    const Block blk(g, box, {{1, 1, 1}});
    std::vector<double> f0(blk.size(), 0.0), f1(blk.size(), 0.0);
    for (std::size_t c : blk.owned_cells()) {
      int ijk[3];
      blk.coords(c, ijk);
      f0[c] = double(g.index(ijk[0], ijk[1], ijk[2]));
      f1[c] = -2.0 * f0[c];
    }
    std::vector<double> packed(2 * blk.nowned());
    blk.pack_owned(f0, packed.data());
    blk.pack_owned(f1, packed.data() + blk.nowned());
    concatenated.insert(concatenated.end(), packed.begin(), packed.end());
  }
  const std::vector<double> global = owned_to_global(g, boxes, concatenated.data(), 2);
  ASSERT_EQ(global.size(), 2 * g.ncells());
  for (std::size_t c = 0; c < g.ncells(); c++) {
    EXPECT_EQ(global[c], double(c));
    EXPECT_EQ(global[g.ncells() + c], -2.0 * double(c));
  }
}
