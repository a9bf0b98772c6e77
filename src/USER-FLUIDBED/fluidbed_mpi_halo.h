/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: the MPI transport of the fluid grid's halo exchanges (core/fluid/block.h). One message
   per peer and exchange (all fields packed together), non-blocking point-to-point; the rank's own
   periodic images are copied in place. Reductions are MPI_Allreduce on the fix's communicator.
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_MPI_HALO_H
#define LMP_FLUIDBED_MPI_HALO_H

#include "fluid/block.h"

#include <mpi.h>

#include <vector>

namespace LAMMPS_NS {

class FluidbedMpiHalo : public fluidbed::fluid::HaloExchange {
 public:
  // boxes: the owned boxes of all ranks of comm (index = rank); throws std::invalid_argument if they do
  // not tile the grid
  FluidbedMpiHalo(const fluidbed::fluid::Block &mine, const std::vector<fluidbed::fluid::CellBox> &boxes,
                  MPI_Comm comm);
  void sum(double *v, int n) override;
  void max(double *v, int n) override;
  int nranks() const override { return nranks_; }
  int rank() const override { return me_; }

 protected:
  void transfer(const fluidbed::fluid::HaloPattern &pat, const std::vector<std::vector<double> *> &fields,
                bool reverse) override;

 private:
  MPI_Comm comm_;
  int me_, nranks_;
  std::vector<std::vector<double>> sendbuf_, recvbuf_;
  std::vector<MPI_Request> requests_;
};

}    // namespace LAMMPS_NS

#endif
