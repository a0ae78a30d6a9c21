#include "model_counts.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "augur/library/model_validation.h"

namespace augur::library {
namespace {

using Counts = google::protobuf::RepeatedPtrField<v1::BehaviourCount>;

// SQLite integers are signed 64-bit: no count, and no total, may exceed this.
constexpr std::uint64_t kMaxCount = static_cast<std::uint64_t>(INT64_MAX);

Status Invalid(const std::string& where, const std::string& what) {
  return Status::InvalidArgument(where + ": " + what);
}

// The sum of `counts`; nullopt beyond kMaxCount.
template <class Range>
std::optional<std::uint64_t> Total(const Range& counts) {
  std::uint64_t total = 0;
  for (const std::uint64_t count : counts) {
    if (count > kMaxCount - total) return std::nullopt;
    total += count;
  }
  return total;
}

// The rows of the normal flight: what every variable's level counts add up to.
Result<std::uint64_t> NormalFlightRows(const v1::Model& model, const std::string& where) {
  std::optional<std::uint64_t> rows;
  std::string first;
  for (int i = 0; i < model.variables_size(); ++i) {
    const auto& v = model.variables(i);
    const std::string at = where + ": variables[" + std::to_string(i) + "] '" + v.name() + "'";
    if (v.normal_level_counts().empty())
      return Invalid(at,
                     "normal_level_counts are missing: how often each level 0..n+1 occurred on the model's "
                     "normal flight, which a consultation compares data with (relearn the model)");
    if (v.normal_level_counts_size() != static_cast<int>(v.levels()) + 2)
      return Invalid(at, "normal_level_counts must hold levels+2 = " + std::to_string(v.levels() + 2) +
                             " counts (levels 0..n+1), got " + std::to_string(v.normal_level_counts_size()));
    const auto total = Total(v.normal_level_counts());
    if (!total) return Invalid(at, "normal_level_counts add up to more than 2^63-1");
    if (!rows) {
      rows = *total;
      first = "variables[" + std::to_string(i) + "] '" + v.name() + "'";
    } else if (*total != *rows) {
      return Invalid(at, "normal_level_counts add up to " + std::to_string(*total) + " rows, those of " + first +
                             " to " + std::to_string(*rows) + ": the counts of one normal flight must agree");
    }
  }
  return rows.value_or(0);
}

// The entries of one behaviour table (training_counts or normal_counts) of `mask`: one
// level per mask input, levels within 0..n+1, each pair once; their total.
Result<std::uint64_t> CheckTable(const reasoning::SourceModel& source, const reasoning::Mask& mask,
                                 const Counts& counts, const std::string& where, const std::string& field) {
  std::map<std::pair<std::vector<std::uint32_t>, std::uint32_t>, int> seen;
  std::uint64_t total = 0;
  for (int i = 0; i < counts.size(); ++i) {
    const auto& count = counts.Get(i);
    const std::string at = where + "." + field + "[" + std::to_string(i) + "]";
    if (count.input_levels_size() != static_cast<int>(mask.inputs().size()))
      return Invalid(at, "input_levels must hold one level per mask input (" + std::to_string(mask.inputs().size()) +
                             "), got " + std::to_string(count.input_levels_size()));
    for (int k = 0; k < count.input_levels_size(); ++k) {
      const int levels = source.variable(mask.inputs()[static_cast<std::size_t>(k)].column).levels;
      if (count.input_levels(k) > static_cast<unsigned>(levels + 1))
        return Invalid(at, "input_levels[" + std::to_string(k) + "] must be 0.." + std::to_string(levels + 1));
    }
    const int out_levels = source.variable(mask.output().column).levels;
    if (count.output_level() > static_cast<unsigned>(out_levels + 1))
      return Invalid(at, "output_level must be 0.." + std::to_string(out_levels + 1));
    if (count.count() == 0 || count.count() > kMaxCount - total)
      return Invalid(at, "count must be 1..2^63-1, and the table's total too");
    total += count.count();
    const auto [known, fresh] =
        seen.emplace(std::pair{std::vector<std::uint32_t>(count.input_levels().begin(), count.input_levels().end()),
                               count.output_level()},
                     i);
    if (!fresh)
      return Invalid(at, "counts the same input levels and output level as " + field + "[" +
                             std::to_string(known->second) + "]; a table lists each pair once");
  }
  return total;
}

// No cell of `mask` holds a level on the normal flight's windows more often than the
// level occurs on the flight.
Status CheckNormalLevels(const v1::Model& model, const reasoning::Mask& mask, const Counts& counts,
                         const std::string& where) {
  std::vector<reasoning::MaskCell> cells(mask.inputs().begin(), mask.inputs().end());
  cells.push_back(mask.output());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const auto& variable = model.variables(cells[k].column);
    std::vector<std::uint64_t> held(static_cast<std::size_t>(variable.normal_level_counts_size()), 0);
    for (const auto& count : counts)
      held[k < mask.inputs().size() ? count.input_levels(static_cast<int>(k)) : count.output_level()] += count.count();
    for (std::size_t level = 0; level < held.size(); ++level)
      if (held[level] > variable.normal_level_counts(static_cast<int>(level)))
        return Invalid(where, "hold level " + std::to_string(level) + " of '" + variable.name() + "' " +
                                  std::to_string(held[level]) + " times, the normal flight only " +
                                  std::to_string(variable.normal_level_counts(static_cast<int>(level))) +
                                  " times (its normal_level_counts)");
  }
  return Status::Ok();
}

// A flight's rows, and the mask whose table said so.
using Flight = std::optional<std::pair<std::uint64_t, std::string>>;

// The rows of one flight a table of every mask counts: the table's total plus the rows
// before a mask's first window; every mask must agree (the first sets `flight`).
Status CheckOneFlight(std::uint64_t total, const reasoning::Mask& mask, const std::string& at, const char* flight_name,
                      Flight& flight, const std::string& mask_name) {
  const std::uint64_t rows = total + static_cast<std::uint64_t>(mask.depth());
  if (!flight) {
    flight = {rows, mask_name};
  } else if (rows != flight->first) {
    return Invalid(at, std::string("add up to a ") + flight_name + " flight of " + std::to_string(rows) +
                           " rows, those of " + flight->second + " to " + std::to_string(flight->first) +
                           ": the masks of a model learn from one flight");
  }
  return Status::Ok();
}

// The sensed tables (idl/library.proto) are optional, but a model has both for every
// mask or none, names the sensors they were measured with, and each pair of them counts
// one training and one normal flight.
Status ValidateSensedCounts(const v1::Model& model, const reasoning::SourceModel& source, const std::string& where) {
  const bool any = std::any_of(model.masks().begin(), model.masks().end(), [](const v1::OutputMasks& m) {
    return !m.sensed_training_counts().empty() || !m.sensed_normal_counts().empty();
  });
  if (!any) return Status::Ok();
  if (model.provenance().sensors().empty())
    return Invalid(where + ": provenance.sensors",
                   "is empty, but the masks have sensed counts: name the sensor profile they were measured with");
  Flight training, normal;
  for (int i = 0; i < model.masks_size(); ++i) {
    const auto& entry = model.masks(i);
    const std::string name = "masks[" + std::to_string(i) + "] '" + entry.output() + "'";
    const reasoning::Mask mask = *ToMask(source, entry.mask().mask());
    const struct {
      const char* field;
      const Counts& counts;
      const char* flight;
      Flight& seen;
    } tables[] = {{"sensed_training_counts", entry.sensed_training_counts(), "training", training},
                  {"sensed_normal_counts", entry.sensed_normal_counts(), "normal", normal}};
    for (const auto& table : tables) {
      const std::string at = where + ": " + name;
      if (table.counts.empty())
        return Invalid(at + "." + table.field,
                       "are missing, while other masks' or tables' sensed counts are there: a model has them for "
                       "every mask or for none (relearn the model)");
      AUGUR_ASSIGN_OR_RETURN(auto total, CheckTable(source, mask, table.counts, at, table.field));
      AUGUR_RETURN_IF_ERROR(CheckOneFlight(total, mask, at + "." + table.field, table.flight, table.seen, name));
    }
  }
  return Status::Ok();
}

}  // namespace

