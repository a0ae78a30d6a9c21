#include "augur/library/priority_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "augur/library/model_validation.h"
#include "augur/library/rule_features.h"
#include "thesis_models.h"

namespace augur::library {
namespace {

using testing::ThesisB4;

v1::Model Named(const std::string& name, int priority, const std::vector<std::string>& tags = {}) {
  v1::Model m = ThesisB4();
  m.set_name(name);
  m.set_priority(priority);
  m.clear_tags();
  for (auto& tag : tags) m.add_tags(tag);
  return m;
}

// The library of thesis 5.5 with the tags a curator might give it.
std::vector<v1::Model> ThesisLibrary() {
  return {Named("B4", 0, {"cruise"}), Named("B747", 0, {"accident", "slow"}), Named("B5", 0, {"accident"}),
          Named("B13", 0, {"accident"}), Named("B14", 0, {"accident"})};
}

v1::Rule Rule(const std::string& name, int order) {
  v1::Rule r;
  r.set_name(name);
  r.set_order(order);
  return r;
}

// A condition "`feature` < `value`" of `rule`.
void AddBelow(v1::Rule& rule, const std::string& feature, double value) {
  auto* test = rule.add_conditions()->mutable_feature();
  test->set_feature(feature);
  test->set_comparison(v1::COMPARISON_LESS);
  test->set_value(value);
}

std::vector<std::string> Order(const PriorityList& list) {
  std::vector<std::string> names;
  for (const auto& r : list.order) names.push_back(r.name);
  return names;
}

TEST(PriorityRules, EqualPrioritiesAreOrderedByName) {
  const auto list = Prioritise(ThesisLibrary(), {}, {});
  EXPECT_EQ(Order(list), (std::vector<std::string>{"B13", "B14", "B4", "B5", "B747"}));
  EXPECT_EQ(Explain(list),
            "1. B13  priority 0\n"
            "     library priority 0\n"
            "2. B14  priority 0\n"
            "     library priority 0\n"
            "     tied with B13 at priority 0: after it by name\n"
            "3. B4  priority 0\n"
            "     library priority 0\n"
            "     tied with B14 at priority 0: after it by name\n"
            "4. B5  priority 0\n"
            "     library priority 0\n"
            "     tied with B4 at priority 0: after it by name\n"
            "5. B747  priority 0\n"
            "     library priority 0\n"
            "     tied with B5 at priority 0: after it by name\n");
}

TEST(PriorityRules, FeatureConditionRaisesTheSlowModelAndExcludesTheCruise) {
  // After the B747 accident the speed halves (thesis 5.4): v ≈ 245 ft/s.
  v1::Rule slow = Rule("slow-flight", 1);
  AddBelow(slow, "mean_airspeed_ft_s", 350);
  slow.mutable_target()->set_tag("slow");
  slow.mutable_effect()->set_raise(10);
  slow.set_reason("only the B747 flies this slowly");
  v1::Rule not_cruise = Rule("not-cruise", 2);
  *not_cruise.add_conditions() = slow.conditions(0);
  not_cruise.mutable_target()->set_model("B4");
  not_cruise.mutable_effect()->set_exclude(true);

  ConsultationContext context;
  context.features["mean_airspeed_ft_s"] = 245;
  const auto list = Prioritise(ThesisLibrary(), std::vector{not_cruise, slow}, context);
  EXPECT_EQ(Order(list), (std::vector<std::string>{"B747", "B13", "B14", "B5"}));
  EXPECT_EQ(list.order[0].priority, 10);
  EXPECT_EQ(list.order[0].reasons[1],
            "rule 'slow-flight' (mean_airspeed_ft_s 245 < 350): only the B747 flies this slowly "
            "raises by 10");
  ASSERT_EQ(list.excluded.size(), 1u);
  EXPECT_EQ(list.excluded[0].name, "B4");
  EXPECT_EQ(list.excluded[0].reasons[1], "rule 'not-cruise' (mean_airspeed_ft_s 245 < 350) excludes it");

  // At cruise speed neither rule applies.
  context.features["mean_airspeed_ft_s"] = 500;
  EXPECT_EQ(Order(Prioritise(ThesisLibrary(), std::vector{not_cruise, slow}, context)).size(), 5u);
}

TEST(PriorityRules, PutAsideModelBoostsItsLookAlike) {
  // Thesis 5.7: B5 and B13 forecast each other's data well; when B5 was put aside,
  // try B13 next before anything else.
  v1::Rule rule = Rule("b13-after-b5", 0);
  rule.add_conditions()->mutable_outcome()->set_model("B5");
  rule.mutable_conditions(0)->mutable_outcome()->set_verdict(v1::VERDICT_PUT_ASIDE);
  rule.mutable_target()->set_model("B13");
  rule.mutable_effect()->set_try_first(true);
  ConsultationContext context;
  context.outcomes["B5"] = v1::VERDICT_PUT_ASIDE;
  const auto list = Prioritise(ThesisLibrary(), std::vector{rule}, context);
  EXPECT_EQ(list.order[0].name, "B13");
  EXPECT_TRUE(list.order[0].tried_first);
  EXPECT_EQ(list.order[0].reasons.back(), "rule 'b13-after-b5' (B5 was put aside) tries it first");
  // A different verdict does not trigger it.
  context.outcomes["B5"] = v1::VERDICT_REJECTED;
  EXPECT_FALSE(Prioritise(ThesisLibrary(), std::vector{rule}, context).order[0].tried_first);
}

TEST(PriorityRules, RulesApplyInOrderAndLaterRulesSeeEarlierChanges) {
  std::vector<v1::Model> models = ThesisLibrary();
  models[2].set_priority(5);  // B5
  v1::Rule lower = Rule("a-lower-b5", 1);
  lower.mutable_target()->set_model("B5");
  lower.mutable_effect()->set_lower(7);
  v1::Rule raise = Rule("b-raise-accidents", 2);
  raise.mutable_target()->set_tag("accident");
  raise.mutable_effect()->set_raise(1);
  v1::Rule exclude_all = Rule("c-exclude", 3);
  exclude_all.add_conditions()->set_aircraft_tag("grounded");
  exclude_all.mutable_target()->set_all(true);
  exclude_all.mutable_effect()->set_exclude(true);
  const auto list = Prioritise(models, std::vector{exclude_all, raise, lower}, {});
  // B5: 5 - 7 + 1 = -1, the accidents at 1, B4 at 0.
  EXPECT_EQ(Order(list), (std::vector<std::string>{"B13", "B14", "B747", "B4", "B5"}));
  EXPECT_EQ(list.order.back().priority, -1);
  ConsultationContext grounded;
  grounded.aircraft_tags.insert("grounded");
  EXPECT_TRUE(Prioritise(models, std::vector{exclude_all}, grounded).order.empty());
}

TEST(PriorityRules, DisabledModelsAreNotTried) {
  std::vector<v1::Model> models = ThesisLibrary();
  models[0].set_enabled(false);
  const auto list = Prioritise(models, {}, {});
  EXPECT_EQ(list.order.size(), 4u);
  ASSERT_EQ(list.excluded.size(), 1u);
  EXPECT_EQ(list.excluded[0].reasons.back(), "disabled");
}

TEST(PriorityRules, ContextTextNamesItsBadItem) {
  ConsultationContext context;
  ASSERT_TRUE(ParseContext("mean_airspeed_ft_s=245,tag=cruise,outcome:B5=put_aside", context).ok());
  EXPECT_EQ(context.features.at("mean_airspeed_ft_s"), 245);
  EXPECT_TRUE(context.aircraft_tags.count("cruise"));
  EXPECT_EQ(context.outcomes.at("B5"), v1::VERDICT_PUT_ASIDE);
  EXPECT_NE(ParseContext("mean_airspeed_ft_s=fast", context).message().find("'fast' is not a finite number"),
            std::string::npos);
  EXPECT_NE(ParseContext("outcome:B5=maybe", context).message().find("verdict"), std::string::npos);
  EXPECT_FALSE(ParseContext("lonely", context).ok());
}

}  // namespace
}  // namespace augur::library

