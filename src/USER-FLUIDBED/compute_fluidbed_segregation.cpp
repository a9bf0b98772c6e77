/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.

   compute fluidbed/segregation: segregation metrics of a binary bed along the height (thesis Secs.
   3.5.1, 4.5.1, 4.5.5, 6.4.1), a thin adapter over core/metrics/segregation_metrics.h. Every rank
   gathers (height, volume, species, angle) of all particles of the two species (MPI_Allgatherv) and
   evaluates the same sorted list, so the results do not depend on the number of ranks. Orientation
   angles are column 4 of a compute fluidbed/shape (its angle to its axis, in degrees).
------------------------------------------------------------------------- */

#include "compute_fluidbed_segregation.h"

#include "atom.h"
#include "comm.h"
#include "compute_fluidbed_shape.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// the keywords of the command (the end of a species list)
static bool is_keyword(const char *w)
{
  for (const char *k : {"species", "axis", "bottom", "top", "bins", "bed", "entrain", "purity", "orient"})
    if (strcmp(w, k) == 0) return true;
  return false;
}
namespace mx = fluidbed::metrics;

ComputeFluidbedSegregation::ComputeFluidbedSegregation(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), species(lmp, "Compute fluidbed/segregation", FluidbedSpeciesMap::Wording::Binary),
    shapes(lmp, "Compute fluidbed/segregation"), axis(2), bottom_set(0), top_set(0),
    gap_set(0), bottom_user(0.0), top_user(0.0), cshape(nullptr)
{
  vector_flag = array_flag = 1;
  size_vector = NVECTOR;
  size_array_cols = NCOLS;
  extvector = extarray = 0;

  auto value = [&](int iarg, const char *kw) {
    if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/segregation: missing value for '{}'", kw);
    return utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  };
  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "species") {
      iarg = species.parse(narg, arg, iarg, is_keyword);
      continue;
    }
    if (kw == "axis") {
      if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/segregation: missing value for 'axis'");
      const std::string v = arg[iarg + 1];
      if (v != "x" && v != "y" && v != "z")
        error->all(FLERR, "Compute fluidbed/segregation: axis {} must be x, y or z", v);
      axis = v[0] - 'x';
    } else if (kw == "bottom") {
      bottom_user = value(iarg, "bottom");
      bottom_set = 1;
    } else if (kw == "top") {
      top_user = value(iarg, "top");
      top_set = 1;
    } else if (kw == "bins") {
      if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/segregation: missing value for 'bins'");
      options.nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (options.nbins < 1) error->all(FLERR, "Compute fluidbed/segregation: bins {} must be >= 1", arg[iarg + 1]);
    } else if (kw == "bed") {
      options.bed_quantile = value(iarg, "bed");
      if (!(options.bed_quantile > 0.0 && options.bed_quantile <= 1.0))
        error->all(FLERR, "Compute fluidbed/segregation: bed {} must lie in (0, 1] (solids-volume quantile)",
                   arg[iarg + 1]);
    } else if (kw == "entrain") {
      options.entrain_gap = value(iarg, "entrain");
      gap_set = 1;
      if (!(options.entrain_gap >= 0.0))
        error->all(FLERR, "Compute fluidbed/segregation: entrain {} must be >= 0 (a distance)", arg[iarg + 1]);
    } else if (kw == "purity") {
      options.purity = value(iarg, "purity");
      if (!(options.purity > 0.5 && options.purity <= 1.0))
        error->all(FLERR, "Compute fluidbed/segregation: purity {} must lie in (0.5, 1]", arg[iarg + 1]);
    } else if (kw == "orient") {
      if (iarg + 2 > narg) error->all(FLERR, "Compute fluidbed/segregation: missing value for 'orient'");
      idshape = arg[iarg + 1];
    } else {
      error->all(FLERR, "Compute fluidbed/segregation: unknown keyword '{}'", kw);
    }
    iarg += 2;
  }
  species.require_given();
  if (bottom_set && top_set && !(top_user > bottom_user))
    error->all(FLERR, "Compute fluidbed/segregation: top {} must lie above bottom {}", top_user, bottom_user);
  size_array_rows = options.nbins;
  vector = new double[NVECTOR]();
  memory->create(array, options.nbins, NCOLS, "fluidbed/segregation:array");
}

