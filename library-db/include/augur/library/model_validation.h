// Field-by-field validation of library models and rules, and their translation into
// the engine's types. Every model that enters the library, from the CLI, an import
// or a learning run, passes through ValidateModel; `verify` runs it again on what is
// stored. Errors name the model, the item and the field:
//   model 'B4': variables[2] 'l': inner_landmarks must be strictly increasing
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

namespace v1 = ::augur::library::v1;

// Priorities and the rules' raise/lower stay within this, so their sums cannot overflow.
inline constexpr int kMaxPriority = 1'000'000;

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
