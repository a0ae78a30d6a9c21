// A library value the service cannot compute with never reaches a monitor: each such
// mutation of a model (or rule) is refused by an import, reported by verify when it was
// written into the file behind the tool's back, and skipped by the service's
// LibraryReader with the model's name, the other models still loaded.
//
// The models are the thesis's FMB4 and FMB747 (thesis_models.h) with counts from
// made-up flights of 60 training and 50 normal rows (the sensed ones 40 and 30); their
// masks have 3 rows, so each sees 58 training and 48 normal windows.
#include <gtest/gtest.h>

#include <functional>

#include "augur/library/library.h"
#include "augur/library/library_reader.h"
#include "behind_the_back.h"
#include "process.h"
#include "thesis_models.h"

namespace augur::library {
namespace {

using testing::IdOf;
using testing::Sql;

struct Mutation {
  std::string what;
  std::function<void(v1::Model&)> in_file;  // the mutation of B747 in an exchange file
  std::string sql;                          // the same, on the stored B747 (model_id: B747's id)
  std::string message;                      // what the error says, model and field named
};

std::string Where(const std::string& condition) { return " WHERE model_id = " + IdOf("B747") + " AND " + condition; }

void OnceMore(v1::BehaviourCount& count) { count.set_count(count.count() + 1); }

std::vector<Mutation> Mutations() {
  return {
      {"an interval that asks for more rows than memory holds", [](v1::Model& m) { m.set_sampling_interval_s(1e-300); },
       "UPDATE model SET sampling_interval_s = 1e-300 WHERE name = 'B747'",
       "model 'B747': sampling_interval_s must be 0.1..60 s, the intervals the monitor runs; got 1e-300"},
      {"an interval that never leaves warming up", [](v1::Model& m) { m.set_sampling_interval_s(1e9); },
       "UPDATE model SET sampling_interval_s = 1e9 WHERE name = 'B747'",
       "model 'B747': sampling_interval_s must be 0.1..60 s, the intervals the monitor runs; got 1e+09"},
      {"a field telemetry does not carry",
       [](v1::Model& m) { m.mutable_variables(2)->set_telemetry_field("lift_newtons"); },
       "UPDATE variable SET telemetry_field = 'lift_newtons'" + Where("position = 2"),
       "model 'B747': variables[2] 'l': telemetry_field 'lift_newtons' is not a Telemetry channel (pde, ptr, "
       "elevator_rad,"},
      {"the sample time as a variable", [](v1::Model& m) { m.mutable_variables(3)->set_telemetry_field("t_s"); },
       "UPDATE variable SET telemetry_field = 't_s'" + Where("position = 3"),
       "model 'B747': variables[3] 'v': telemetry_field 't_s' is the sample's time, not a channel a model can read"},
      {"a measurement read as levels", [](v1::Model& m) { m.mutable_variables(0)->set_telemetry_field("lift_lbf"); },
       "UPDATE variable SET telemetry_field = 'lift_lbf'" + Where("position = 0"),
       "model 'B747': variables[0] 'pde': PREPROCESSING_LEVELS reads 'lift_lbf', which carries no levels (only pde, "
       "ptr do)"},
      {"an excitation of an unknown channel",
       [](v1::Model& m) {
         auto* e = m.add_excitation();
         e->set_telemetry_field("trim");
         e->set_rms_deviation(1);
       },
       "INSERT INTO excitation VALUES (" + IdOf("B747") + ", 'trim', 1.0)",
       "model 'B747': excitation[0] 'trim': telemetry_field 'trim' is not a Telemetry channel"},
      {"no training counts", [](v1::Model& m) { m.mutable_masks(1)->clear_training_counts(); },
       "DELETE FROM training_count" + Where("output = 'v'"),
       "model 'B747': masks[1] 'v'.training_counts: are missing: the behaviour table of the mask on the model's "
       "training flight"},
      {"no normal counts", [](v1::Model& m) { m.mutable_masks(2)->clear_normal_counts(); },
       "DELETE FROM normal_count" + Where("output = 'ga'"),
       "model 'B747': masks[2] 'ga'.normal_counts: are missing: the behaviour table of the mask on the model's "
       "normal flight"},
      {"no level counts", [](v1::Model& m) { m.mutable_variables(3)->clear_normal_level_counts(); },
       "DELETE FROM normal_level_count" + Where("variable_position = 3"),
       "model 'B747': variables[3] 'v': normal_level_counts are missing"},
      {"level counts of a variable too many", [](v1::Model& m) { m.mutable_variables(1)->add_normal_level_counts(0); },
       "INSERT INTO normal_level_count VALUES (" + IdOf("B747") + ", 1, 5, 0)",
       "model 'B747': variables[1] 'ptr': normal_level_counts must hold levels+2 = 5 counts (levels 0..n+1), got 6"},
      {"level counts of another flight",
       [](v1::Model& m) {
         auto* v = m.mutable_variables(4);
         v->set_normal_level_counts(2, v->normal_level_counts(2) + 1);
       },
       "UPDATE normal_level_count SET count = count + 1" + Where("variable_position = 4 AND level = 2"),
       "model 'B747': variables[4] 'ga': normal_level_counts add up to 51 rows, those of variables[0] 'pde' to 50: "
       "the counts of one normal flight must agree"},
      {"normal counts that disagree with the rows",
       [](v1::Model& m) { OnceMore(*m.mutable_masks(0)->mutable_normal_counts(0)); },
       "UPDATE normal_count SET count = count + 1" + Where("output = 'l' AND position = 0"),
       "model 'B747': masks[0] 'l'.normal_counts: add up to 49 windows, but a mask of 3 rows sees 48 of the normal "
       "flight's 50 rows (normal_level_counts)"},
      {"a level held more often than the normal flight has it",
       [](v1::Model& m) {  // three rows of level 1 of l moved to level 4: the total stays 50
         auto* l = m.mutable_variables(2);
         l->set_normal_level_counts(1, l->normal_level_counts(1) - 3);
         l->set_normal_level_counts(4, l->normal_level_counts(4) + 3);
       },
       "UPDATE normal_level_count SET count = count + CASE level WHEN 1 THEN -3 ELSE 3 END" +
           Where("variable_position = 2 AND level IN (1, 4)"),
       "model 'B747': masks[0] 'l'.normal_counts: hold level 1 of 'l' "},
      {"training counts of another flight",
       [](v1::Model& m) { OnceMore(*m.mutable_masks(2)->mutable_training_counts(0)); },
       "UPDATE training_count SET count = count + 1" + Where("output = 'ga' AND position = 0"),
       "model 'B747': masks[2] 'ga'.training_counts: add up to a training flight of 61 rows, those of masks[0] 'l' "
       "to 60: the masks of a model learn from one flight"},
      {"sensed counts of some masks only", [](v1::Model& m) { m.mutable_masks(1)->clear_sensed_training_counts(); },
       "DELETE FROM sensed_training_count" + Where("output = 'v'"),
       "model 'B747': masks[1] 'v'.sensed_training_counts: are missing, while other masks' or tables' sensed "
       "counts are there"},
      {"sensed counts of another flight",
       [](v1::Model& m) { OnceMore(*m.mutable_masks(2)->mutable_sensed_normal_counts(0)); },
       "UPDATE sensed_normal_count SET count = count + 1" + Where("output = 'ga' AND position = 0"),
       "model 'B747': masks[2] 'ga'.sensed_normal_counts: add up to a normal flight of 31 rows, those of "
       "masks[0] 'l' to 30: the masks of a model learn from one flight"},
      {"sensed counts of unnamed sensors", [](v1::Model& m) { m.mutable_provenance()->clear_sensors(); },
       "UPDATE model SET provenance = X'' WHERE name = 'B747'",
       "model 'B747': provenance.sensors: is empty, but the masks have sensed counts"},
      {"a behaviour counted twice",  // mb747_l sees 51 behaviours on the made-up flight; the copy comes last
       [](v1::Model& m) {
         auto* masks = m.mutable_masks(0);
         *masks->add_training_counts() = masks->training_counts(0);
       },
       "INSERT INTO training_count SELECT model_id, output, 1000, input_levels, output_level, count FROM "
       "training_count" +
           Where("output = 'l' AND position = 0"),
       "model 'B747': masks[0] 'l'.training_counts[51]: counts the same input levels and output level as "
       "training_counts[0]; a table lists each pair once"},
  };
}

// A rule on a misspelt feature: it would never hold.
v1::Rule MisspeltRule() {
  v1::Rule rule;
  rule.set_name("slow");
  auto* test = rule.add_conditions()->mutable_feature();
  test->set_feature("mean_airsped_ft_s");
  test->set_comparison(v1::COMPARISON_LESS);
  test->set_value(350);
  rule.mutable_target()->set_model("B747");
  rule.mutable_effect()->set_try_first(true);
  return rule;
}
constexpr const char* kMisspeltRuleMessage = "rule 'slow': conditions[0]: unknown feature 'mean_airsped_ft_s' (known: ";

class ModelMutation : public augur::testing::TempDirTest {
 protected:
  // A library of FMB4 and FMB747 (and `rule`, if given).
  void Store(const std::string& name, std::optional<v1::Rule> rule = std::nullopt) {
    auto library = Library::Open(Path(name), /*create=*/true);
    ASSERT_TRUE(library.ok()) << library.status().message();
    ASSERT_TRUE(library->Add(testing::ThesisB4()).ok());
    ASSERT_TRUE(library->Add(testing::ThesisB747()).ok());
    if (rule) {
      ASSERT_TRUE(library->AddRule(*rule).ok());
    }
  }
};

TEST_F(ModelMutation, EachIsRefusedAtImportLeavingTheLibraryAsItWas) {
  Store("library.db");
  auto library = Library::Open(Path("library.db"), false);
  const auto before = library->Export()->SerializeAsString();
  for (const auto& mutation : Mutations()) {
    v1::LibraryFile file;
    file.set_format_version(kFormatVersion);
    *file.add_models() = testing::ThesisB747();
    mutation.in_file(*file.mutable_models(0));
    const Status status = library->Import(file, ImportMode::kReplace);
    EXPECT_NE(status.message().find(mutation.message), std::string::npos) << mutation.what << ": " << status.message();
    EXPECT_EQ(library->Export()->SerializeAsString(), before) << mutation.what;
  }
  v1::LibraryFile file;
  file.set_format_version(kFormatVersion);
  *file.add_rules() = MisspeltRule();
  EXPECT_NE(library->Import(file, ImportMode::kAddOnly).message().find(kMisspeltRuleMessage), std::string::npos);
}

TEST_F(ModelMutation, EachWrittenBehindTheToolsBackIsReportedByVerifyAndSkippedAtLoad) {
  const auto mutations = Mutations();
  for (std::size_t k = 0; k < mutations.size(); ++k) {
    const Mutation& mutation = mutations[k];
    const std::string name = "library" + std::to_string(k) + ".db";
    Store(name);
    Sql(Path(name), mutation.sql);
    auto library = Library::Open(Path(name), false);
    ASSERT_TRUE(library.ok()) << mutation.what << ": " << library.status().message();
    const auto report = library->Verify();
    ASSERT_TRUE(report.ok()) << mutation.what;
    ASSERT_EQ(report->problems.size(), 1u) << mutation.what;
    EXPECT_NE(report->problems[0].find(mutation.message), std::string::npos)
        << mutation.what << ": " << report->problems[0];
    EXPECT_FALSE(report->damaged) << mutation.what << ": the file itself is sound";

    auto reader = LibraryReader::Open(Path(name));
    ASSERT_TRUE(reader.ok()) << mutation.what << ": " << reader.status().message();
    const auto snapshot = reader->snapshot();
    ASSERT_EQ(snapshot->skipped.size(), 1u) << mutation.what;
    EXPECT_EQ(snapshot->skipped[0].name, "B747") << mutation.what;
    EXPECT_EQ(snapshot->skipped[0].reason, report->problems[0]) << mutation.what;
    EXPECT_EQ(snapshot->Find("B747"), nullptr) << mutation.what << " reached the monitors";
    EXPECT_NE(snapshot->Find("B4"), nullptr) << mutation.what;
  }
}

TEST_F(ModelMutation, ARuleOnAnUnknownFeatureWrittenBehindTheToolsBackIsReportedAndSkipped) {
  v1::Rule rule = MisspeltRule();
  rule.mutable_conditions(0)->mutable_feature()->set_feature("mean_airspeed_ft_s");
  Store("library.db", rule);
  Sql(Path("library.db"), "UPDATE rule SET definition = ? WHERE name = 'slow'", MisspeltRule().SerializeAsString());
  auto library = Library::Open(Path("library.db"), false);
  const auto report = library->Verify();
  ASSERT_EQ(report->problems.size(), 1u);
  EXPECT_NE(report->problems[0].find(kMisspeltRuleMessage), std::string::npos) << report->problems[0];
  auto reader = LibraryReader::Open(Path("library.db"));
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  ASSERT_EQ(reader->snapshot()->skipped_rules.size(), 1u);
  EXPECT_EQ(reader->snapshot()->skipped_rules[0].name, "slow");
  EXPECT_EQ(reader->snapshot()->skipped_rules[0].reason, report->problems[0]);
  EXPECT_TRUE(reader->snapshot()->skipped.empty());
  EXPECT_TRUE(reader->snapshot()->rules.empty());
  EXPECT_EQ(reader->snapshot()->models.size(), 2u);
}

}  // namespace
}  // namespace augur::library
