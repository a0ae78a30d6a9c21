// Thesis 5.7: the library of the five models tried on post-accident data.
#include "augur/service/consultation.h"

#include <gtest/gtest.h>

#include "augur/library/learning.h"
#include "augur/library/model_validation.h"
#include "augur/plant/aircraft_catalog.h"
#include "plant_flights.h"

namespace augur::service {
namespace {

using testing::LearnedLibrary;
using testing::PostAccidentSamples;

const ModelEvidence& Find(const ConsultationResult& r, const std::string& name) {
  return *std::find_if(r.ranked.begin(), r.ranked.end(), [&](const auto& e) { return e.model == name; });
}

TEST(ThesisConsultation, TriesEveryModelOnItsOwnIntervalAndRejectsB4OnB747Data) {
  const auto& library = LearnedLibrary();
  for (double seed : {555.0, 556.0, 557.0}) {
    const auto samples = PostAccidentSamples("B747", seed);
    auto result = ConsultThesis(samples, library, {}, ConsultationConfig{});
    ASSERT_TRUE(result.ok()) << result.status().message();
    ASSERT_EQ(result->ranked.size(), 5u);
    for (const auto& e : result->ranked) {
      EXPECT_NE(e.verdict, Verdict::kNotTried) << e.model;
      EXPECT_EQ(e.alarm_vector.size(), 10u) << e.model;  // 10 future rows
    }
    // Thesis 5.7: B4's recoding of γ saturates on B747 data ("about 50 % of 0s and 4s";
    // the plant's B747 flies calmer than the thesis's, so here it is a few per cent).
    const auto& b4 = Find(*result, "B4");
    EXPECT_EQ(b4.verdict, Verdict::kRejected);
    EXPECT_TRUE(std::any_of(b4.reasons.begin(), b4.reasons.end(),
                            [](const std::string& r) { return r.starts_with("ga saturates"); }));
  }
}

TEST(ThesisConsultation, TooShortADataModelIsNotTried) {
  const auto& library = LearnedLibrary();
  auto samples = PostAccidentSamples("B747", 555);
  samples.resize(1500);  // 1500 s: enough for B4 (210 rows of 6 s), not for B5 (19 s)
  auto result = ConsultThesis(samples, library, {}, ConsultationConfig{});
  ASSERT_TRUE(result.ok());
  const auto& b5 = Find(*result, "B5");
  EXPECT_EQ(b5.verdict, Verdict::kNotTried);
  EXPECT_NE(b5.reasons.front().find("it needs 210"), std::string::npos) << b5.reasons.front();
  EXPECT_NE(Find(*result, "B4").verdict, Verdict::kNotTried);
  EXPECT_EQ(RequiredSpan_s(library, ConsultationConfig{}), 19.0 * 210);
}

// B4's operating point in its cruise: the mean of every channel over 20 minutes.
OperatingPoint B4Cruise() {
  plant::Scenario s;
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.duration_s = 1200;
  OperatingPoint point{"B4", {}, {}};
  const auto samples = testing::Fly(s);
  for (const auto& sample : samples)
    for (const auto& channel : TelemetryChannels()) point.mean.*channel.member += sample.*channel.member;
  for (const auto& channel : TelemetryChannels()) point.mean.*channel.member /= static_cast<double>(samples.size());
  return point;
}

TEST(AugurConsultation, NamesB747OnItsDataAndRulesOutB4WhoseTrimMoved) {
  // 4500 s of B747 data: every model has its 210 rows (B5: 19 s x 210 = 3990 s).
  const auto samples = PostAccidentSamples("B747", 555);
  auto result = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, AugurScoringConfig{}, B4Cruise());
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_TRUE(result->complete);
  EXPECT_EQ(result->recognised, "B747");
  EXPECT_EQ(result->ranked.front().model, "B747");
  EXPECT_EQ(result->ranked.front().rows, 210);
  // The B747 flies at 0.49 x B4's airspeed: B4 explains deviations, not that trim.
  const auto& b4 = Find(*result, "B4");
  EXPECT_TRUE(b4.ruled_out);
  EXPECT_EQ(b4.verdict, Verdict::kRejected);
  EXPECT_TRUE(std::any_of(b4.reasons.begin(), b4.reasons.end(),
                          [](const std::string& r) { return r.starts_with("its operating point moved: v by -"); }));
  // Without the operating point B4 is scored like any model, and not ruled out.
  auto blind = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, AugurScoringConfig{});
  ASSERT_TRUE(blind.ok());
  EXPECT_FALSE(Find(*blind, "B4").ruled_out);
}

