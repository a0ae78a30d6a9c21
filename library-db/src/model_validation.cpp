#include "augur/library/model_validation.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "augur/library/rule_features.h"
#include "augur/number_text.h"
#include "augur/telemetry_channels.h"
#include "model_counts.h"

namespace augur::library {
namespace {

using reasoning::Role;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

Status CheckPriority(const std::string& where, const char* field, std::int64_t value) {
  if (value < -kMaxPriority || value > kMaxPriority)
    return Status::InvalidArgument(where + ": " + field + " must be within ±" + std::to_string(kMaxPriority));
  return Status::Ok();
}

bool ValidName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

Status Invalid(const std::string& where, const std::string& what) {
  return Status::InvalidArgument(where + ": " + what);
}

// The channels a model may read, in recording order: all but the time, or those that
// carry levels.
std::string ChannelNames(bool levels_only) {
  std::string names;
  for (const auto& channel : kTelemetryChannels)
    if (channel.name != kTelemetryTimeChannel && (channel.levels() || !levels_only))
      names += (names.empty() ? "" : ", ") + std::string(channel.name);
  return names;
}

// The Telemetry channel a variable or an excitation reads: a real channel, not the
// time. A model reading another name would have every aircraft's samples refused.
Result<const TelemetryChannelSpec*> ChannelOf(const std::string& field, const std::string& where) {
  if (field.empty()) return Invalid(where, "telemetry_field is empty");
  if (field == kTelemetryTimeChannel)
    return Invalid(where, "telemetry_field '" + field + "' is the sample's time, not a channel a model can read");
  const TelemetryChannelSpec* channel = FindTelemetryChannel(field);
  if (!channel)
    return Invalid(where, "telemetry_field '" + field + "' is not a Telemetry channel (" + ChannelNames(false) + ")");
  return channel;
}

Status ValidateVariable(const v1::Variable& v, const std::string& where) {
  if (v.name().empty()) return Invalid(where, "name is empty");
  if (!std::isfinite(v.lower_limit()) || !std::isfinite(v.upper_limit()))
    return Invalid(where, "lower_limit and upper_limit must be finite");
  if (v.has_normal_mean() && !std::isfinite(v.normal_mean())) return Invalid(where, "normal_mean must be finite");
  if (v.role() != v1::ROLE_INPUT && v.role() != v1::ROLE_OUTPUT)
    return Invalid(where, "role must be ROLE_INPUT or ROLE_OUTPUT");
  AUGUR_ASSIGN_OR_RETURN(auto channel, ChannelOf(v.telemetry_field(), where));
  if (v.levels() < 2 || v.levels() > static_cast<unsigned>(reasoning::kMaxLevels))
    return Invalid(
        where, "levels must be 2.." + std::to_string(reasoning::kMaxLevels) + ", got " + std::to_string(v.levels()));
  switch (v.preprocessing()) {
    case v1::PREPROCESSING_LEVELS:
      if (v.inner_landmarks_size() != 0)
        return Invalid(where, "inner_landmarks must be empty for PREPROCESSING_LEVELS");
      // The service refuses every sample whose level channels do not hold whole levels:
      // lift_lbf read as levels would refuse every aircraft's samples.
      if (!channel->levels())
        return Invalid(where, "PREPROCESSING_LEVELS reads '" + v.telemetry_field() +
                                  "', which carries no levels (only " + ChannelNames(/*levels_only=*/true) + " do)");
      return Status::Ok();
    case v1::PREPROCESSING_DEVIATION:
    case v1::PREPROCESSING_RAW: break;
    default: return Invalid(where, "preprocessing must be LEVELS, DEVIATION or RAW");
  }
  if (v.inner_landmarks_size() != static_cast<int>(v.levels()) - 1)
    return Invalid(where, "inner_landmarks must hold levels-1 = " + std::to_string(v.levels() - 1) + " values, got " +
                              std::to_string(v.inner_landmarks_size()));
  auto recoding = reasoning::Recoding::Create(static_cast<int>(v.levels()),
                                              {v.inner_landmarks().begin(), v.inner_landmarks().end()}, v.lower_limit(),
                                              v.upper_limit());
  if (!recoding.ok()) return Invalid(where, recoding.status().message());
  return Status::Ok();
}

Status ValidateRankedMask(const reasoning::SourceModel& source, const v1::RankedMask& ranked, const std::string& output,
                          const std::string& where) {
  if (!ranked.has_mask()) return Invalid(where, "mask is missing");
  auto mask = ToMask(source, ranked.mask());
  if (!mask.ok()) return Invalid(where + ".mask", mask.status().message());
  const auto& out = source.variable(mask->output().column);
  if (out.name != output)
    return Invalid(where + ".mask", "its output is " + Quoted(out.name) + ", not " + Quoted(output));
  for (const auto& [field, value] :
       {std::pair{"entropy_hm", ranked.entropy_hm()}, std::pair{"entropy_hr", ranked.entropy_hr()},
        std::pair{"quality", ranked.quality()}})
    if (!std::isfinite(value)) return Invalid(where, std::string(field) + " must be finite");
  return Status::Ok();
}

}  // namespace

Status ValidateName(const std::string& name, const std::string& what) {
  if (ValidName(name)) return Status::Ok();
  return Status::InvalidArgument(what + " '" + name + "': a name must be 1..64 characters of A-Z a-z 0-9 _ . -");
}

Result<reasoning::SourceModel> ToSourceModel(const v1::Model& model) {
  std::vector<reasoning::Variable> variables;
  for (const auto& v : model.variables())
    variables.push_back(
        {v.name(), v.role() == v1::ROLE_OUTPUT ? Role::kOutput : Role::kInput, static_cast<int>(v.levels())});
  return reasoning::SourceModel::Create(std::move(variables));
}

Result<reasoning::Mask> ToMask(const reasoning::SourceModel& source, const v1::MaskMatrix& m) {
  if (m.rows() < 1 || m.rows() > 64)
    return Status::InvalidArgument("rows must be 1..64, got " + std::to_string(m.rows()));
  if (m.columns() != static_cast<unsigned>(source.size()))
    return Status::InvalidArgument("columns must be the " + std::to_string(source.size()) + " variables, got " +
                                   std::to_string(m.columns()));
  if (m.cells_size() != static_cast<int>(m.rows() * m.columns()))
    return Status::InvalidArgument("cells must hold rows x columns = " + std::to_string(m.rows() * m.columns()) +
                                   " values, got " + std::to_string(m.cells_size()));
  reasoning::MaskMatrix matrix(m.rows(), m.columns());
  for (int i = 0; i < m.cells_size(); ++i)
    matrix(i / static_cast<int>(m.columns()), i % static_cast<int>(m.columns())) = m.cells(i);
  return reasoning::Mask::Create(source, matrix);
}

v1::MaskMatrix FromMask(const reasoning::Mask& mask) {
  v1::MaskMatrix m;
  const reasoning::MaskMatrix matrix = mask.matrix();
  m.set_rows(static_cast<unsigned>(matrix.rows()));
  m.set_columns(static_cast<unsigned>(matrix.cols()));
  for (int r = 0; r < matrix.rows(); ++r)
    for (int c = 0; c < matrix.cols(); ++c) m.add_cells(matrix(r, c));
  return m;
}

Status ValidateModel(const v1::Model& model) {
  const std::string where = "model " + Quoted(model.name());
  if (!ValidName(model.name())) return Invalid(where, "name must be 1..64 characters of A-Z a-z 0-9 _ . -");
  if (!(model.sampling_interval_s() >= kMinSamplingInterval_s && model.sampling_interval_s() <= kMaxSamplingInterval_s))
    return Invalid(where, "sampling_interval_s must be " + FormatNumber(kMinSamplingInterval_s) + ".." +
                              FormatNumber(kMaxSamplingInterval_s) + " s, the intervals the monitor runs; got " +
                              FormatNumber(model.sampling_interval_s()));
  AUGUR_RETURN_IF_ERROR(CheckPriority(where, "priority", model.priority()));
  if (model.variables().empty()) return Invalid(where, "variables are missing");
  bool seen_output = false;
  for (int i = 0; i < model.variables_size(); ++i) {
    const auto& v = model.variables(i);
    const std::string at = where + ": variables[" + std::to_string(i) + "] " + Quoted(v.name());
    AUGUR_RETURN_IF_ERROR(ValidateVariable(v, at));
    if (v.role() == v1::ROLE_OUTPUT) seen_output = true;
    if (v.role() == v1::ROLE_INPUT && seen_output) return Invalid(at, "inputs must come before the outputs");
  }
  auto source = ToSourceModel(model);
  if (!source.ok()) return Invalid(where + ": variables", source.status().message());

  std::set<std::string, std::less<>> covered;
  for (int i = 0; i < model.masks_size(); ++i) {
    const auto& masks = model.masks(i);
    const std::string at = where + ": masks[" + std::to_string(i) + "] " + Quoted(masks.output());
    auto column = source->column(masks.output());
    if (!column.ok() || !source->is_output(*column)) return Invalid(at, "output must name an output variable");
    if (!covered.insert(masks.output()).second) return Invalid(at, "output has a second entry");
    AUGUR_RETURN_IF_ERROR(ValidateRankedMask(*source, masks.mask(), masks.output(), at));
    for (int k = 0; k < masks.runner_ups_size(); ++k)
      AUGUR_RETURN_IF_ERROR(ValidateRankedMask(*source, masks.runner_ups(k), masks.output(),
                                               at + ": runner_ups[" + std::to_string(k) + "]"));
  }
  for (int column : source->output_columns())
    if (!covered.count(source->variable(column).name))
      return Invalid(where + ": masks", "output " + Quoted(source->variable(column).name) + " has no mask");
  AUGUR_RETURN_IF_ERROR(ValidateCounts(model, *source, where));

  for (int i = 0; i < model.excitation_size(); ++i) {
    const auto& e = model.excitation(i);
    const std::string at = where + ": excitation[" + std::to_string(i) + "] " + Quoted(e.telemetry_field());
    if (auto channel = ChannelOf(e.telemetry_field(), at); !channel.ok()) return channel.status();
    if (i > 0 && !(model.excitation(i - 1).telemetry_field() < e.telemetry_field()))
      return Invalid(at, "excitation must be sorted by telemetry_field, each field once");
    if (!std::isfinite(e.rms_deviation()) || e.rms_deviation() <= 0)
      return Invalid(at, "rms_deviation must be positive and finite");
  }
  std::set<std::string, std::less<>> tags;
  for (const auto& tag : model.tags()) {
    if (!ValidName(tag)) return Invalid(where + ": tags", Quoted(tag) + " is not a valid tag");
    if (!tags.insert(tag).second) return Invalid(where + ": tags", Quoted(tag) + " is repeated");
  }
  for (const auto& [name, value] : model.strategy().parameters()) {
    if (name.empty()) return Invalid(where + ": strategy.parameters", "a name is empty");
    if (!std::isfinite(value)) return Invalid(where + ": strategy.parameters", Quoted(name) + " must be finite");
  }
  return Status::Ok();
}

Status ValidateRule(const v1::Rule& rule, const std::set<std::string, std::less<>>& models) {
  const std::string where = "rule " + Quoted(rule.name());
  if (!ValidName(rule.name())) return Invalid(where, "name must be 1..64 characters of A-Z a-z 0-9 _ . -");
  for (int i = 0; i < rule.conditions_size(); ++i) {
    const auto& clause = rule.conditions(i);
    const std::string at = where + ": conditions[" + std::to_string(i) + "]";
    switch (clause.test_case()) {
      case v1::Clause::kFeature:
        if (Status known = CheckRuleFeature(clause.feature().feature()); !known.ok())
          return Invalid(at, known.message());
        if (clause.feature().comparison() == v1::COMPARISON_UNSPECIFIED) return Invalid(at, "comparison is missing");
        if (!std::isfinite(clause.feature().value())) return Invalid(at, "value must be finite");
        break;
      case v1::Clause::kAircraftTag:
        if (clause.aircraft_tag().empty()) return Invalid(at, "aircraft_tag is empty");
        break;
      case v1::Clause::kOutcome:
        if (!models.count(clause.outcome().model()))
          return Invalid(
              at, "outcome names the model " + Quoted(clause.outcome().model()) + ", which is not in the library");
        if (clause.outcome().verdict() == v1::VERDICT_UNSPECIFIED) return Invalid(at, "verdict is missing");
        break;
      default: return Invalid(at, "the test is missing");
    }
  }
  switch (rule.target().select_case()) {
    case v1::Selector::kModel:
      if (!models.count(rule.target().model()))
        return Invalid(where + ": target",
                       "names the model " + Quoted(rule.target().model()) + ", which is not in the library");
      break;
    case v1::Selector::kTag:
      if (rule.target().tag().empty()) return Invalid(where + ": target", "tag is empty");
      break;
    case v1::Selector::kAll: break;
    default: return Invalid(where, "target is missing");
  }
  if (rule.target().select_case() == v1::Selector::kAll && !rule.target().all())
    return Invalid(where + ": target", "all: false selects nothing; name a model or tag");
  switch (rule.effect().change_case()) {
    case v1::Effect::kRaise: return CheckPriority(where, "effect.raise", rule.effect().raise());
    case v1::Effect::kLower: return CheckPriority(where, "effect.lower", rule.effect().lower());
    case v1::Effect::kExclude:
      if (!rule.effect().exclude()) return Invalid(where, "effect exclude: false does nothing");
      return Status::Ok();
    case v1::Effect::kTryFirst:
      if (!rule.effect().try_first()) return Invalid(where, "effect try_first: false does nothing");
      return Status::Ok();
    default: return Invalid(where, "effect is missing");
  }
}

Result<reasoning::GenerativeModel> ToGenerativeModel(const v1::Model& model) {
  AUGUR_RETURN_IF_ERROR(ValidateModel(model));
  AUGUR_ASSIGN_OR_RETURN(auto source, ToSourceModel(model));
  std::vector<reasoning::VariableRecoding> recodings;
  for (const auto& v : model.variables()) {
    if (v.preprocessing() == v1::PREPROCESSING_LEVELS) continue;
    AUGUR_ASSIGN_OR_RETURN(auto recoding,
                           reasoning::Recoding::Create(static_cast<int>(v.levels()),
                                                       {v.inner_landmarks().begin(), v.inner_landmarks().end()},
                                                       v.lower_limit(), v.upper_limit()));
    recodings.push_back({v.name(), recoding});
  }
  std::vector<reasoning::Mask> masks;
  for (int column : source.output_columns())
    for (const auto& entry : model.masks())
      if (entry.output() == source.variable(column).name) {
        AUGUR_ASSIGN_OR_RETURN(auto mask, ToMask(source, entry.mask().mask()));
        masks.push_back(mask);
      }
  return reasoning::GenerativeModel::Create(source, model.sampling_interval_s(), std::move(recodings), masks);
}

}  // namespace augur::library
