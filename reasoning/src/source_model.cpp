#include "augur/reasoning/source_model.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace augur::reasoning {
namespace {

Status CheckLevels(std::span<const int> levels) {
  if (levels.empty()) return Status::InvalidArgument("a qualitative series needs at least one column");
  for (std::size_t j = 0; j < levels.size(); ++j) {
    if (levels[j] < 2 || levels[j] > kMaxLevels)
      return Status::InvalidArgument("column " + std::to_string(j) + " has " + std::to_string(levels[j]) +
                                     " levels; allowed 2.." + std::to_string(kMaxLevels));
  }
  return Status::Ok();
}

Status CheckLevel(int value, int levels, int row, int column) {
  if (value < 0 || value > levels + 1)
    return Status::InvalidArgument("level " + std::to_string(value) + " at row " + std::to_string(row) + ", column " +
                                   std::to_string(column) + " is outside 0.." + std::to_string(levels + 1));
  return Status::Ok();
}

}  // namespace

Result<SourceModel> SourceModel::Create(std::vector<Variable> variables) {
  std::set<std::string> names;
  int inputs = 0, outputs = 0;
  for (const auto& v : variables) {
    if (v.name.empty()) return Status::InvalidArgument("a variable of the source model has no name");
    if (!names.insert(v.name).second)
      return Status::InvalidArgument("variable '" + v.name + "' appears twice in the source model");
    if (v.levels < 2 || v.levels > kMaxLevels)
      return Status::InvalidArgument("variable '" + v.name + "' has " + std::to_string(v.levels) +
                                     " levels; allowed 2.." + std::to_string(kMaxLevels));
    (v.role == Role::kInput ? inputs : outputs) += 1;
  }
  if (inputs == 0 || outputs == 0)
    return Status::InvalidArgument("a source model needs at least one input and one output");
  return SourceModel(std::move(variables));
}

std::vector<int> SourceModel::output_columns() const {
  std::vector<int> out;
  for (int j = 0; j < size(); ++j)
    if (is_output(j)) out.push_back(j);
  return out;
}

Result<int> SourceModel::column(std::string_view name) const {
  for (int j = 0; j < size(); ++j)
    if (variables_[j].name == name) return j;
  return Status::NotFound("no variable '" + std::string(name) + "' in the source model");
}

Result<RawSeries> RawSeries::FromColumns(std::vector<std::vector<double>> columns) {
  if (columns.empty()) return Status::InvalidArgument("a raw series needs at least one column");
  const std::size_t rows = columns.front().size();
  if (rows == 0) return Status::InvalidArgument("the raw series is empty");
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].size() != rows)
      return Status::InvalidArgument("column " + std::to_string(j) + " has " + std::to_string(columns[j].size()) +
                                     " rows, column 0 has " + std::to_string(rows));
    for (std::size_t i = 0; i < rows; ++i)
      if (!std::isfinite(columns[j][i]))
        return Status::InvalidArgument("value at row " + std::to_string(i) + ", column " + std::to_string(j) +
                                       " is not finite");
  }
  return RawSeries(std::move(columns));
}

Result<QualitativeSeries> QualitativeSeries::FromRows(std::vector<int> levels,
                                                      const std::vector<std::vector<int>>& rows) {
  AUGUR_RETURN_IF_ERROR(CheckLevels(levels));
  std::vector<std::vector<Level>> columns(levels.size());
  for (auto& c : columns) c.reserve(rows.size());
  QualitativeSeries series(std::move(levels), std::move(columns));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != series.levels_.size())
      return Status::InvalidArgument("row " + std::to_string(i) + " has " + std::to_string(rows[i].size()) +
                                     " values, expected " + std::to_string(series.levels_.size()));
    AUGUR_RETURN_IF_ERROR(series.Append(rows[i]));
  }
  return series;
}

Result<QualitativeSeries> QualitativeSeries::FromColumns(std::vector<int> levels,
                                                         std::vector<std::vector<Level>> columns) {
  AUGUR_RETURN_IF_ERROR(CheckLevels(levels));
  if (columns.size() != levels.size())
    return Status::InvalidArgument("got " + std::to_string(columns.size()) + " columns for " +
                                   std::to_string(levels.size()) + " level counts");
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].size() != columns.front().size())
      return Status::InvalidArgument("column " + std::to_string(j) + " has " + std::to_string(columns[j].size()) +
                                     " rows, column 0 has " + std::to_string(columns.front().size()));
    for (std::size_t i = 0; i < columns[j].size(); ++i)
      AUGUR_RETURN_IF_ERROR(CheckLevel(columns[j][i], levels[j], static_cast<int>(i), static_cast<int>(j)));
  }
  return QualitativeSeries(std::move(levels), std::move(columns));
}

QualitativeSeries QualitativeSeries::Empty(const SourceModel& model) {
  std::vector<int> levels;
  for (const auto& v : model.variables()) levels.push_back(v.levels);
  return QualitativeSeries(std::move(levels), std::vector<std::vector<Level>>(model.size()));
}

Status QualitativeSeries::Append(std::span<const int> row) {
  if (row.size() != levels_.size())
    return Status::InvalidArgument("a row has " + std::to_string(row.size()) + " values, expected " +
                                   std::to_string(levels_.size()));
  for (std::size_t j = 0; j < row.size(); ++j)
    AUGUR_RETURN_IF_ERROR(CheckLevel(row[j], levels_[j], rows(), static_cast<int>(j)));
  for (std::size_t j = 0; j < row.size(); ++j) columns_[j].push_back(static_cast<Level>(row[j]));
  return Status::Ok();
}

Status QualitativeSeries::Roll(std::span<const int> row) {
  if (row.size() != levels_.size())
    return Status::InvalidArgument("a row has " + std::to_string(row.size()) + " values, expected " +
                                   std::to_string(levels_.size()));
  for (std::size_t j = 0; j < row.size(); ++j)
    AUGUR_RETURN_IF_ERROR(CheckLevel(row[j], levels_[j], rows(), static_cast<int>(j)));
  if (rows() == 0) return Status::Ok();
  for (std::size_t j = 0; j < row.size(); ++j) {
    auto& c = columns_[j];
    std::copy(c.begin() + 1, c.end(), c.begin());
    c.back() = static_cast<Level>(row[j]);
  }
  return Status::Ok();
}

Result<QualitativeSeries> QualitativeSeries::Slice(int first, int count) const {
  if (first < 0 || count < 0 || first + count > rows())
    return Status::InvalidArgument("rows [" + std::to_string(first) + ", " + std::to_string(first + count) +
                                   ") are outside the series of " + std::to_string(rows()) + " rows");
  std::vector<std::vector<Level>> columns;
  for (const auto& c : columns_) columns.emplace_back(c.begin() + first, c.begin() + first + count);
  return QualitativeSeries(levels_, std::move(columns));
}

}  // namespace augur::reasoning