Status ValidateCounts(const v1::Model& model, const reasoning::SourceModel& source, const std::string& where) {
  AUGUR_ASSIGN_OR_RETURN(auto normal_rows, NormalFlightRows(model, where));
  Flight training;
  for (int i = 0; i < model.masks_size(); ++i) {
    const auto& entry = model.masks(i);
    const std::string at = where + ": masks[" + std::to_string(i) + "] '" + entry.output() + "'";
    const reasoning::Mask mask = *ToMask(source, entry.mask().mask());
    const auto depth = static_cast<std::uint64_t>(mask.depth());
    const struct {
      const char* field;
      const Counts& counts;
      const char* flight;
    } tables[] = {{"training_counts", entry.training_counts(), "training"},
                  {"normal_counts", entry.normal_counts(), "normal"}};
    for (const auto& table : tables)
      if (table.counts.empty())
        return Invalid(at + "." + table.field,
                       std::string("are missing: the behaviour table of the mask on the model's ") + table.flight +
                           " flight, which a consultation scores with (relearn the model)");

    AUGUR_ASSIGN_OR_RETURN(auto normal, CheckTable(source, mask, entry.normal_counts(), at, "normal_counts"));
    const std::uint64_t windows = normal_rows > depth ? normal_rows - depth : 0;
    if (normal != windows)
      return Invalid(at + ".normal_counts", "add up to " + std::to_string(normal) + " windows, but a mask of " +
                                                std::to_string(depth + 1) + " rows sees " + std::to_string(windows) +
                                                " of the normal flight's " + std::to_string(normal_rows) +
                                                " rows (normal_level_counts)");
    AUGUR_RETURN_IF_ERROR(CheckNormalLevels(model, mask, entry.normal_counts(), at + ".normal_counts"));

    AUGUR_ASSIGN_OR_RETURN(auto trained, CheckTable(source, mask, entry.training_counts(), at, "training_counts"));
    AUGUR_RETURN_IF_ERROR(CheckOneFlight(trained, mask, at + ".training_counts", "training", training,
                                         "masks[" + std::to_string(i) + "] '" + entry.output() + "'"));
  }
  return ValidateSensedCounts(model, source, where);
}

}  // namespace augur::library
