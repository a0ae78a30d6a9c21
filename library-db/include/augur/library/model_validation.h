// Field-by-field validation of library models and rules, and their translation into
// the engine's types. Every model that enters the library, from the CLI, an import
// or a learning run, passes through ValidateModel; `verify` runs it again on what is
// stored, and the service's LibraryReader before a model can reach a monitor. Errors
// name the model, the item and the field:
//   model 'B4': variables[2] 'l': inner_landmarks must be strictly increasing
//
// Beyond the shape, a model must be one the service can run: an interval within the
// supported range, every variable reading a Telemetry channel (one carrying levels
// when it is read as levels), the training and normal-flight counts a consultation
// scores with present and consistent with each other (model_counts.h), and rules that
// test known features only (rule_features.h).
//
// Thread safety: pure functions.
#pragma once

#include <set>
#include <string>

#include "augur/idl/library.pb.h"
#include "augur/reasoning/generative_model.h"
#include "augur/reasoning/mask.h"
#include "augur/status.h"

namespace augur::library {

// Priorities and the rules' raise/lower stay within this, so their sums cannot overflow.
inline constexpr int kMaxPriority = 1'000'000;

// The sampling intervals the monitor runs (the thesis's models use 6..19 s). Below
// 0.1 s a row per sample costs more than the monitor's budget per sample (and 1e-300
// asks the grid resampler for more rows than memory holds); above 60 s a model's
// 200-row warm-up takes over 3 hours and a consultation's 210 rows over 3.5 hours of
// flight, so an aircraft would stay warming up for most of a flight.
inline constexpr double kMinSamplingInterval_s = 0.1;
inline constexpr double kMaxSamplingInterval_s = 60;

Status ValidateModel(const v1::Model& model);

// Model, rule and tag names: 1..64 characters of A-Z a-z 0-9 _ . -
Status ValidateName(const std::string& name, const std::string& what);

// A rule's own fields, and that every model it names is in `model_names`.
Status ValidateRule(const v1::Rule& rule, const std::set<std::string, std::less<>>& model_names);

// The source model of a library model (validated by ValidateModel first).
Result<reasoning::SourceModel> ToSourceModel(const v1::Model& model);
Result<reasoning::Mask> ToMask(const reasoning::SourceModel& source, const v1::MaskMatrix& mask);
v1::MaskMatrix FromMask(const reasoning::Mask& mask);

// What the monitor runs: source model, interval, recodings, one mask per output.
Result<reasoning::GenerativeModel> ToGenerativeModel(const v1::Model& model);

}  // namespace augur::library
