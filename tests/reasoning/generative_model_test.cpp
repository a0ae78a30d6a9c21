#include "augur/reasoning/generative_model.h"

#include <gtest/gtest.h>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;
using test_support::ThesisSourceModel;

// FMB4 = {mb4, sintb4 = 6, fb4}, thesis 5.3.
std::vector<VariableRecoding> Fb4() {
  return {{"l", *Recoding::Create(3, {-0.1101e4, 0.1059e4}, -1.1e4, 1.1e4)},
          {"v", *Recoding::Create(3, {-0.7844, 0.7376}, -7.5, 7.5)},
          {"gamma", *Recoding::Create(3, {-0.0013, 0.0013}, -0.012, 0.012)}};
}
std::vector<Mask> Mb4() {
  const SourceModel model = ThesisSourceModel("v");
  return {*Mask::Create(model, M({{-1, 0, 0, 0, -2}, {-3, -4, 0, 0, 0}, {0, 0, 1, 0, 0}})),
          *Mask::Create(model, M({{-1, 0, 0, 0, 0}, {0, -2, 0, -3, 0}, {0, 0, 0, 1, 0}})),
          *Mask::Create(model, M({{0, 0, 0, 0, 0}, {-1, 0, 0, -2, -3}, {0, 0, 0, 0, 1}}))};
}

TEST(GenerativeModel, HoldsTheThesisFmb4) {
  auto fmb4 = GenerativeModel::Create(ThesisSourceModel("v"), 6.0, Fb4(), Mb4());
  ASSERT_TRUE(fmb4.ok()) << fmb4.status().message();
  EXPECT_DOUBLE_EQ(fmb4->sampling_interval_s(), 6.0);
  EXPECT_FALSE(fmb4->recoding(0).has_value());  // pde holds its levels already
  ASSERT_TRUE(fmb4->recoding(3).has_value());
  EXPECT_DOUBLE_EQ(fmb4->recoding(3)->inner_landmarks()[0], -0.7844);
  ASSERT_EQ(fmb4->masks().size(), 3u);
  EXPECT_EQ(fmb4->masks()[1].output().column, 3);
}

TEST(GenerativeModel, MasksMayComeInAnyOrder) {
  auto masks = Mb4();
  std::swap(masks[0], masks[2]);
  auto fmb4 = GenerativeModel::Create(ThesisSourceModel("v"), 6.0, Fb4(), masks);
  ASSERT_TRUE(fmb4.ok());
  EXPECT_EQ(fmb4->masks()[0].output().column, 2);
}

TEST(GenerativeModel, RejectsWhatWouldMakeItUnusable) {
  EXPECT_FALSE(GenerativeModel::Create(ThesisSourceModel("v"), 0.0, Fb4(), Mb4()).ok());
  EXPECT_FALSE(GenerativeModel::Create(ThesisSourceModel("v"), std::nan(""), Fb4(), Mb4()).ok());
  auto recodings = Fb4();
  recodings.pop_back();
  auto no_recoding = GenerativeModel::Create(ThesisSourceModel("v"), 6.0, recodings, Mb4());
  ASSERT_FALSE(no_recoding.ok());
  EXPECT_NE(no_recoding.status().message().find("'gamma' has no recoding"), std::string::npos);
  auto masks = Mb4();
  masks[2] = masks[1];
  auto two_for_v = GenerativeModel::Create(ThesisSourceModel("v"), 6.0, Fb4(), masks);
  ASSERT_FALSE(two_for_v.ok());
  EXPECT_NE(two_for_v.status().message().find("has no mask"), std::string::npos);
  auto unknown = Fb4();
  unknown[0].variable = "d";
  EXPECT_FALSE(GenerativeModel::Create(ThesisSourceModel("v"), 6.0, unknown, Mb4()).ok());
  auto five_levels = Fb4();
  five_levels[0].recoding = *Recoding::Create(5, {-2, -1, 1, 2}, -3, 3);
  EXPECT_FALSE(GenerativeModel::Create(ThesisSourceModel("v"), 6.0, five_levels, Mb4()).ok());
  // A mask made for a source model whose third variable is an input does not fit.
  auto other = *SourceModel::Create({{"a", Role::kInput, 3},
                                     {"b", Role::kInput, 3},
                                     {"c", Role::kInput, 3},
                                     {"v", Role::kOutput, 3},
                                     {"gamma", Role::kOutput, 3}});
  auto foreign = Mb4();
  foreign[0] = *Mask::Create(other, M({{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, -1, 1, 0}}));
  EXPECT_FALSE(GenerativeModel::Create(ThesisSourceModel("v"), 6.0, Fb4(), foreign).ok());
}

}  // namespace
}  // namespace augur::reasoning
