#include "augur/reasoning/mask.h"

#include <gtest/gtest.h>

#include "augur/reasoning/mask_search.h"
#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;
using test_support::ThesisSourceModel;

bool Mentions(const Status& status, std::string_view text) { return status.message().find(text) != std::string::npos; }

TEST(Mask, NumbersSamplingVariablesRowMajorInputsFirst) {
  // Thesis 4.4 m_l.
  auto mask = Mask::Create(ThesisSourceModel(), M({{-1, 0, 0, 0, -2}, {-3, -4, 0, 0, 0}, {0, 0, 1, 0, 0}}));
  ASSERT_TRUE(mask.ok()) << mask.status().message();
  EXPECT_EQ(mask->complexity(), 5);
  EXPECT_EQ(mask->depth(), 2);
  ASSERT_EQ(mask->inputs().size(), 4u);
  EXPECT_EQ(mask->inputs()[1], (MaskCell{0, 4}));
  EXPECT_EQ(mask->inputs()[3], (MaskCell{1, 1}));
  EXPECT_EQ(mask->output(), (MaskCell{2, 2}));
  EXPECT_EQ(mask->active_rows(), 3);
}

TEST(Mask, FromCellsNumbersTheInputsItself) {
  auto mask = Mask::FromCells(ThesisSourceModel(), 3, {{1, 4}, {1, 0}}, {2, 4});
  ASSERT_TRUE(mask.ok());
  // Thesis 4.4 m_gamma.
  EXPECT_EQ(mask->matrix(), M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, -2}, {0, 0, 0, 0, 1}}));
  EXPECT_EQ(mask->active_rows(), 2);
  EXPECT_FALSE(Mask::FromCells(ThesisSourceModel(), 3, {{1, 4}, {1, 4}}, {2, 4}).ok());
  EXPECT_FALSE(Mask::FromCells(ThesisSourceModel(), 3, {{3, 0}}, {2, 4}).ok());
}

TEST(Mask, RejectsTheWrongShape) {
  auto narrow = Mask::Create(ThesisSourceModel(), M({{-1, 0, 0, 0}, {0, 0, 1, 0}}));
  ASSERT_FALSE(narrow.ok());
  EXPECT_TRUE(Mentions(narrow.status(), "wrong shape"));
  EXPECT_FALSE(Mask::Create(ThesisSourceModel(), MaskMatrix(0, 5)).ok());
}

TEST(Mask, RejectsAnOutputToOutputLinkAtTheSameInstant) {
  // l(t) as an input of d(t): the algebraic loop thesis 3.4 forbids.
  auto loop = Mask::Create(ThesisSourceModel(), M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, 0}, {0, 0, -2, 1, 0}}));
  ASSERT_FALSE(loop.ok());
  EXPECT_TRUE(Mentions(loop.status(), "output-to-output link at the same instant"));
  EXPECT_TRUE(Mentions(loop.status(), "'l'"));
  // l(t-1) is fine.
  EXPECT_TRUE(Mask::Create(ThesisSourceModel(), M({{0, 0, 0, 0, 0}, {0, 0, -1, 0, 0}, {0, 0, 0, 1, 0}})).ok());
}

TEST(Mask, RejectsMisplacedOrMissingOutputsAndBadNumbering) {
  const SourceModel model = ThesisSourceModel();
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{0, 0, 1, 0, 0}, {-1, 0, 0, 0, 0}})).status(), "not in the bottom row"));
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{-1, 0, 0, 0, 0}, {0, 0, 0, 0, 0}})).status(), "exactly one output"));
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{-1, 0, 0, 0, 0}, {0, 0, 1, 1, 0}})).status(), "exactly one output"));
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{-1, 0, 0, 0, 0}, {1, 0, 0, 0, 0}})).status(), "an input variable"));
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{-2, 0, 0, 0, 0}, {-1, 0, 1, 0, 0}})).status(), "row-major numbering"));
  EXPECT_TRUE(Mentions(Mask::Create(model, M({{-1, 0, 0, 0, 0}, {0, 0, 2, 0, 0}})).status(), "+1"));
}

TEST(MaskCandidate, AllowsOnlyMinusOneZeroAndPlusOne) {
  const SourceModel model = ThesisSourceModel();
  auto candidate = MaskCandidate::Create(
      model, M({{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}, {-1, -1, 1, 0, 0}}));  // thesis mcan_l
  ASSERT_TRUE(candidate.ok());
  EXPECT_EQ(candidate->allowed_inputs().size(), 12u);
  EXPECT_TRUE(Mentions(MaskCandidate::Create(model, M({{-2, 0, 0, 0, 0}, {0, 0, 1, 0, 0}})).status(),
                       "candidates use -1, 0 and +1"));
  EXPECT_TRUE(Mentions(MaskCandidate::Create(model, M({{-1, -1, -1, -1, -1}, {-1, -1, 1, -1, 0}})).status(),
                       "output-to-output link"));
}

TEST(OmhisCandidates, AreTheThesisCandidates) {
  auto candidates = OmhisCandidates(ThesisSourceModel(), 2);
  ASSERT_TRUE(candidates.ok());
  ASSERT_EQ(candidates->size(), 3u);
  // Thesis 4.4 mcan_l, mcan_d, mcan_γ.
  EXPECT_EQ((*candidates)[0].matrix(), M({{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}, {-1, -1, 1, 0, 0}}));
  EXPECT_EQ((*candidates)[1].matrix(), M({{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}, {-1, -1, 0, 1, 0}}));
  EXPECT_EQ((*candidates)[2].matrix(), M({{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}, {-1, -1, 0, 0, 1}}));
  // 12 candidate inputs; C(12,1)+C(12,2)+C(12,3)+C(12,4) = 793 masks up to complexity 5.
  for (const auto& c : *candidates) {
    EXPECT_EQ(c.allowed_inputs().size(), 12u);
    EXPECT_EQ(MasksInSearch(c, 5), 793);
  }
}

}  // namespace
}  // namespace augur::reasoning
