// The thesis's generative models as library entries, written from the printed
// from-matrices and masks (FMB4: section 5.3, FMB747: section 5.4), for the library's
// tests.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "augur/idl/library.pb.h"
#include "augur/library/model_validation.h"
#include "augur/reasoning/behaviour_table.h"

namespace augur::library::testing {

namespace v1 = ::augur::library::v1;

inline v1::Variable Levels(const std::string& name, const std::string& field) {
  v1::Variable v;
  v.set_name(name);
  v.set_role(v1::ROLE_INPUT);
  v.set_telemetry_field(field);
  v.set_preprocessing(v1::PREPROCESSING_LEVELS);
  v.set_levels(3);
  return v;
}

// A from-matrix of three levels: outer limits and the two inner landmarks.
inline v1::Variable Deviation(const std::string& name, const std::string& field, double lower, double inner1,
                              double inner2, double upper) {
  v1::Variable v;
  v.set_name(name);
  v.set_role(v1::ROLE_OUTPUT);
  v.set_telemetry_field(field);
  v.set_preprocessing(v1::PREPROCESSING_DEVIATION);
  v.set_levels(3);
  v.add_inner_landmarks(inner1);
  v.add_inner_landmarks(inner2);
  v.set_lower_limit(lower);
  v.set_upper_limit(upper);
  return v;
}

inline v1::RankedMask Mask(std::initializer_list<std::initializer_list<int>> rows) {
  v1::RankedMask ranked;
  auto* m = ranked.mutable_mask();
  m->set_rows(static_cast<unsigned>(rows.size()));
  m->set_columns(static_cast<unsigned>(rows.begin()->size()));
  for (const auto& row : rows)
    for (int cell : row) m->add_cells(cell);
  return ranked;
}

inline void AddMasks(v1::Model& model, const std::string& output, v1::RankedMask mask) {
  auto* entry = model.add_masks();
  entry->set_output(output);
  *entry->mutable_mask() = std::move(mask);
}

// A made-up flight of `rows` rows over `m`'s variables: the levels 1..3 cycle at a pace
// of their own in each column.
inline reasoning::QualitativeSeries MadeUpFlight(const v1::Model& m, int rows, int seed) {
  std::vector<int> levels;
  std::vector<std::vector<reasoning::Level>> columns;
  for (int c = 0; c < m.variables_size(); ++c) {
    levels.push_back(static_cast<int>(m.variables(c).levels()));
    auto& column = columns.emplace_back();
    for (int r = 0; r < rows; ++r) column.push_back(static_cast<reasoning::Level>(1 + (r / (c + 1) + r * seed) % 3));
  }
  return *reasoning::QualitativeSeries::FromColumns(std::move(levels), std::move(columns));
}

// The counts a consultation scores with, which the thesis does not print and the library
// requires: each mask's behaviour tables and the variables' level counts on made-up
// training and normal flights, counted by the engine's own behaviour tables as the
// learner counts them, so that they are consistent with each other; the sensed tables
// (optional) on made-up flights of 40 and 30 rows, said to be `typical` sensors'.
inline void AddMadeUpCounts(v1::Model& m) {
  const auto training = MadeUpFlight(m, 60, 1), normal = MadeUpFlight(m, 50, 2);
  const auto sensed_training = MadeUpFlight(m, 40, 3), sensed_normal = MadeUpFlight(m, 30, 4);
  m.mutable_provenance()->set_sensors("typical");
  const auto source = *ToSourceModel(m);
  for (int c = 0; c < m.variables_size(); ++c) {
    std::vector<std::uint64_t> counts(m.variables(c).levels() + 2, 0);
    for (int r = 0; r < normal.rows(); ++r) ++counts[normal.at(r, c)];
    for (auto count : counts) m.mutable_variables(c)->add_normal_level_counts(count);
  }
  for (auto& masks : *m.mutable_masks()) {
    const auto mask = *ToMask(source, masks.mask().mask());
    const std::pair<const reasoning::QualitativeSeries*, google::protobuf::RepeatedPtrField<v1::BehaviourCount>*>
        tables[] = {{&training, masks.mutable_training_counts()},
                    {&normal, masks.mutable_normal_counts()},
                    {&sensed_training, masks.mutable_sensed_training_counts()},
                    {&sensed_normal, masks.mutable_sensed_normal_counts()}};
    for (const auto& [flight, counts] : tables) {
      const auto table = reasoning::BehaviourTable::Build(mask, *flight);
      EXPECT_TRUE(table.ok()) << table.status().message();
      for (const auto& transition : table->Transitions()) {
        auto* count = counts->Add();
        for (int level : transition.input_levels) count->add_input_levels(static_cast<unsigned>(level));
        count->set_output_level(static_cast<unsigned>(transition.output_level));
        count->set_count(static_cast<std::uint64_t>(transition.count));
      }
    }
  }
}

// `m` as a library before schema version 2 held it: without its counts.
inline v1::Model WithoutCounts(v1::Model m) {
  for (auto& v : *m.mutable_variables()) v.clear_normal_level_counts();
  m.mutable_provenance()->clear_sensors();
  for (auto& masks : *m.mutable_masks()) {
    masks.clear_training_counts();
    masks.clear_normal_counts();
    masks.clear_sensed_training_counts();
    masks.clear_sensed_normal_counts();
  }
  return m;
}

// FMB4 = {mb4, sintb4 = 6, fb4} of thesis 5.3, with made-up counts.
inline v1::Model ThesisB4() {
  v1::Model m;
  m.set_name("B4");
  m.set_description("normal cruise (thesis 5.3)");
  m.set_sampling_interval_s(6);
  m.set_enabled(true);
  *m.add_variables() = Levels("pde", "pde");
  *m.add_variables() = Levels("ptr", "ptr");
  *m.add_variables() = Deviation("l", "lift_lbf", -1.1e4, -0.1101e4, 0.1059e4, 1.1e4);
  *m.add_variables() = Deviation("v", "airspeed_ft_s", -7.5, -0.7844, 0.7376, 7.5);
  *m.add_variables() = Deviation("ga", "flight_path_rad", -0.012, -0.0013, 0.0013, 0.012);
  AddMasks(m, "l", Mask({{-1, 0, 0, 0, -2}, {-3, -4, 0, 0, 0}, {0, 0, 1, 0, 0}}));
  AddMasks(m, "v", Mask({{-1, 0, 0, 0, 0}, {0, -2, 0, -3, 0}, {0, 0, 0, 1, 0}}));
  AddMasks(m, "ga", Mask({{0, 0, 0, 0, 0}, {-1, 0, 0, -2, -3}, {0, 0, 0, 0, 1}}));
  m.add_tags("cruise");
  m.add_tags("b4");
  AddMadeUpCounts(m);
  return m;
}

// FMB747 = {mb747, sintb747 = 11, fb747} of thesis 5.4, with made-up counts.
inline v1::Model ThesisB747() {
  v1::Model m;
  m.set_name("B747");
  m.set_description("power approach configuration of a B747 (thesis 5.4)");
  m.set_sampling_interval_s(11);
  m.set_enabled(true);
  *m.add_variables() = Levels("pde", "pde");
  *m.add_variables() = Levels("ptr", "ptr");
  *m.add_variables() = Deviation("l", "lift_lbf", -1.6029e4, -0.2137e4, 0.2113e4, 1.3981e4);
  *m.add_variables() = Deviation("v", "airspeed_ft_s", -5.9153, -1.0733, 1.0150, 6.1723);
  *m.add_variables() = Deviation("ga", "flight_path_rad", -0.0278, -0.0050, 0.0050, 0.0290);
  AddMasks(m, "l", Mask({{0, 0, 0, 0, 0}, {-1, 0, 0, -2, -3}, {0, 0, 1, 0, 0}}));
  AddMasks(m, "v", Mask({{0, 0, 0, 0, 0}, {-1, -2, 0, 0, -3}, {0, 0, 0, 1, 0}}));
  AddMasks(m, "ga", Mask({{-1, 0, 0, 0, 0}, {-2, -3, -4, 0, 0}, {0, 0, 0, 0, 1}}));
  m.add_tags("accident");
  AddMadeUpCounts(m);
  return m;
}

// FMB4 with every optional field filled, to check round trips field by field.
inline v1::Model FullyFilledB4() {
  v1::Model m = ThesisB4();
  m.mutable_provenance()->set_method("scenario");
  m.mutable_provenance()->set_scenario("--aircraft B4 --inpt 2 --tmx 15000 --cint 6");
  m.mutable_provenance()->add_seeds(555);
  m.mutable_provenance()->add_recordings("shaken.csv");
  m.mutable_provenance()->set_learned_at_utc("2026-12-14T01:02:03Z");
  m.mutable_provenance()->set_tool_version("augur-library 0.1.0");
  m.mutable_strategy()->set_text("keep the cruise");
  (*m.mutable_strategy()->mutable_parameters())["KTH"] = 0.25;
  (*m.mutable_strategy()->mutable_parameters())["KU"] = 40.0;
  m.set_priority(-3);
  for (auto& masks : *m.mutable_masks()) {
    masks.mutable_mask()->set_entropy_hm(0.1 / 3.0);  // not representable in decimal
    masks.mutable_mask()->set_entropy_hr(1.0 - 0.1 / 3.0 / 1.584962500721156);
    masks.mutable_mask()->set_quality(0.123456789012345678);
    *masks.add_runner_ups() = masks.mask();
  }
  auto* elevator = m.add_excitation();
  elevator->set_telemetry_field("elevator_trim_rad");
  elevator->set_rms_deviation(0.1 / 3.0 * 0.0245);
  auto* thrust = m.add_excitation();
  thrust->set_telemetry_field("thrust_trim_lbf");
  thrust->set_rms_deviation(2449.489742783178);
  return m;
}

}  // namespace augur::library::testing
