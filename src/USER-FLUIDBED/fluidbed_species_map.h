/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   The species map of a style: which particles form species 1, 2, ... given as
   "species types T1 T2 ..." (one atom type per species) or "species groups G1 G2 ..." (one group per
   species), or by default one species per atom type. The one owner of the parsing, the lookup and the
   checks of the keyword for fix fluidbed/drag, compute fluidbed/forces (any number of species) and
   compute fluidbed/mixing and fluidbed/segregation (exactly two species: a binary bed).
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_SPECIES_MAP_H
#define LMP_FLUIDBED_SPECIES_MAP_H

#include "pointers.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FluidbedSpeciesMap : protected Pointers {
 public:
  // How a style words the two errors its users have seen for years (the decks assert them):
  // a type or group listed twice, and species groups sharing particles.
  enum class Wording { Drag, Forces, Binary };
  // prefix: the style as it starts every message ("Fix fluidbed/drag"); binary: exactly two species
  FluidbedSpeciesMap(class LAMMPS *lmp, const std::string &prefix, Wording wording);

  // Parse "species types T ...|groups G ..." at arg[iarg] == "species"; returns the index after it. The
  // list ends at the first word that is no atom type (no group); if that word is not one of the style's
  // keywords (is_keyword) it is named in an error. A binary map reads two species at most and requires
  // two. Without 'species' the map is one species per atom type (use_types_default()).
  int parse(int narg, char **arg, int iarg, const std::function<bool(const char *)> &is_keyword);
  void use_types_default();                         // one species per atom type (unless parsed)
  bool given() const { return given_; }             // 'species' was in the command
  void require_given() const;                       // binary styles: the two species are mandatory

  int count() const { return int(names_.size()); }
  bool by_group() const { return by_group_; }
  int of(int i) const;                              // species of local atom i, -1: in none
  bool in_two(int i, int s) const;                  // atom i (species s) is also in a later species group
  std::string describe(int s) const;                // "atom type 3" or "group big"

  // Parse "empty error|warn" at arg[iarg] == "empty"; returns the index after it. What check_populated
  // does with a species that has no particle: error (default: a mistyped type or group) or warn (a
  // mono-component bed run with a binary deck, particles inserted later): the style then reports
  // that species as empty (zero sums and means).
  int parse_empty(int narg, char **arg, int iarg);
  bool empty_allowed() const { return empty_warn_; }

  // init-time checks over the atoms of a style's group (collective): every species has particles in it
  // (or a warning with 'empty warn'), and (groups) no particle is in two species.
  void check_populated(int groupbit, const char *groupname) const;
  void check_no_overlap(int groupbit) const;

 private:
  std::string prefix_;
  Wording wording_;
  bool given_ = false;
  bool by_group_ = false;
  bool empty_warn_ = false;
  std::vector<int> types_;         // species s = atom type types_[s]
  std::vector<int> type_species_;  // atom type -> species (-1: none), index 1..ntypes
  std::vector<int> groupbits_;     // species s = group with bitmask groupbits_[s]
  std::vector<std::string> names_; // the words given (atom type numbers or group names)
  int max_species() const { return wording_ == Wording::Binary ? 2 : 0; }
  std::string needs() const;
  void add_type(const char *word);
  void add_group(const char *word);
  void duplicate(const std::string &word, int earlier) const;
};

}    // namespace LAMMPS_NS

#endif
