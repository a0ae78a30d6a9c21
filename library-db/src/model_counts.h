// The counts a consultation scores a model with (idl/library.proto): per mask its
// behaviour table on the model's training flight (training_counts) and on its normal
// flight (normal_counts), per variable the levels of the normal flight
// (normal_level_counts). The service's forecasts take the training counts as their
// prior and its scores measure data against the normal flight's counts
// (service/src/transition_model.cpp, augur_score.cpp): a model without them would be
// scored against nothing, one with counts that cannot come from one pair of flights
// against figures that mean nothing.
//
// Consistent means what the learner (learning.cpp) makes:
// - every variable's normal_level_counts add up to the same N, the normal flight's rows;
// - a mask of r rows sees N - (r - 1) windows of the normal flight: its normal_counts
//   add up to that, and no cell of the mask holds a level more often than the level
//   occurs on the normal flight;
// - the training_counts of every mask add up to T - (r - 1) for the one training flight
//   of T rows;
// - each pair of input levels and output level is counted once per table, with levels
//   within the variables' 0..n+1;
// - the sensed tables (the same flights through noisy sensors, which a watch on a noisy
//   feed reads) are optional, but then there for every mask, with provenance.sensors
//   naming the profile, and each of the two counts one flight for all masks.
//
// Thread safety: pure functions.
#pragma once

#include <string>

#include "augur/idl/library.pb.h"
#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::library {

// `model`'s masks and variables have been validated against `source` already; errors
// start with `where` (the model) and name the mask or variable and the field.
Status ValidateCounts(const v1::Model& model, const reasoning::SourceModel& source, const std::string& where);

}  // namespace augur::library
