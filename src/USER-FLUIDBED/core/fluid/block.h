// Domain decomposition of the fluid grid of USER-FLUIDBED (plain C++, no LAMMPS or MPI headers).
//
// Every rank owns a box of cells [lo, hi) of the global grid (in LAMMPS: the cells whose centres lie in
// the rank's subdomain; a box may be empty when a rank's subdomain holds no cell centre) and stores its
// fields on the owned box extended by a halo of ghost cells on every side ("ext box"). Ghost cells hold
// copies of the values owned by other ranks (or, through a periodic boundary, by the rank itself):
//   forward exchange  owner -> ghosts (before a stencil reads a neighbour, before particles interpolate)
//   reverse exchange  ghosts -> owner, summed (particles deposit into ghost cells near their subdomain)
// Which ghost cell is filled from which rank is a HaloPattern, computed by every rank from the list of
// all ranks' owned boxes alone (no handshake): a sender and a receiver enumerate the receiver's ext box in
// the same order. HaloExchange moves the values; LocalHaloExchange does it for a single rank (tests, tools),
// the LAMMPS adapter supplies an MPI one.
#pragma once

#include "grid.h"

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace fluidbed::fluid {

// An owned box of cells [lo, hi) in global cell coordinates.
struct CellBox {
  std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
  bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
  std::size_t count() const
  {
    return empty() ? 0 : std::size_t(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
  bool operator==(const CellBox &o) const { return lo == o.lo && hi == o.hi; }
};

class Block {
 public:
  Block() = default;
  // own: the owned cells; halo: ghost layers per direction (>= 1)
  Block(const Grid &g, const CellBox &own, std::array<int, 3> halo);
  // one rank owning the whole grid
  static Block whole(const Grid &g, std::array<int, 3> halo = {{1, 1, 1}});

  const Grid &grid() const { return g_; }
  const CellBox &owned() const { return own_; }
  const std::array<int, 3> &halo() const { return halo_; }
  std::size_t size() const { return size_; }  // cells of the ext box
  std::size_t nowned() const { return own_.count(); }
  std::size_t stride(int d) const { return stride_[d]; }
  int ext_lo(int d) const { return own_.lo[d] - halo_[d]; }
  int ext_extent(int d) const { return own_.hi[d] - own_.lo[d] + 2 * halo_[d]; }

  // local (ext-box) index of the cell with unwrapped global coordinates (i, j, k) inside the ext box
  std::size_t local(int i, int j, int k) const
  {
    return std::size_t(i - ext_lo(0)) + stride_[1] * std::size_t(j - ext_lo(1)) +
           stride_[2] * std::size_t(k - ext_lo(2));
  }
  // unwrapped global coordinates of local index c
  void coords(std::size_t c, int ijk[3]) const;
  bool owns(int i, int j, int k) const
  {
    return i >= own_.lo[0] && i < own_.hi[0] && j >= own_.lo[1] && j < own_.hi[1] && k >= own_.lo[2] &&
           k < own_.hi[2];
  }
  // Local index of global cell (linear global index, as from the mapping kernels, periodic directions
  // already wrapped): the image inside the ext box (the owned one if owned). False if no image is inside.
  bool local_of_global(std::size_t global_cell, std::size_t &out) const;
  // The same along one direction: unwrapped ext-box coordinate u of wrapped global coordinate q along d
  // (local_of_global is this per direction, combined by local()). False if no image is inside.
  bool local_coord(int d, int q, int &u) const;
  // Wrapped global coordinate of unwrapped coordinate q along d; -1 outside a non-periodic domain.
  int wrap(int d, int q) const;
  // Local indices of the owned cells, in lexicographic (x fastest) order.
  const std::vector<std::size_t> &owned_cells() const { return owned_list_; }

  // Copy the owned cells of a local field into packed (owned-box order) storage and back.
  void pack_owned(const std::vector<double> &field, double *packed) const;
  // Fill every cell of the ext box that exists in the global grid from a global field (linear global
  // index); cells outside a non-periodic domain are set to 0.
  void extract(const double *global, std::vector<double> &field) const;

 private:
  Grid g_;
  CellBox own_;
  std::array<int, 3> halo_{{1, 1, 1}};
  std::array<std::size_t, 3> stride_{{1, 1, 1}};
  std::size_t size_ = 0;
  std::vector<std::size_t> owned_list_;
};

// Messages of one rank to and from one peer: values of the owned cells send[] go to the peer, the ghost
// cells recv[] are filled from it (forward); the reverse exchange goes the other way, summed.
struct HaloPeer {
  int rank = 0;
  std::vector<std::size_t> send, recv;
};
struct HaloPattern {
  std::vector<HaloPeer> peers;  // sorted by rank; the rank itself when a periodic image is its own cell
};

// Pattern of rank `me` for ghost cells within `width` cells of the owned box (width <= halo). boxes: the
// owned boxes of all ranks (they must tile the grid); halo: the common halo width of all ranks.
HaloPattern build_halo_pattern(const Grid &g, const std::vector<CellBox> &boxes, int me,
                               std::array<int, 3> halo, int width);

// Moves ghost values and reduces scalars across the ranks sharing one grid.
class HaloExchange {
 public:
  virtual ~HaloExchange() = default;
  // forward: ghosts within one cell of the owned box (narrow, for stencils) or the whole halo (wide)
  void forward(const std::vector<std::vector<double> *> &fields, bool wide = false)
  {
    transfer(wide ? wide_ : narrow_, fields, false);
  }
  // reverse: every ghost value of the whole halo added to its owner; the ghosts keep their values
  void reverse(const std::vector<std::vector<double> *> &fields) { transfer(wide_, fields, true); }
  virtual void sum(double *v, int n) = 0;
  virtual void max(double *v, int n) = 0;
  double sum(double v)
  {
    sum(&v, 1);
    return v;
  }
  double max(double v)
  {
    max(&v, 1);
    return v;
  }
  virtual int nranks() const = 0;
  virtual int rank() const = 0;

 protected:
  HaloPattern narrow_, wide_;
  // move the values of the pattern's cells; reverse: recv -> send side, added
  virtual void transfer(const HaloPattern &pat, const std::vector<std::vector<double> *> &fields,
                        bool reverse) = 0;
  // the part of a transfer that stays on this rank (periodic self-images)
  static void transfer_self(const HaloPeer &peer, const std::vector<std::vector<double> *> &fields,
                            bool reverse);
};

// A single rank owning the whole grid.
class LocalHaloExchange : public HaloExchange {
 public:
  explicit LocalHaloExchange(const Block &b);
  void sum(double *, int) override {}
  void max(double *, int) override {}
  int nranks() const override { return 1; }
  int rank() const override { return 0; }

 protected:
  void transfer(const HaloPattern &pat, const std::vector<std::vector<double> *> &fields, bool reverse) override;
};

}  // namespace fluidbed::fluid
