// Matching of stored contacts to periodic images of one partner (core/contact/periodic_images.h),
// on constructed separations whose answer follows from the geometry.
#include "contact/periodic_images.h"

#include <gtest/gtest.h>

using fluidbed::contact::continued_contact;
using fluidbed::contact::image_tolerance;
using fluidbed::contact::StoredSeparation;

namespace {
// a period of 38 mm in y: a partner touched at d and at its image d - (0, L, 0)
constexpr double L = 0.038;
const double near_image[3] = {0.002, 0.017, -0.001};
const double far_image[3] = {0.002, 0.017 - L, -0.001};
}    // namespace

TEST(PeriodicImages, ToleranceIsHalfTheShortestPeriod)
{
  const double period[3] = {0.127, L, 3.0};
  const int xy[3] = {1, 1, 0};
  EXPECT_DOUBLE_EQ(image_tolerance(period, xy), 0.5 * L);
  const int z_only[3] = {0, 0, 1};
  EXPECT_DOUBLE_EQ(image_tolerance(period, z_only), 1.5);
  const int none[3] = {0, 0, 0};
  EXPECT_LT(image_tolerance(period, none), 0.0);
}

TEST(PeriodicImages, EachImageContinuesItsOwnContact)
{
  // the stored separations are those of the last step; the images moved a little since
  const double moved_near[3] = {near_image[0] + 1e-5, near_image[1] - 2e-5, near_image[2]};
  const double moved_far[3] = {far_image[0] + 1e-5, far_image[1] - 2e-5, far_image[2]};
  // stored in either order: the answer must not depend on which comes first
  const StoredSeparation ab[2] = {{3, near_image}, {7, far_image}};
  const StoredSeparation ba[2] = {{7, far_image}, {3, near_image}};
  const double tol = 0.5 * L;
  EXPECT_EQ(continued_contact(moved_near, ab, 2, tol), 3);
  EXPECT_EQ(continued_contact(moved_far, ab, 2, tol), 7);
  EXPECT_EQ(continued_contact(moved_near, ba, 2, tol), 3);
  EXPECT_EQ(continued_contact(moved_far, ba, 2, tol), 7);
}

TEST(PeriodicImages, AnImageThatDidNotTouchGetsNone)
{
  // only the near image touched: the far image (one period away) must not inherit that contact
  const StoredSeparation only_near[1] = {{0, near_image}};
  EXPECT_EQ(continued_contact(far_image, only_near, 1, 0.5 * L), -1);
  EXPECT_EQ(continued_contact(near_image, only_near, 1, 0.5 * L), 0);
  EXPECT_EQ(continued_contact(near_image, only_near, 0, 0.5 * L), -1);  // nothing stored
}

TEST(PeriodicImages, ExactlyHalfAPeriodAwayIsNotAMatch)
{
  // strict: a separation exactly P/2 from the stored one is as close to the next image
  const double s[3] = {0.0, 0.0, 0.0};
  const double d[3] = {0.0, 0.5 * L, 0.0};
  const StoredSeparation one[1] = {{0, s}};
  EXPECT_EQ(continued_contact(d, one, 1, 0.5 * L), -1);
}
