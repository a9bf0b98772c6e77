/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   compute fluidbed/forces (see doc/compute_fluidbed_forces.rst): the forces on every particle split
   into drag and pressure-gradient force (from fix fluidbed/drag's per-atom array), particle-particle
   contact force (the pair force, recorded by the internal fix FLUIDBED_PAIR_FORCE before the fixes add
   theirs) and particle-wall force (the per-atom outputs of the wall fixes), normalised by the particle
   weight m |g| of fix gravity (thesis Sec. 3.5.2). The formulas and the output layout are in
   core/metrics/force_decomposition.h.
------------------------------------------------------------------------- */

#include "compute_fluidbed_forces.h"

#include "fix_fluidbed_pair_force.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;
namespace fm = fluidbed::metrics;

static const char *const STYLE = "Compute fluidbed/forces";

static bool is_keyword(const char *a)
{
  return strcmp(a, "species") == 0 || strcmp(a, "walls") == 0 || strcmp(a, "gravity") == 0 ||
      strcmp(a, "ratio") == 0 || strcmp(a, "empty") == 0;
}

/* ----------------------------------------------------------------------
   compute ID group fluidbed/forces drag-ID|NULL [species types T ...|groups G ...]
       [walls ID ...|none] [gravity ID] [ratio I J]
------------------------------------------------------------------------- */

ComputeFluidbedForces::ComputeFluidbedForces(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), drag(nullptr), gravity(nullptr), walls_given(false), store(nullptr),
    species(lmp, STYLE, FluidbedSpeciesMap::Wording::Forces), ratio_num(1), ratio_den(0), nmax(0), rows(nullptr), sums(1), rows_record(-1)
{
  if (narg < 4 || is_keyword(arg[3]))
    error->all(FLERR, "Illegal compute fluidbed/forces command: the first argument is the ID of the fix "
               "fluidbed/drag (or NULL for no fluid)");
  if (strcmp(arg[3], "NULL") != 0) drag_id = arg[3];
  bool ratio_given = false;
  int iarg = 4;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "species") {
      iarg = species.parse(narg, arg, iarg, is_keyword);
    } else if (kw == "empty") {
      iarg = species.parse_empty(narg, arg, iarg);
    } else if (kw == "walls") {
      walls_given = true;
      wall_ids.clear();
      iarg++;
      while (iarg < narg && !is_keyword(arg[iarg])) wall_ids.emplace_back(arg[iarg++]);
      if (wall_ids.empty()) error->all(FLERR, "{}: walls needs fix IDs or 'none'", STYLE);
      if (wall_ids.size() == 1 && wall_ids[0] == "none") wall_ids.clear();
    } else if (kw == "gravity") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: gravity needs the ID of a fix gravity", STYLE);
      gravity_id = arg[iarg + 1];
      iarg += 2;
    } else if (kw == "ratio") {
      if (iarg + 2 >= narg) error->all(FLERR, "{}: ratio needs two species numbers I J", STYLE);
      ratio_num = utils::inumeric(FLERR, arg[iarg + 1], false, lmp) - 1;
      ratio_den = utils::inumeric(FLERR, arg[iarg + 2], false, lmp) - 1;
      ratio_given = true;
      iarg += 3;
    } else {
      error->all(FLERR, "Illegal compute fluidbed/forces command: unknown keyword {}", kw);
    }
  }
  species.use_types_default();  // default: one species per atom type
  const int ns = species.count();
  if (ratio_given) {
    if (ns < 2) error->all(FLERR, "{}: ratio needs at least two species (there is {})", STYLE, ns);
    if (ratio_num < 0 || ratio_num >= ns || ratio_den < 0 || ratio_den >= ns || ratio_num == ratio_den)
      error->all(FLERR, "{}: ratio {} {} must name two different species of 1-{}", STYLE, ratio_num + 1,
                 ratio_den + 1, ns);
  }
  sums = fm::ForceSums(ns);

  vector_flag = 1;
  size_vector = fm::summary_size(ns);
  extvector = -1;  // the counts are extensive, the means intensive
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = 0;
  for (int s = 0; s < ns; s++) extlist[s * fm::kSpeciesBlockSize + fm::kBlockCount] = 1;
  vec.assign(size_vector, 0.0);
  vector = vec.data();
  peratom_flag = 1;
  size_peratom_cols = fm::kRowSize;

  // the recorder of the pair forces, before any fix adds its forces
  store_id = std::string(id) + "_FLUIDBED_PAIR_FORCE";
  store = dynamic_cast<FixFluidbedPairForce *>(modify->add_fix(store_id + " all FLUIDBED_PAIR_FORCE"));
}