// With B4's normal flight as the point the others are measured from, every accident
// model but B747 would have put the aircraft elsewhere: the B747 flies some 170 central
// widths of airspeed slower than B4's trim, B5 and B13 speed it up, B14 slows it by 7.
TEST(AugurConsultation, ModelsWhoseConditionPutsTheAircraftElsewhereAreRuledOut) {
  OperatingPoint b4 = B4Cruise();
  b4.learned_means = LearnedMeans(*LearnedLibrary().Find("B4"));
  ASSERT_FALSE(b4.learned_means.empty());
  const auto samples = PostAccidentSamples("B747", 556);
  auto result = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, AugurScoringConfig{}, b4);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result->recognised, "B747");
  EXPECT_FALSE(Find(*result, "B747").ruled_out);
  for (const char* other : {"B5", "B13", "B14"}) {
    const auto& e = Find(*result, other);
    EXPECT_TRUE(e.ruled_out) << other;
    EXPECT_TRUE(std::any_of(e.reasons.begin(), e.reasons.end(), [](const std::string& r) {
      return r.starts_with("the aircraft is not where this condition puts it: v -");  // slower than each
    })) << other;
  }
  // The only model left in question, B4 ruled out: adopted on the first rows (600 s:
  // 31 of B5's), long before every model has its 210.
  auto first = samples;
  first.resize(600);
  auto early = ConsultAugur(first, LearnedLibrary(), {}, ConsultationConfig{}, AugurScoringConfig{}, b4);
  ASSERT_TRUE(early.ok()) << early.status().message();
  EXPECT_FALSE(early->complete);
  EXPECT_EQ(early->recognised, "B747");
}

TEST(AugurConsultation, UntilEveryModelHasItsFirstRowsTheRankingIsProvisional) {
  auto samples = PostAccidentSamples("B747", 555);
  samples.resize(500);  // 1000..1499 s: B5's grid instants 19·53 = 1007 .. 19·78 = 1482 s, 26 rows < 30
  auto result = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, AugurScoringConfig{});
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result->recognised.has_value());
  EXPECT_FALSE(result->complete);
  const auto& b5 = Find(*result, "B5");
  EXPECT_EQ(b5.verdict, Verdict::kNotTried);
  EXPECT_EQ(b5.reasons.front(), "only 26 consecutive rows at 19 s; it needs 30");
  EXPECT_EQ(result->ranked.back().model, "B5");  // not tried: ranked last
}

TEST(AugurConsultation, AModelThatDidNotLoadDoesNotBlockTheDecision) {
  library::LibrarySnapshot library = LearnedLibrary();
  library.all.push_back(library.all.front());
  library.all.back().set_name("B99");  // in the library, but no generative model for it
  auto result = ConsultAugur(PostAccidentSamples("B747", 555), library, {}, ConsultationConfig{}, AugurScoringConfig{},
                             B4Cruise());
  ASSERT_TRUE(result.ok()) << result.status().message();
  const auto& b99 = Find(*result, "B99");
  EXPECT_EQ(b99.verdict, Verdict::kNotTried);
  EXPECT_EQ(b99.reasons, std::vector<std::string>{"it did not load"});
  EXPECT_TRUE(result->complete);
  EXPECT_EQ(result->recognised, "B747");
}

// On its first rows (B5's 40 rows of 19 s in 800 s of data) B747 leads every other
// model, B4 ruled out for its trim included, by more than clear_lead_bits: it is
// adopted there and then, however strict the early bar (here out of reach); with the
// clear lead out of reach too, the ranking stays provisional.
TEST(AugurConsultation, AModelFarAheadOfEveryOtherIsAdoptedOnItsFirstRows) {
  auto samples = PostAccidentSamples("B747", 559);
  samples.resize(800);
  AugurScoringConfig scoring;
  scoring.early_accept_bits = -10;
  auto result = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, scoring, B4Cruise());
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_FALSE(result->complete);
  ASSERT_EQ(result->recognised, "B747");
  const ModelEvidence& best = result->ranked.front();
  EXPECT_LE(best.score_bits, scoring.accept_bits);
  EXPECT_GT(best.score_bits, scoring.early_accept_bits);
  for (const auto& e : result->ranked) {
    if (&e == &best || e.verdict == Verdict::kNotTried) continue;
    EXPECT_GE(e.score_bits - best.score_bits, scoring.clear_lead_bits) << e.model;
  }
  scoring.clear_lead_bits = 1000;
  auto strict = ConsultAugur(samples, LearnedLibrary(), {}, ConsultationConfig{}, scoring, B4Cruise());
  ASSERT_TRUE(strict.ok());
  EXPECT_FALSE(strict->recognised.has_value());
  EXPECT_FALSE(strict->complete);
}

}  // namespace
}  // namespace augur::service
