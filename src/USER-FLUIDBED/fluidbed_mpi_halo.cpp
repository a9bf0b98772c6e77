/* ----------------------------------------------------------------------
   USER-FLUIDBED: MPI transport of the fluid grid's halo exchanges (see fluidbed_mpi_halo.h)
------------------------------------------------------------------------- */

#include "fluidbed_mpi_halo.h"

#include <algorithm>

using namespace LAMMPS_NS;
namespace fl = fluidbed::fluid;

FluidbedMpiHalo::FluidbedMpiHalo(const fl::Block &mine, const std::vector<fl::CellBox> &boxes, MPI_Comm comm) :
    comm_(comm)
{
  MPI_Comm_rank(comm_, &me_);
  MPI_Comm_size(comm_, &nranks_);
  const auto &h = mine.halo();
  const int wmax = std::max(h[0], std::max(h[1], h[2]));
  narrow_ = fl::build_halo_pattern(mine.grid(), boxes, me_, h, 1);
  wide_ = fl::build_halo_pattern(mine.grid(), boxes, me_, h, wmax);
}

void FluidbedMpiHalo::sum(double *v, int n)
{
  if (nranks_ > 1 && n > 0) MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_);
}

void FluidbedMpiHalo::max(double *v, int n)
{
  if (nranks_ > 1 && n > 0) MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_);
}

void FluidbedMpiHalo::transfer(const fl::HaloPattern &pat, const std::vector<std::vector<double> *> &fields,
                               bool reverse)
{
  const std::size_t nf = fields.size();
  const std::size_t np = pat.peers.size();
  sendbuf_.resize(np);
  recvbuf_.resize(np);
  requests_.clear();
  constexpr int tag = 7101;
  // forward: owned cells (send list) -> the peer's ghosts (its recv list); reverse: my ghosts -> owner
  for (std::size_t q = 0; q < np; q++) {
    const fl::HaloPeer &peer = pat.peers[q];
    if (peer.rank == me_) continue;
    const std::vector<std::size_t> &in = reverse ? peer.send : peer.recv;
    if (in.empty()) continue;
    recvbuf_[q].resize(nf * in.size());
    requests_.emplace_back();
    MPI_Irecv(recvbuf_[q].data(), int(recvbuf_[q].size()), MPI_DOUBLE, peer.rank, tag, comm_, &requests_.back());
  }
  for (std::size_t q = 0; q < np; q++) {
    const fl::HaloPeer &peer = pat.peers[q];
    if (peer.rank == me_) continue;
    const std::vector<std::size_t> &out = reverse ? peer.recv : peer.send;
    if (out.empty()) continue;
    std::vector<double> &buf = sendbuf_[q];
    buf.resize(nf * out.size());
    std::size_t m = 0;
    for (const std::vector<double> *f : fields)
      for (std::size_t c : out) buf[m++] = (*f)[c];
    requests_.emplace_back();
    MPI_Isend(buf.data(), int(buf.size()), MPI_DOUBLE, peer.rank, tag, comm_, &requests_.back());
  }
  for (const fl::HaloPeer &peer : pat.peers)
    if (peer.rank == me_) transfer_self(peer, fields, reverse);
  if (!requests_.empty()) MPI_Waitall(int(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (std::size_t q = 0; q < np; q++) {
    const fl::HaloPeer &peer = pat.peers[q];
    if (peer.rank == me_) continue;
    const std::vector<std::size_t> &in = reverse ? peer.send : peer.recv;
    if (in.empty()) continue;
    const std::vector<double> &buf = recvbuf_[q];
    std::size_t m = 0;
    for (std::vector<double> *f : fields) {
      double *v = f->data();
      if (reverse)
        for (std::size_t c : in) v[c] += buf[m++];
      else
        for (std::size_t c : in) v[c] = buf[m++];
    }
  }
}