ComputeFluidbedSegregation::~ComputeFluidbedSegregation()
{
  delete[] vector;
  memory->destroy(array);
}

void ComputeFluidbedSegregation::init()
{
  if (domain->dimension != 3) error->all(FLERR, "Compute fluidbed/segregation requires a 3d simulation");
  shapes.require_sizes(" for the particle volumes");
  species.check_no_overlap(groupbit);
  species.check_populated(groupbit, group->names[igroup]);
  cshape = nullptr;
  if (!idshape.empty()) {
    const int icompute = modify->find_compute(idshape);
    if (icompute < 0) error->all(FLERR, "Compute fluidbed/segregation: orient compute {} does not exist", idshape);
    cshape = modify->compute[icompute];
    if (strcmp(cshape->style, "fluidbed/shape") != 0)
      error->all(FLERR, "Compute fluidbed/segregation: orient compute {} is of style {}, not fluidbed/shape",
                 idshape, cshape->style);
  }
}

void ComputeFluidbedSegregation::evaluate()
{
  const double lo = domain->boxlo[axis], hi = domain->boxhi[axis];
  const double bottom = bottom_set ? bottom_user : lo;
  const double top = top_set ? top_user : hi;
  if (!(top > bottom))
    error->all(FLERR, "Compute fluidbed/segregation: top {} must lie above bottom {}", top, bottom);
  options.top = top - bottom;
  options.area = domain->prd[(axis + 1) % 3] * domain->prd[(axis + 2) % 3];

  if (cshape && !(cshape->invoked_flag & Compute::INVOKED_PERATOM)) {
    cshape->compute_peratom();
    cshape->invoked_flag |= Compute::INVOKED_PERATOM;
  }
  std::vector<double> mine;
  double dmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int s = species.of(i);
    if (s < 0) continue;
    const double v = shapes.volume(i);
    dmax = std::max(dmax, std::cbrt(6.0 * v / MathConst::MY_PI));
    mine.push_back(atom->x[i][axis] - bottom);
    mine.push_back(v);
    mine.push_back(s);
    mine.push_back(cshape ? cshape->array_atom[i][ComputeFluidbedShape::COL_THETA] : 0.0);
  }
  // gather every rank's records on every rank
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(static_cast<size_t>(displs.back()) + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
  if (!gap_set) {
    double dall = 0.0;
    MPI_Allreduce(&dmax, &dall, 1, MPI_DOUBLE, MPI_MAX, world);
    options.entrain_gap = 2.0 * dall;
  }

  std::vector<mx::SegregationParticle> particles(all.size() / 4);
  for (size_t j = 0; j < particles.size(); j++)
    particles[j] = {all[4 * j], all[4 * j + 1], static_cast<int>(all[4 * j + 2]), all[4 * j + 3]};
  result = mx::segregation_metrics(std::move(particles), options);
}

void ComputeFluidbedSegregation::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
  const mx::SegregationResult &r = result;
  const double H = r.bed_height;
  vector[V_BED] = H;
  vector[V_HBN] = r.bottom_layer;
  vector[V_HTP] = r.top_layer;
  vector[V_BOTTOM_SPECIES] = r.bottom_species + 1;
  for (int s = 0; s < 2; s++) {
    vector[V_H1 + s] = r.species[s].mean_height;
    vector[V_H1N + s] = H > 0.0 ? r.species[s].mean_height / H : 0.0;
    vector[V_N1 + s] = r.species[s].count;
    vector[V_E1 + s] = r.species[s].entrained;
    vector[V_THETA1 + s] = r.species[s].mean_angle;
  }
}

void ComputeFluidbedSegregation::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
  for (int k = 0; k < options.nbins; k++) {
    const mx::ProfileSlab &b = result.profile[k];
    double *row = array[k];
    row[A_Z] = b.centre;
    row[A_PHI1] = b.phi[0];
    row[A_PHI2] = b.phi[1];
    row[A_PHI] = b.phi[0] + b.phi[1];
    row[A_X1] = b.fraction1;
    row[A_THETA1] = b.angle[0];
    row[A_THETA2] = b.angle[1];
    row[A_N1] = b.count[0];
    row[A_N2] = b.count[1];
  }
}

double ComputeFluidbedSegregation::memory_usage()
{
  return static_cast<double>(options.nbins) * NCOLS * sizeof(double);
}
