/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   The species map of a style (fluidbed_species_map.h): parsing, lookup and checks of 'species'.
------------------------------------------------------------------------- */

#include "fluidbed_species_map.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "utils.h"

using namespace LAMMPS_NS;

FluidbedSpeciesMap::FluidbedSpeciesMap(LAMMPS *lmp, const std::string &prefix, Wording wording) :
    Pointers(lmp), prefix_(prefix), wording_(wording)
{
}

std::string FluidbedSpeciesMap::needs() const
{
  return max_species() == 2 ? "'types T1 T2' or 'groups G1 G2' (two species)" : "'types T ...' or 'groups G ...'";
}

void FluidbedSpeciesMap::duplicate(const std::string &word, int earlier) const
{
  const char *kind = by_group_ ? "group" : "type";
  switch (wording_) {
    case Wording::Drag:
      error->all(FLERR, "{}: species {} {} is listed twice (duplicate)", prefix_, kind, word);
      break;
    case Wording::Forces:
      error->all(FLERR, "{}: species overlap: {} {} is listed twice", prefix_, by_group_ ? "group" : "atom type", word);
      break;
    case Wording::Binary:
      error->all(FLERR, "{}: species {}s {} and {} overlap (the two species must differ)", prefix_, kind,
                 names_[earlier], word);
      break;
  }
}

void FluidbedSpeciesMap::add_type(const char *word)
{
  const int t = utils::inumeric(FLERR, word, false, lmp);
  if (t < 1 || t > atom->ntypes)
    error->all(FLERR, "{}: species type {} is not an atom type (1-{})", prefix_, word, atom->ntypes);
  for (std::size_t s = 0; s < types_.size(); s++)
    if (types_[s] == t) duplicate(word, int(s));
  types_.push_back(t);
  names_.emplace_back(word);
}

void FluidbedSpeciesMap::add_group(const char *word)
{
  for (std::size_t s = 0; s < names_.size(); s++)
    if (names_[s] == word) duplicate(word, int(s));
  groupbits_.push_back(group->bitmask[group->find(word)]);
  names_.emplace_back(word);
}

int FluidbedSpeciesMap::parse(int narg, char **arg, int iarg, const std::function<bool(const char *)> &is_keyword)
{
  if (iarg + 1 >= narg) error->all(FLERR, "{}: species needs {}", prefix_, needs());
  const std::string how = arg[iarg + 1];
  if (how != "types" && how != "groups") error->all(FLERR, "{}: species {} must be 'types' or 'groups'", prefix_, how);
  given_ = true;
  by_group_ = how == "groups";
  types_.clear();
  groupbits_.clear();
  names_.clear();
  iarg += 2;
  auto member = [&](const char *w) { return by_group_ ? group->find(w) >= 0 : utils::is_integer(w); };
  while (iarg < narg && member(arg[iarg]) && (max_species() == 0 || count() < max_species())) {
    if (by_group_) add_group(arg[iarg]);
    else add_type(arg[iarg]);
    iarg++;
  }
  // the word that ended the list: the style's next keyword, or a bad species
  const bool full = max_species() > 0 && count() == max_species();
  const bool bad_word = !full && iarg < narg && !is_keyword(arg[iarg]);
  const std::string why = !bad_word ? fmt::format("species needs {}", needs())
      : by_group_                   ? fmt::format("species group {} does not exist", arg[iarg])
                                    : fmt::format("species type {} is not an integer", arg[iarg]);
  if (names_.empty()) error->all(FLERR, "{}: species {} lists no species ({})", prefix_, how, why);
  if (bad_word) error->all(FLERR, "{}: {}", prefix_, why);
  if (max_species() > 0 && count() != max_species()) error->all(FLERR, "{}: species needs {}", prefix_, needs());
  type_species_.assign(atom->ntypes + 1, -1);
  for (std::size_t s = 0; s < types_.size(); s++) type_species_[types_[s]] = int(s);
  return iarg;
}

