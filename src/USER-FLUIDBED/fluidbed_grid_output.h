/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: the fields of fix fluidbed/cfd as LAMMPS per-grid data (LAMMPS 8 Feb 2023+: Grid3d,
   dump grid, dump grid/vtk, fix ave/grid). See doc/fix_fluidbed_cfd.rst, "Output info".

   Header-only adapter, included by fix_fluidbed_cfd.cpp alone; on LAMMPS without Grid3d (29 Sep 2021)
   it is empty.

   Ownership. The fix owns the cells whose centres lie in a rank's subdomain (core/fluid/
   grid_decomposition.h, owned_box). Grid3d::setup_grid() with its default shift 0.5 (grid point at the
   cell centre) owns the cells whose centre fraction (i + 1/2) / N lies in [split_lo, split_hi) of the box:
   the same rule, but evaluated as a box fraction instead of a coordinate, so the two differ by round-off
   where a cell centre lies exactly on a subdomain boundary (an odd cell count over 2 ranks), and they
   differ widely between a balance command and the next run (the fix moves its cells at init, Grid3d at
   reset_grid). Consumers (dump grid, fix ave/grid) read the Grid3d-owned cells of the brick arrays
   directly, and fix ave/grid partitions its own grid with setup_grid() and reads our arrays over that
   partition, so the arrays must follow setup_grid(): they are allocated on the Grid3d partition and
   filled from the fix's owned cells, directly where the two coincide on every rank (the usual case),
   else through one MPI_Alltoallv of the cells that change rank.
   The Grid3d spans the simulation box, and dump grid/vtk places the cells with the box: the fix refuses
   per-grid output for a fluid grid that is not the box (keyword bounds, shrink-wrapped boundaries).
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_GRID_OUTPUT_H
#define LMP_FLUIDBED_GRID_OUTPUT_H

#include "fluidbed_lammps_compat.h"

#if FLUIDBED_HAVE_GRID3D

#include "fluid/block.h"

