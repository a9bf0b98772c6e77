// Four warm-started ellipsoid contacts at once (AVX2, x86-64): the common case of the detection in
// a settled bed, a contact followed from the last step, whose search (ellipsoid_contact.cpp,
// newton_on_sphere from the warm start) is one evaluation of the overlap function, one
// tangent-plane Newton step shorter than DetectionSettings::final_step applied by Taylor expansion,
// and the touching geometry with R*. Lane by lane the same IEEE operations in the same order as the
// scalar detector (no FMA: the function is compiled for AVX2 only), so that a lane that follows
// this path gives the same bits as EllipsoidContactDetector::detect_into (tests/unit/
// test_contact_batch.cpp checks this on random pairs). The square roots and divisions, which bound
// the scalar search, run four lanes per instruction.
//
// A lane leaves this path (its bit in the returned mask is 0, its output untouched) whenever the
// scalar search would do anything else: bounding spheres apart, two spheres, a separating direction
// at the warm start (f < 0), a gradient already converged, a reduced Hessian not positive definite,
// a Newton step of final_step or more, no overlap after the step, or any non-finite intermediate.
// The caller runs those lanes through detect_into; both paths together give the scalar results.
#pragma once

#include "contact/ellipsoid_contact.h"

namespace fluidbed {
namespace contact {

struct WarmDetectionBatch {
  const PreparedEllipsoid *a[4];  // body A of each lane (unused lanes: any valid pointer)
  const PreparedEllipsoid *b[4];
  Vec3 warm[4];                   // warm-start normals, A -> B (|warm|^2 > 0.25)
};

// True when this build has the AVX2 kernel and the CPU runs it.
bool warm_batch_supported();

// The lanes 0..count-1 of the batch: returns the mask of the lanes done (bit l set: out[l] is the
// full geometry of detect_into, counters advanced as by detect_into). Needs warm_batch_supported().
unsigned detect_warm_batch(const WarmDetectionBatch &batch, int count,
                           const DetectionSettings &settings, DetectionCounters &counters,
                           ContactGeometry *out);

}  // namespace contact
}  // namespace fluidbed
