/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.

   compute fluidbed/mixing: Lacey (1954) mixing index of two species by volume fraction with the
   sample weighting of Feng et al. (2004) (thesis Sec. 5.4, Eq. 5-4), a thin adapter over
   core/metrics/lacey_mixing.h. The samples are the bins of a compute chunk/atom bin/2d or bin/3d; the
   per-sample volumes and counts are summed over the ranks with MPI_Allreduce.
   Scalar: M. Vector: p, S^2, S0^2, SR^2, samples used, mean particles per sample, valid.
------------------------------------------------------------------------- */

#include "compute_fluidbed_mixing.h"

#include "atom.h"
#include "compute_chunk_atom.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

// the keywords of the command (the end of a species list)
static bool is_keyword(const char *w)
{
  return strcmp(w, "species") == 0 || strcmp(w, "nmin") == 0 || strcmp(w, "npart") == 0 ||
      strcmp(w, "empty") == 0;
}

ComputeFluidbedMixing::ComputeFluidbedMixing(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), cchunk(nullptr), species(lmp, "Compute fluidbed/mixing", FluidbedSpeciesMap::Wording::Binary),
    shapes(lmp, "Compute fluidbed/mixing")
{
  if (narg < 4)
    error->all(FLERR, "Illegal compute fluidbed/mixing command: expected 'compute ID group fluidbed/mixing "
                      "chunkID species types|groups S1 S2 [keyword value ...]'");
  scalar_flag = vector_flag = 1;
  size_vector = NVECTOR;
  extscalar = extvector = 0;
  idchunk = arg[3];

  int iarg = 4;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "species") {
      iarg = species.parse(narg, arg, iarg, is_keyword);
    } else if (kw == "empty") {
      iarg = species.parse_empty(narg, arg, iarg);
    } else if (kw == "nmin") {
      if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/mixing: missing value for 'nmin'");
      options.min_count = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(options.min_count >= 1.0))
        error->all(FLERR, "Compute fluidbed/mixing: nmin {} must be >= 1 (particles per sample)", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "npart") {
      if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/mixing: missing value for 'npart'");
      const std::string v = arg[iarg + 1];
      if (v == "equivalent") options.count = false;
      else if (v == "count") options.count = true;
      else error->all(FLERR, "Compute fluidbed/mixing: npart {} must be 'equivalent' or 'count'", v);
      iarg += 2;
    } else {
      error->all(FLERR, "Compute fluidbed/mixing: unknown keyword '{}'", kw);
    }
  }
  species.require_given();
  vector = new double[NVECTOR]();
}

ComputeFluidbedMixing::~ComputeFluidbedMixing()
{
  delete[] vector;
}

void ComputeFluidbedMixing::init()
{
  const int icompute = modify->find_compute(idchunk);
  if (icompute < 0) error->all(FLERR, "Compute fluidbed/mixing: chunk compute {} does not exist", idchunk);
  auto *c = modify->compute[icompute];
  if (strcmp(c->style, "chunk/atom") != 0)
    error->all(FLERR, "Compute fluidbed/mixing: compute {} is of style {}, not chunk/atom", idchunk, c->style);
  cchunk = dynamic_cast<ComputeChunkAtom *>(c);
  // bin/2d and bin/3d (and bin/cylinder) bin in 2 or 3 coordinates: samples of the bed's volume
  if (!cchunk || cchunk->ncoord < 2)
    error->all(FLERR, "Compute fluidbed/mixing: chunk compute {} must bin space with bin/2d or bin/3d (samples "
                      "of the bed), not by molecule, type, slabs or other per-atom values", idchunk);
  shapes.require_sizes(" for the particle volumes");
  species.check_no_overlap(groupbit);
  species.check_populated(groupbit, group->names[igroup]);
}

void ComputeFluidbedMixing::evaluate()
{
  const int nchunk = cchunk->setup_chunks();
  cchunk->compute_ichunk();
  const int *ichunk = cchunk->ichunk;

  // per sample: volume of species 1, of species 2, particle count
  local.assign(3 * static_cast<size_t>(nchunk), 0.0);
  global.assign(local.size(), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || ichunk[i] <= 0) continue;
    const int s = species.of(i);
    if (s < 0) continue;
    const size_t k = 3 * static_cast<size_t>(ichunk[i] - 1);
    local[k + s] += shapes.volume(i);
    local[k + 2] += 1.0;
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM, world);

  std::vector<fluidbed::metrics::MixingSample> samples(nchunk);
  for (int k = 0; k < nchunk; k++) samples[k] = {global[3 * k], global[3 * k + 1], global[3 * k + 2]};
  result = fluidbed::metrics::lacey_index(samples, options);
}

double ComputeFluidbedMixing::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  evaluate();
  scalar = result.index;
  return scalar;
}

void ComputeFluidbedMixing::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
  vector[V_P] = result.p;
  vector[V_S2] = result.variance;
  vector[V_S02] = result.segregated;
  vector[V_SR2] = result.random;
  vector[V_NSAMPLES] = result.samples_used;
  vector[V_NMEAN] = result.mean_particles;
  vector[V_VALID] = result.valid ? 1.0 : 0.0;
}
