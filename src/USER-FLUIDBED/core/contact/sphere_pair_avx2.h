// Four sphere contacts at once with AVX2: the body of sphere_pair_simd_body.h (the SSE2 kernel's,
// evaluate_sphere_pair lane by lane with the same bits) four lanes wide, compiled for AVX2 only
// (no FMA, so products and sums stay separately rounded as in the scalar build) and chosen at run
// time (sphere_pairs_avx2_supported: this build has it and the CPU runs it).
#pragma once

#include "contact/sphere_pair_lanes.h"

namespace fluidbed {
namespace contact {

using SpherePairBatch4 = SpherePairLanes<4>;

bool sphere_pairs_avx2_supported();

// The forces of the four lanes; requires lanes_usable(b), sphere_pairs_avx2_supported() and the
// default options except the damping prefactor.
void evaluate_sphere_pairs_avx2(const SpherePairBatch4 &b, const ModelOptions &options, double dt,
                                SpherePairForces out[4]);

}  // namespace contact
}  // namespace fluidbed
