// Domain decomposition of the fluid grid; see block.h.
#include "block.h"

#include <algorithm>
#include <stdexcept>

namespace fluidbed::fluid {

Block::Block(const Grid &g, const CellBox &own, std::array<int, 3> halo) : g_(g), own_(own), halo_(halo)
{
  for (int d = 0; d < 3; d++) {
    if (halo_[d] < 1) throw std::invalid_argument("block: halo width must be >= 1");
    if (own_.lo[d] < 0 || own_.hi[d] > g.n[d] || own_.hi[d] < own_.lo[d])
      throw std::invalid_argument("block: owned cells outside the grid");
  }
  stride_[0] = 1;
  stride_[1] = std::size_t(ext_extent(0));
  stride_[2] = stride_[1] * std::size_t(ext_extent(1));
  size_ = stride_[2] * std::size_t(ext_extent(2));
  owned_list_.reserve(own_.count());
  for (int k = own_.lo[2]; k < own_.hi[2]; k++)
    for (int j = own_.lo[1]; j < own_.hi[1]; j++)
      for (int i = own_.lo[0]; i < own_.hi[0]; i++) owned_list_.push_back(local(i, j, k));
}

Block Block::whole(const Grid &g, std::array<int, 3> halo)
{
  CellBox b;
  b.hi = g.n;
  return Block(g, b, halo);
}

void Block::coords(std::size_t c, int ijk[3]) const
{
  ijk[2] = int(c / stride_[2]) + ext_lo(2);
  c %= stride_[2];
  ijk[1] = int(c / stride_[1]) + ext_lo(1);
  ijk[0] = int(c % stride_[1]) + ext_lo(0);
}

int Block::wrap(int d, int q) const
{
  const int n = g_.n[d];
  if (q >= 0 && q < n) return q;
  if (!g_.periodic[d]) return -1;
  q %= n;
  return q < 0 ? q + n : q;
}

bool Block::local_coord(int d, int q, int &u) const
{
  const int lo = ext_lo(d), hi = lo + ext_extent(d);
  int x = q;
  if (g_.periodic[d]) {
    // the owned image if owned, else the first image inside the ext box
    if (!(x >= own_.lo[d] && x < own_.hi[d])) {
      const int n = g_.n[d];
      x = lo + (((x - lo) % n) + n) % n;
    }
  }
  if (x < lo || x >= hi) return false;
  u = x;
  return true;
}

bool Block::local_of_global(std::size_t gc, std::size_t &out) const
{
  const std::size_t nxy = std::size_t(g_.n[0]) * g_.n[1];
  const int q[3] = {int(gc % g_.n[0]), int((gc % nxy) / g_.n[0]), int(gc / nxy)};
  int u[3];
  for (int d = 0; d < 3; d++)
    if (!local_coord(d, q[d], u[d])) return false;
  out = local(u[0], u[1], u[2]);
  return true;
}

void Block::pack_owned(const std::vector<double> &field, double *packed) const
{
  for (std::size_t m = 0; m < owned_list_.size(); m++) packed[m] = field[owned_list_[m]];
}

void Block::extract(const double *global, std::vector<double> &field) const
{
  field.assign(size_, 0.0);
  for (std::size_t c = 0; c < size_; c++) {
    int ijk[3];
    coords(c, ijk);
    int w[3];
    bool ok = true;
    for (int d = 0; d < 3 && ok; d++) ok = (w[d] = wrap(d, ijk[d])) >= 0;
    if (ok) field[c] = global[g_.index(w[0], w[1], w[2])];
  }
}

/* ---------------------------------------------------------------------- */

namespace {

bool in_box(const CellBox &b, const int q[3])
{
  return q[0] >= b.lo[0] && q[0] < b.hi[0] && q[1] >= b.lo[1] && q[1] < b.hi[1] && q[2] >= b.lo[2] &&
         q[2] < b.hi[2];
}

// Enumerate the ghost cells of rank r within `width` of its owned box, in its local order: f(local index in
// r's block, wrapped global coordinates).
template <class F>
void for_each_ghost(const Block &blk, int width, F &&f)
{
  const CellBox &own = blk.owned();
  int lo[3], hi[3];
  for (int d = 0; d < 3; d++) {
    const int w = std::min(width, blk.halo()[d]);
    lo[d] = own.lo[d] - w;
    hi[d] = own.hi[d] + w;
  }
  for (int k = lo[2]; k < hi[2]; k++)
    for (int j = lo[1]; j < hi[1]; j++)
      for (int i = lo[0]; i < hi[0]; i++) {
        if (blk.owns(i, j, k)) continue;
        int w[3] = {blk.wrap(0, i), blk.wrap(1, j), blk.wrap(2, k)};
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;  // beyond a wall, inlet or outlet
        f(blk.local(i, j, k), w);
      }
}

// could r's ghost region (any periodic image) overlap the box `mine`?
bool may_overlap(const Grid &g, const Block &r, const CellBox &mine, int width)
{
  if (mine.empty()) return false;
  for (int d = 0; d < 3; d++) {
    const int w = std::min(width, r.halo()[d]);
    const int lo = r.owned().lo[d] - w, hi = r.owned().hi[d] + w;
    bool any = false;
    const int n = g.n[d];
    const int shifts = g.periodic[d] ? 1 + (hi - lo) / n + 1 : 0;
    for (int s = -shifts; s <= shifts && !any; s++) {
      const int a = lo + s * n, b = hi + s * n;
      any = a < mine.hi[d] && b > mine.lo[d];
    }
    if (!any) return false;
  }
  return true;
}

}  // namespace

HaloPattern build_halo_pattern(const Grid &g, const std::vector<CellBox> &boxes, int me,
                               std::array<int, 3> halo, int width)
{
  const int nr = int(boxes.size());
  if (me < 0 || me >= nr) throw std::invalid_argument("halo pattern: rank out of range");
  std::size_t total = 0;
  for (const CellBox &b : boxes) total += b.count();
  if (total != g.ncells()) throw std::invalid_argument("halo pattern: the owned boxes do not tile the grid");
  std::vector<Block> blocks;
  blocks.reserve(nr);
  for (const CellBox &b : boxes) blocks.emplace_back(g, b, halo);

  int last = 0;
  auto owner = [&](const int w[3]) {
    if (in_box(boxes[last], w)) return last;
    for (int r = 0; r < nr; r++)
      if (in_box(boxes[r], w)) return last = r;
    throw std::logic_error("halo pattern: a cell has no owner");
  };

  std::vector<HaloPeer> peers(nr);
  for (int r = 0; r < nr; r++) peers[r].rank = r;
  // receiving: my ghosts, from their owners
  for_each_ghost(blocks[me], width, [&](std::size_t c, const int w[3]) { peers[owner(w)].recv.push_back(c); });
  // sending: the ghosts of every rank whose ghost region reaches my cells, in that rank's order
  const Block &mine = blocks[me];
  for (int r = 0; r < nr; r++) {
    if (!may_overlap(g, blocks[r], boxes[me], width)) continue;
    for_each_ghost(blocks[r], width, [&](std::size_t, const int w[3]) {
      if (in_box(boxes[me], w)) peers[r].send.push_back(mine.local(w[0], w[1], w[2]));
    });
  }
  HaloPattern pat;
  for (HaloPeer &p : peers)
    if (!p.send.empty() || !p.recv.empty()) pat.peers.push_back(std::move(p));
  return pat;
}

/* ---------------------------------------------------------------------- */

void HaloExchange::transfer_self(const HaloPeer &peer, const std::vector<std::vector<double> *> &fields,
                                 bool reverse)
{
  // with one rank, send[m] (owned) and recv[m] (ghost) are images of the same cell
  for (std::vector<double> *f : fields) {
    double *v = f->data();
    if (reverse)
      for (std::size_t m = 0; m < peer.recv.size(); m++) v[peer.send[m]] += v[peer.recv[m]];
    else
      for (std::size_t m = 0; m < peer.recv.size(); m++) v[peer.recv[m]] = v[peer.send[m]];
  }
}

LocalHaloExchange::LocalHaloExchange(const Block &b)
{
  const std::vector<CellBox> boxes{b.owned()};
  int wmax = std::max(b.halo()[0], std::max(b.halo()[1], b.halo()[2]));
  narrow_ = build_halo_pattern(b.grid(), boxes, 0, b.halo(), 1);
  wide_ = build_halo_pattern(b.grid(), boxes, 0, b.halo(), wmax);
}

void LocalHaloExchange::transfer(const HaloPattern &pat, const std::vector<std::vector<double> *> &fields,
                                 bool reverse)
{
  for (const HaloPeer &p : pat.peers) transfer_self(p, fields, reverse);
}

}  // namespace fluidbed::fluid