#include "comm.h"
#include "grid3d.h"
#include "memory.h"
#include "pointers.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FluidbedGridOutput : protected Pointers {
 public:
  // A named data set: ncol 0 is a per-grid vector, ncol > 0 an array of ncol columns; its values are the
  // fields field .. field + max(ncol, 1) - 1 of the packed layout fill() takes.
  struct DataSet {
    std::string name;
    int ncol;
    int field;
  };

  FluidbedGridOutput(LAMMPS *lmp, const std::array<int, 3> &n, std::vector<DataSet> sets) :
      Pointers(lmp), n_(n), sets_(std::move(sets))
  {
    for (const DataSet &s : sets_) nfields_ = std::max(nfields_, s.field + std::max(s.ncol, 1));
    vec_.assign(sets_.size(), nullptr);
    arr_.assign(sets_.size(), nullptr);
  }
  ~FluidbedGridOutput() override { release(); }
  FluidbedGridOutput(const FluidbedGridOutput &) = delete;
  FluidbedGridOutput &operator=(const FluidbedGridOutput &) = delete;

  const std::vector<DataSet> &sets() const { return sets_; }
  int nfields() const { return nfields_; }
  Grid3d *grid() const { return grid3d_; }
  bool identical() const { return identical_; }
  // owned cells of all ranks that the Grid3d partition gives to another rank than the fix (setup)
  double moved() const { return moved_; }

  int find(const std::string &name, int &ncol) const
  {
    for (std::size_t d = 0; d < sets_.size(); d++)
      if (sets_[d].name == name) {
        ncol = sets_[d].ncol;
        return int(d);
      }
    return -1;
  }
  void *data(int index) const
  {
    if (index < 0 || index >= int(sets_.size())) return nullptr;
    return sets_[index].ncol ? static_cast<void *>(arr_[index]) : static_cast<void *>(vec_[index]);
  }

  // (Collective.) The Grid3d partition of the current LAMMPS decomposition, its arrays, and the plan from
  // the fix's owned boxes (all ranks', as in the fix's halo set-up) to it.
  void setup(const std::vector<fluidbed::fluid::CellBox> &boxes)
  {
    release();
    boxes_ = boxes;
    grid3d_ = new Grid3d(lmp, world, n_[0], n_[1], n_[2]);
    grid3d_->set_distance(0.0);
    int in[6];
    grid3d_->setup_grid(in[0], in[1], in[2], in[3], in[4], in[5], out_[0], out_[1], out_[2], out_[3], out_[4],
                        out_[5]);
    fluidbed::fluid::CellBox g;
    for (int d = 0; d < 3; d++) {
      g.lo[d] = in[2 * d];
      g.hi[d] = std::max(in[2 * d], in[2 * d + 1] + 1);  // inclusive -> half-open; lo > hi: empty
    }
    std::vector<int> mine = {g.lo[0], g.lo[1], g.lo[2], g.hi[0], g.hi[1], g.hi[2]};
    std::vector<int> all(6 * std::size_t(comm->nprocs));
    MPI_Allgather(mine.data(), 6, MPI_INT, all.data(), 6, MPI_INT, world);
    gboxes_.assign(comm->nprocs, fluidbed::fluid::CellBox());
    for (int r = 0; r < comm->nprocs; r++)
      for (int d = 0; d < 3; d++) {
        gboxes_[r].lo[d] = all[6 * r + d];
        gboxes_[r].hi[d] = all[6 * r + 3 + d];
      }
    const fluidbed::fluid::CellBox &own = boxes_[comm->me];
    double here[2] = {double(own.count() - overlap(own, g).count()), same(own, g) ? 0.0 : 1.0}, sum[2];
    MPI_Allreduce(here, sum, 2, MPI_DOUBLE, MPI_SUM, world);
    moved_ = sum[0];
    identical_ = sum[1] == 0.0;
    for (std::size_t d = 0; d < sets_.size(); d++) {
      if (sets_[d].ncol)
        memory->create4d_offset_last(arr_[d], out_[4], out_[5], out_[2], out_[3], out_[0], out_[1], sets_[d].ncol,
                                     "fluidbed/cfd:griddata");
      else
        memory->create3d_offset(vec_[d], out_[4], out_[5], out_[2], out_[3], out_[0], out_[1],
                                "fluidbed/cfd:griddata");
    }
  }

  // (Collective.) packed: nfields() x (this rank's owned cells) values, field-major, in the fix's owned-box
  // order (x fastest, as Block::pack_owned writes them).
  void fill(const double *packed)
  {
    const int me = comm->me, np = comm->nprocs;
    const fluidbed::fluid::CellBox &own = boxes_[me];
    if (identical_) {
      unpack(own, packed);
      return;
    }
    std::vector<int> scount(np), sdispl(np), rcount(np), rdispl(np);
    std::vector<double> send;
    for (int r = 0; r < np; r++) {
      const fluidbed::fluid::CellBox o = overlap(own, gboxes_[r]);
      sdispl[r] = int(send.size());
      const std::size_t no = own.count();
      for (int f = 0; f < nfields_; f++)
        for (int k = o.lo[2]; k < o.hi[2]; k++)
          for (int j = o.lo[1]; j < o.hi[1]; j++)
            for (int i = o.lo[0]; i < o.hi[0]; i++)
              send.push_back(packed[f * no + std::size_t(i - own.lo[0]) +
                                    std::size_t(own.hi[0] - own.lo[0]) *
                                        (std::size_t(j - own.lo[1]) +
                                         std::size_t(own.hi[1] - own.lo[1]) * std::size_t(k - own.lo[2]))]);
      scount[r] = int(send.size()) - sdispl[r];
    }
    int total = 0;
    for (int s = 0; s < np; s++) {
      rcount[s] = int(overlap(boxes_[s], gboxes_[me]).count()) * nfields_;
      rdispl[s] = total;
      total += rcount[s];
    }
    std::vector<double> recv(std::max(total, 1));
    if (send.empty()) send.resize(1);
    MPI_Alltoallv(send.data(), scount.data(), sdispl.data(), MPI_DOUBLE, recv.data(), rcount.data(),
                  rdispl.data(), MPI_DOUBLE, world);
    for (int s = 0; s < np; s++)
      if (rcount[s]) unpack(overlap(boxes_[s], gboxes_[me]), recv.data() + rdispl[s]);
  }

 private:
  std::array<int, 3> n_;
  std::vector<DataSet> sets_;
  int nfields_ = 0;
  Grid3d *grid3d_ = nullptr;
  int out_[6] = {0, -1, 0, -1, 0, -1};  // allocated (Grid3d owned + ghost) extent, inclusive
  std::vector<fluidbed::fluid::CellBox> boxes_, gboxes_;  // all ranks': the fix's owned boxes, Grid3d's
  bool identical_ = false;
  double moved_ = 0.0;
  std::vector<double ***> vec_;
  std::vector<double ****> arr_;

  static bool same(const fluidbed::fluid::CellBox &a, const fluidbed::fluid::CellBox &b)
  {
    return (a.empty() && b.empty()) || a == b;
  }
  static fluidbed::fluid::CellBox overlap(const fluidbed::fluid::CellBox &a, const fluidbed::fluid::CellBox &b)
  {
    fluidbed::fluid::CellBox o;
    for (int d = 0; d < 3; d++) {
      o.lo[d] = std::max(a.lo[d], b.lo[d]);
      o.hi[d] = std::max(o.lo[d], std::min(a.hi[d], b.hi[d]));
    }
    return o;
  }
  // the values of region (inside this rank's Grid3d-owned box), field-major, x fastest, into the arrays
  void unpack(const fluidbed::fluid::CellBox &region, const double *buf)
  {
    const std::size_t nr = region.count();
    if (nr == 0) return;
    for (std::size_t d = 0; d < sets_.size(); d++)
      for (int c = 0; c < std::max(sets_[d].ncol, 1); c++) {
        const double *v = buf + std::size_t(sets_[d].field + c) * nr;
        std::size_t m = 0;
        for (int k = region.lo[2]; k < region.hi[2]; k++)
          for (int j = region.lo[1]; j < region.hi[1]; j++)
            for (int i = region.lo[0]; i < region.hi[0]; i++) {
              if (sets_[d].ncol) arr_[d][k][j][i][c] = v[m++];
              else vec_[d][k][j][i] = v[m++];
            }
      }
  }
  void release()
  {
    for (std::size_t d = 0; d < sets_.size(); d++) {
      memory->destroy4d_offset_last(arr_[d], out_[4], out_[2], out_[0]);
      memory->destroy3d_offset(vec_[d], out_[4], out_[2], out_[0]);
    }
    delete grid3d_;
    grid3d_ = nullptr;
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