ComputeFluidbedForces::~ComputeFluidbedForces()
{
  if (modify->nfix && modify->find_fix(store_id) >= 0) modify->delete_fix(store_id);
  delete[] extlist;
  memory->destroy(rows);
}

/* ---------------------------------------------------------------------- */

void ComputeFluidbedForces::init()
{
  const int is = modify->find_fix(store_id);
  store = is >= 0 ? dynamic_cast<FixFluidbedPairForce *>(modify->fix[is]) : nullptr;
  if (!store) error->all(FLERR, "{} {}: its internal fix {} was deleted", STYLE, id, store_id);

  drag = nullptr;
  if (!drag_id.empty()) {
    const int id_ = modify->find_fix(drag_id);
    if (id_ < 0) error->all(FLERR, "{}: fix fluidbed/drag {} does not exist", STYLE, drag_id);
    drag = modify->fix[id_];
    if (strcmp(drag->style, "fluidbed/drag") != 0)
      error->all(FLERR, "{}: fix {} is of style {}, not fluidbed/drag", STYLE, drag_id, drag->style);
    if (!drag->peratom_flag || drag->size_peratom_cols < 6)
      error->all(FLERR, "{}: fix {} has no per-atom drag and pressure-gradient columns", STYLE, drag_id);
  }

  gravity = nullptr;
  if (!gravity_id.empty()) {
    const int ig = modify->find_fix(gravity_id);
    if (ig < 0) error->all(FLERR, "{}: fix gravity {} does not exist", STYLE, gravity_id);
    gravity = modify->fix[ig];
    if (!utils::strmatch(gravity->style, "^gravity"))
      error->all(FLERR, "{}: fix {} is of style {}, not gravity", STYLE, gravity_id, gravity->style);
  } else {
    std::string found;
    for (int k = 0; k < modify->nfix; k++)
      if (utils::strmatch(modify->fix[k]->style, "^gravity")) {
        if (gravity)
          error->all(FLERR, "{}: there are several fix gravity ({} and {}): name one with 'gravity ID'", STYLE,
                     found, modify->fix[k]->id);
        gravity = modify->fix[k];
        found = gravity->id;
      }
    if (!gravity)
      error->all(FLERR, "{} needs a fix gravity (the forces are normalised by the particle weights m g)", STYLE);
  }
  int dim = 0;
  if (!gravity->extract("gvec", dim) || dim != 1)
    error->all(FLERR, "{}: fix {} does not provide its gravity vector", STYLE, gravity->id);

  find_walls();
  if (force->bond || force->kspace)
    error->warning(FLERR, "{}: the bond and k-space forces are counted in the particle-particle force", STYLE);
  if (strstr(update->integrate_style, "respa")) error->all(FLERR, "{} does not support run_style respa", STYLE);
  species.check_no_overlap(groupbit);
  species.check_populated(groupbit, group->names[igroup]);
  rows_record = -1;
}

void ComputeFluidbedForces::find_walls()
{
  walls.clear();
  if (walls_given) {
    for (const std::string &w : wall_ids) {
      const int iw = modify->find_fix(w);
      if (iw < 0) error->all(FLERR, "{}: wall fix {} does not exist", STYLE, w);
      add_wall(modify->fix[iw]);
    }
    return;
  }
  // by default every wall fix: the supported ones are used, any other wall style is an error
  for (int k = 0; k < modify->nfix; k++) {
    Fix *f = modify->fix[k];
    if (strcmp(f->style, "wall/gran") == 0 || strcmp(f->style, "fluidbed/wall/ellipsoid") == 0)
      add_wall(f);
    else if (utils::strmatch(f->style, "^wall/") && !utils::strmatch(f->style, "^wall/reflect"))
      error->all(FLERR,
                 "{}: fix {} of style {} applies wall forces that this compute cannot attribute per particle "
                 "(supported: wall/gran with 'contacts', fluidbed/wall/ellipsoid); list the walls to use with "
                 "'walls ID ...'",
                 STYLE, f->id, f->style);
  }
}

