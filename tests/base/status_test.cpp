// The Status / Result vocabulary: errors keep their kind and gather the context of the
// callers that pass them on; the macros return the first error and nest.
#include "augur/status.h"

#include <gtest/gtest.h>

#include <string>

namespace augur {
namespace {

Result<int> Half(int n) {
  if (n % 2 != 0) return Status::InvalidArgument(std::to_string(n) + " is odd");
  return n / 2;
}

Result<int> Quarter(int n) {
  AUGUR_ASSIGN_OR_RETURN(const int half, Half(n).WithContext("first half"));
  AUGUR_ASSIGN_OR_RETURN(const int quarter, Half(half).WithContext("second half"));
  return quarter;
}

Status CheckQuarter(int n) {
  AUGUR_RETURN_IF_ERROR(Quarter(n).status().WithContext("quarter of " + std::to_string(n)));
  return Status::Ok();
}

TEST(Status, AValuePassesThroughEveryStepAndTheFirstErrorReturnsWithItsCallersContext) {
  ASSERT_TRUE(Quarter(12).ok());
  EXPECT_EQ(*Quarter(12), 3);
  EXPECT_EQ(Quarter(7).status().message(), "first half: 7 is odd");
  EXPECT_EQ(Quarter(6).status().message(), "second half: 3 is odd");
  EXPECT_EQ(Quarter(6).status().code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(CheckQuarter(8).ok());
  EXPECT_EQ(CheckQuarter(10).message(), "quarter of 10: second half: 5 is odd");
}

}  // namespace
}  // namespace augur
