// Contact history in a periodic box shorter than twice the contact range.
//
// In such a box a particle can touch another particle and one of its periodic images at the same time:
// two contacts with one partner ID. A history keyed by partner ID alone (LAMMPS' FixNeighHistory) would
// give both contacts one tangential displacement. Each contact is told apart by its separation vector
// d = x_partner - x_self, which is continuous in time while two images of one partner differ by a
// lattice vector of the box (at least one period P). The history stores d with the contact; after a
// neighbour-list build, each neighbour image takes the stored contact whose d is nearest to its own,
// if that one is closer than P / 2 (no other image can be: the triangle inequality), else none.
#ifndef FLUIDBED_CORE_CONTACT_PERIODIC_IMAGES_H
#define FLUIDBED_CORE_CONTACT_PERIODIC_IMAGES_H

#include <cstddef>

namespace fluidbed {
namespace contact {

// a stored contact with the neighbour's partner ID: its index and its stored separation (3 values)
struct StoredSeparation {
  int index;
  const double *separation;
};

// the index of the stored contact that the neighbour image at separation d continues, or -1 when
// none is within tolerance (squared distance compared with tolerance^2)
inline int continued_contact(const double d[3], const StoredSeparation *stored, std::size_t n,
                             double tolerance)
{
  int best = -1;
  double best_sq = tolerance * tolerance;
  for (std::size_t k = 0; k < n; k++) {
    const double *s = stored[k].separation;
    const double dx = d[0] - s[0], dy = d[1] - s[1], dz = d[2] - s[2];
    const double sq = dx * dx + dy * dy + dz * dz;
    if (sq < best_sq) {
      best_sq = sq;
      best = stored[k].index;
    }
  }
  return best;
}

// the tolerance for continued_contact: half the shortest periodic length (periodic[k] != 0), or a
// negative value when no direction is periodic (no images: nothing to tell apart)
inline double image_tolerance(const double period[3], const int periodic[3])
{
  double shortest = -1.0;
  for (int k = 0; k < 3; k++)
    if (periodic[k] && (shortest < 0.0 || period[k] < shortest)) shortest = period[k];
  return shortest < 0.0 ? -1.0 : 0.5 * shortest;
}

}    // namespace contact
}    // namespace fluidbed

#endif
