// Four touching contacts of any geometry (spheroid pairs) at once with AVX2: the body of
// general_pair_simd_body.h, evaluate_contact<LangstonTangential> lane by lane with the same bits,
// compiled for AVX2 only (no FMA, as the scalar build) in sphere_pair_avx2.cpp, the package's one
// AVX2 translation unit, and chosen at run time (general_pairs_avx2_supported).
#pragma once

#include "contact/general_pair_lanes.h"

namespace fluidbed {
namespace contact {

using GeneralPairBatch4 = GeneralPairLanes<4>;

bool general_pairs_avx2_supported();

// The forces of the four lanes and their advanced histories; requires general_lane_usable for every
// lane, general_lanes_options(options, true) and general_pairs_avx2_supported().
void evaluate_general_pairs_avx2(const GeneralPairBatch4 &b, const ModelOptions &options, double dt,
                                 GeneralPairForces out[4]);

}  // namespace contact
}  // namespace fluidbed