void ComputeFluidbedForces::add_wall(Fix *f)
{
  if (strcmp(f->style, "wall/gran") == 0) {
    // LAMMPS' per-atom "contacts" array: flag, force x y z, contact point x y z, radius (one wall per atom)
    if (!f->peratom_flag || f->size_peratom_cols != 8)
      error->all(FLERR, "{}: fix wall/gran {} needs its keyword 'contacts' (the per-atom wall forces)", STYLE, f->id);
    walls.push_back({f, 1});
  } else if (strcmp(f->style, "fluidbed/wall/ellipsoid") == 0) {
    if (!f->peratom_flag || f->size_peratom_cols < 3)
      error->all(FLERR, "{}: fix {} has no per-atom wall forces", STYLE, f->id);
    walls.push_back({f, 0});
  } else {
    error->all(FLERR,
               "{}: fix {} is of style {}, not a supported wall (wall/gran with 'contacts', fluidbed/wall/ellipsoid)",
               STYLE, f->id, f->style);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeFluidbedForces::fill_rows()
{
  if (store->recorded_step() != update->ntimestep || store->recorded_nlocal() != atom->nlocal)
    error->all(FLERR,
               "{} {}: the forces are not current (pair forces recorded on step {}, now step {}): it can be "
               "evaluated on the steps of a run and after 'run 0', not during a minimization",
               STYLE, id, store->recorded_step(), update->ntimestep);
  if (rows_record == store->records()) return;
  rows_record = store->records();
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(rows);
    memory->create(rows, nmax, fm::kRowSize, "fluidbed/forces:rows");
    array_atom = rows;
  }
  int dim = 0;
  const double *gv = static_cast<const double *>(gravity->extract("gvec", dim));
  const fm::Vec3 g{gv[0], gv[1], gv[2]};
  const double gmag = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(gmag > 0.0)) error->all(FLERR, "{}: the gravity of fix {} is zero", STYLE, gravity->id);
  double **fluid = drag ? drag->array_atom : nullptr;
  const int *mask = atom->mask;
  sums.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    double *out = rows[i];
    for (int k = 0; k < fm::kRowSize; k++) out[k] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    fm::ParticleForces pf;
    const double *c = store->pair_force(i);
    for (int k = 0; k < 3; k++) {
      pf.contact[k] = c[k];
      if (fluid) {
        pf.drag[k] = fluid[i][k];
        pf.pressure_gradient[k] = fluid[i][3 + k];
      }
      for (const WallSource &w : walls) pf.wall[k] += w.fix->array_atom[i][w.first_column + k];
    }
    const double m = atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
    if (!(m > 0.0)) error->one(FLERR, "{}: atom {} has mass {}", STYLE, atom->tag[i], m);
    const fm::NormalizedRow row = fm::normalized_row(pf, m, g);
    for (int k = 0; k < fm::kRowSize; k++) out[k] = row[k];
    const int s = species.of(i);
    if (s >= 0) sums.add(s, row, m * gmag);
  }
}

void ComputeFluidbedForces::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  fill_rows();
  array_atom = rows;
}

void ComputeFluidbedForces::compute_vector()
{
  invoked_vector = update->ntimestep;
  fill_rows();
  fm::ForceSums all(sums.nspecies());
  MPI_Allreduce(sums.raw().data(), all.raw().data(), int(sums.raw().size()), MPI_DOUBLE, MPI_SUM, world);
  const int ns = sums.nspecies();
  const std::vector<double> v = ns >= 2 ? all.summary(ratio_num, ratio_den) : all.summary(0, 0);
  for (int k = 0; k < size_vector; k++) vec[k] = v[k];
}

double ComputeFluidbedForces::memory_usage()
{
  return double(nmax) * fm::kRowSize * sizeof(double);
}
