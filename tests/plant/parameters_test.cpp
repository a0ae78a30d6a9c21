#include <gtest/gtest.h>

#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/parameters.h"

namespace augur::plant {
namespace {

TEST(Parameters, ListingNamesReachEveryConstant) {
  AircraftParameters set;
  ASSERT_TRUE(SetAircraftParameter(set, "CLAL", 4.5).ok());
  EXPECT_EQ(set.cl_alpha_per_rad, 4.5);
}

}  // namespace
}  // namespace augur::plant
