// The source system of the thesis (section 3.2): which variables there are, which of
// them are inputs and which outputs, and into how many levels each is recoded; and the
// two data models over it, the raw one (numbers per sampling instant) and the
// qualitative one (recoded levels per sampling instant).
//
// Columns follow the source model's variable order; rows are sampling instants, the
// oldest first. A qualitative series holds levels 1..n of each variable plus the two
// saturation levels 0 and n+1 (DESIGN §4), so data recoded with `fadjust` limits fit.
//
// Thread safety: plain values; const methods may be called from several threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "augur/status.h"

namespace augur::reasoning {

// A recoded state. Levels 1..n are the regular ones, 0 and n+1 the saturation levels.
using Level = std::uint8_t;

// Levels are small integers stored in bytes; a variable may have at most this many
// regular levels so that n+1 still fits.
inline constexpr int kMaxLevels = 100;

enum class Role { kInput, kOutput };

struct Variable {
  std::string name;
  Role role = Role::kInput;
  int levels = 3;  // regular levels 1..levels
};

class SourceModel {
 public:
  // Validates: at least one input and one output, distinct non-empty names,
  // 2 <= levels <= kMaxLevels.
  static Result<SourceModel> Create(std::vector<Variable> variables);

  std::span<const Variable> variables() const { return variables_; }
  int size() const { return static_cast<int>(variables_.size()); }
  const Variable& variable(int column) const { return variables_[column]; }
  bool is_output(int column) const { return variables_[column].role == Role::kOutput; }
  // The columns of the outputs, in variable order.
  std::vector<int> output_columns() const;
  // The column of the named variable.
  Result<int> column(std::string_view name) const;

 private:
  explicit SourceModel(std::vector<Variable> variables) : variables_(std::move(variables)) {}
  std::vector<Variable> variables_;
};

// Numbers over time, one column per variable; every column has the same length.
class RawSeries {
 public:
  // Validates: at least one column, every column non-empty and of equal length, every
  // value finite (a NaN is reported with its row and column).
  static Result<RawSeries> FromColumns(std::vector<std::vector<double>> columns);

  int rows() const { return static_cast<int>(columns_.front().size()); }
  int columns() const { return static_cast<int>(columns_.size()); }
  std::span<const double> column(int index) const { return columns_[index]; }

 private:
  explicit RawSeries(std::vector<std::vector<double>> columns) : columns_(std::move(columns)) {}
  std::vector<std::vector<double>> columns_;
};

// A data model: recoded levels, one column per variable of a source model.
class QualitativeSeries {
 public:
  // `levels[j]` is the number of regular levels of column j; every value must lie in
  // 0..levels[j]+1. Rows are given oldest first, each with one value per column.
  static Result<QualitativeSeries> FromRows(std::vector<int> levels, const std::vector<std::vector<int>>& rows);
  static Result<QualitativeSeries> FromColumns(std::vector<int> levels, std::vector<std::vector<Level>> columns);
  // An empty series with the source model's levels, to be filled with Append.
  static QualitativeSeries Empty(const SourceModel& model);

  // Appends one row (one level per column), validating every level.
  Status Append(std::span<const int> row);
  // Appends one row and drops the oldest, validating like Append: a series that holds
  // only the recent past (the rows a mask reads) keeps its length, zero included.
  Status Roll(std::span<const int> row);

  int rows() const { return columns_.empty() ? 0 : static_cast<int>(columns_.front().size()); }
  int columns() const { return static_cast<int>(columns_.size()); }
  int levels(int column) const { return levels_[column]; }
  std::span<const int> levels() const { return levels_; }
  Level at(int row, int column) const { return columns_[column][row]; }
  std::span<const Level> column(int index) const { return columns_[index]; }
  // The rows [first, first + count) as a new series.
  Result<QualitativeSeries> Slice(int first, int count) const;

 private:
  QualitativeSeries(std::vector<int> levels, std::vector<std::vector<Level>> columns)
      : levels_(std::move(levels)), columns_(std::move(columns)) {}
  std::vector<int> levels_;
  std::vector<std::vector<Level>> columns_;
};

}  // namespace augur::reasoning
