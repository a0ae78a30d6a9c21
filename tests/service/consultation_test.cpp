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

}  // namespace
}  // namespace augur::service