namespace augur::library {
namespace {

TEST(RuleValidation, EffectsAndSelectorsThatDoNothingAreRefused) {
  const std::set<std::string, std::less<>> models = {"B4"};
  v1::Rule rule;
  rule.set_name("r");
  rule.mutable_target()->set_model("B4");
  rule.mutable_effect()->set_exclude(false);
  EXPECT_NE(ValidateRule(rule, models).message().find("exclude: false does nothing"), std::string::npos);
  rule.mutable_effect()->set_try_first(false);
  EXPECT_NE(ValidateRule(rule, models).message().find("try_first: false"), std::string::npos);
  rule.mutable_effect()->set_raise(1);
  rule.mutable_target()->set_all(false);
  EXPECT_NE(ValidateRule(rule, models).message().find("all: false selects nothing"), std::string::npos);
}

TEST(RuleFeatures, AreTheMeanAndTheChangeOfEveryTelemetryChannelButTheTime) {
  const auto known = KnownRuleFeatures();
  ASSERT_EQ(known.size(), 30u);  // augur.idl's 15 channels after time_s
  EXPECT_EQ(known.front(), "mean_pde");
  EXPECT_EQ(known[1], "change_pde");
  EXPECT_EQ(known.back(), "change_range_ft");
  EXPECT_TRUE(CheckRuleFeature("mean_airspeed_ft_s").ok());
  EXPECT_FALSE(CheckRuleFeature("mean_t_s").ok());
}

TEST(RuleValidation, AMisspeltFeatureIsRefusedNamingTheKnownOnes) {
  v1::Rule rule = Rule("slow", 0);
  AddBelow(rule, "mean_airsped_ft_s", 350);
  rule.mutable_target()->set_all(true);
  rule.mutable_effect()->set_try_first(true);
  const std::string message = ValidateRule(rule, {}).message();
  EXPECT_EQ(message.substr(0, message.find(" (known: ")),
            "rule 'slow': conditions[0]: unknown feature 'mean_airsped_ft_s'");
  EXPECT_NE(message.find("mean_airspeed_ft_s, change_airspeed_ft_s"), std::string::npos) << message;
  ConsultationContext context;
  EXPECT_NE(ParseContext("mean_airsped_ft_s=245", context).message().find("unknown feature 'mean_airsped_ft_s'"),
            std::string::npos);
}

TEST(RuleValidation, PrioritiesStayFarFromOverflow) {
  const std::set<std::string, std::less<>> models = {"B4"};
  v1::Rule rule;
  rule.set_name("boost");
  rule.mutable_target()->set_model("B4");
  rule.mutable_effect()->set_raise(2147483647);
  EXPECT_NE(ValidateRule(rule, models).message().find("effect.raise must be within"), std::string::npos);
  v1::Model model = testing::ThesisB4();
  model.set_priority(-2147483647);
  EXPECT_NE(ValidateModel(model).message().find("priority must be within"), std::string::npos);
}

TEST(ModelValidation, LimitsOfALevelsVariableMustBeFinite) {
  v1::Model model = testing::ThesisB4();
  model.mutable_variables(0)->set_lower_limit(std::nan(""));
  EXPECT_EQ(ValidateModel(model).message(),
            "model 'B4': variables[0] 'pde': lower_limit and upper_limit must be finite");
}

}  // namespace
}  // namespace augur::library