void FluidbedSpeciesMap::use_types_default()
{
  if (given_) return;
  by_group_ = false;
  types_.clear();
  names_.clear();
  for (int t = 1; t <= atom->ntypes; t++) {
    types_.push_back(t);
    names_.push_back(std::to_string(t));
  }
  type_species_.assign(atom->ntypes + 1, -1);
  for (std::size_t s = 0; s < types_.size(); s++) type_species_[types_[s]] = int(s);
}

void FluidbedSpeciesMap::require_given() const
{
  if (!given_)
    error->all(FLERR, "{}: the two species must be given ('species types T1 T2' or 'species groups G1 G2')",
               prefix_);
}

int FluidbedSpeciesMap::of(int i) const
{
  if (!by_group_) {
    const int t = atom->type[i];
    return t < int(type_species_.size()) ? type_species_[t] : -1;
  }
  for (std::size_t s = 0; s < groupbits_.size(); s++)
    if (atom->mask[i] & groupbits_[s]) return int(s);
  return -1;
}

bool FluidbedSpeciesMap::in_two(int i, int s) const
{
  if (!by_group_ || s < 0) return false;
  for (std::size_t q = s + 1; q < groupbits_.size(); q++)
    if (atom->mask[i] & groupbits_[q]) return true;
  return false;
}

std::string FluidbedSpeciesMap::describe(int s) const
{
  return fmt::format("{} {}", by_group_ ? "group" : "atom type", names_[s]);
}

int FluidbedSpeciesMap::parse_empty(int narg, char **arg, int iarg)
{
  if (iarg + 1 >= narg) error->all(FLERR, "{}: empty needs a value: error or warn", prefix_);
  const std::string v = arg[iarg + 1];
  if (v == "error") empty_warn_ = false;
  else if (v == "warn") empty_warn_ = true;
  else error->all(FLERR, "{}: empty {} must be 'error' or 'warn'", prefix_, v);
  return iarg + 2;
}

void FluidbedSpeciesMap::check_populated(int groupbit, const char *groupname) const
{
  const int ns = count();
  std::vector<double> n(ns, 0.0), all(ns, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int s = of(i);
    if (s >= 0) n[s] += 1.0;
  }
  MPI_Allreduce(n.data(), all.data(), ns, MPI_DOUBLE, MPI_SUM, world);
  for (int s = 0; s < ns; s++) {
    if (all[s] != 0.0) continue;
    if (!empty_warn_)
      error->all(FLERR, "{}: species {} ({}) has no particles in group {}{}", prefix_, s + 1, describe(s), groupname,
                 given_ ? " (for a bed without this species: keyword 'empty warn')"
                        : "; list the species with 'species types ...' (or keyword 'empty warn')");
    if (comm->me == 0)
      error->warning(FLERR, "{}: species {} ({}) has no particles in group {} (empty warn: its sums are zero)",
                     prefix_, s + 1, describe(s), groupname);
  }
}

void FluidbedSpeciesMap::check_no_overlap(int groupbit) const
{
  if (!by_group_) return;
  const int ns = count();
  // the number of particles in two species groups, and the first pair a < b met (as 1 + a ns + b)
  double n = 0.0, all = 0.0;
  int pair = 0, anypair = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int a = of(i);
    if (!in_two(i, a)) continue;
    n += 1.0;
    for (int b = a + 1; b < ns && !pair; b++)
      if (atom->mask[i] & groupbits_[b]) pair = 1 + a * ns + b;
  }
  MPI_Allreduce(&n, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&pair, &anypair, 1, MPI_INT, MPI_MAX, world);
  if (!(all > 0.0)) return;
  const int a = (anypair - 1) / ns, b = (anypair - 1) % ns;
  if (wording_ == Wording::Binary)
    error->all(FLERR, "{}: species groups {} and {} overlap ({} particles are in both)", prefix_, names_[a],
               names_[b], static_cast<bigint>(all));
  error->all(FLERR, "{}: species overlap: {} and {} share particles ({} particles are in both)", prefix_,
             describe(a), describe(b), static_cast<bigint>(all));
}
