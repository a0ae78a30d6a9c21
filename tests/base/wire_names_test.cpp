// The wire's enums and their names (augur/wire_names.h): the wire name as the IDL
// spells the enumerator, the words for people made from it, or held beside it where
// the rule does not give them.
#include "augur/wire_names.h"

#include <gtest/gtest.h>

#include <cstring>

namespace augur::wire_names {
namespace {

TEST(WireNames, TheWordsAreTheWireNameWithABlankForEachUnderscore) {
  EXPECT_EQ(Name(MonitorState::kWarmingUp), "warming_up");
  EXPECT_EQ(Words(MonitorState::kWarmingUp), "warming up");
  EXPECT_EQ(Name(Verdict::kPutAside), "put_aside");
  EXPECT_EQ(Words(Verdict::kNotTried), "not tried");
  EXPECT_EQ(Words(RejectCause::kNotALevel), "not a level");
  EXPECT_EQ(Words(FeedState::kStale), "stale");
  EXPECT_EQ(Name(DecisionMode::kThesis), "thesis");
}

TEST(WireNames, WordsTheRuleDoesNotGiveAreHeldBesideTheWireName) {
  EXPECT_EQ(Name(RejectCause::kNonFinite), "non_finite");
  EXPECT_EQ(Words(RejectCause::kNonFinite), "non-finite channel");
  EXPECT_EQ(Words(RejectCause::kWrongAircraft), "another aircraft's id");
  EXPECT_EQ(Words(RejectCause::kTimeRange), "time out of range");
}

TEST(WireNames, TheWordsAreACStringAndAValueOutsideTheEnumeratorsIsAQuestionMark) {
  EXPECT_STREQ(Words(MonitorState::kUnrecognised).data(), "unrecognised");
  EXPECT_EQ(std::strlen(Words(AlarmState::kRecognised).data()), Words(AlarmState::kRecognised).size());
  EXPECT_EQ(Name(static_cast<FeedState>(3)), "?");
  EXPECT_EQ(Words(static_cast<Verdict>(-1)), "?");
}

}  // namespace
}  // namespace augur::wire_names
