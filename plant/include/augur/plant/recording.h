// The plant's recording format: CSV with a header row of the RecordColumns() names and
// one row per communication instant, every number in its shortest exact form (it
// parses back to the same double). The reader takes any CSV of numbers with a header
// row, so recordings of other publishers with other columns load the same way.
//
// Thread safety: reentrant.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "augur/plant/flight.h"
#include "augur/status.h"

namespace augur::plant {

void AppendCsvHeader(std::string& out);
void AppendCsvRow(std::string& out, const Record& record);
std::string FormatCsv(std::span<const Record> records);

// A recording as named columns of numbers.
class RecordingTable {
 public:
  // Validates: distinct non-empty column names, equal column lengths.
  static Result<RecordingTable> Create(std::vector<std::string> names,
                                       std::vector<std::vector<double>> columns);
  static RecordingTable FromRecords(std::span<const Record> records);

  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }
  // The named column; NotFound lists the columns there are.
  Result<std::span<const double>> Column(std::string_view name) const;
  // The rows whose t_s lies on the grid k·interval_s (within 1e-6 s): a recording made
  // at a finer CINT, sampled at a model's interval. The kept rows must be one interval
  // apart; a recording whose step does not divide the interval is an error.
  Result<RecordingTable> SampledEvery(double interval_s) const;
  // Rows [first, first + count).
  RecordingTable Rows(std::size_t first, std::size_t count) const;

 private:
  RecordingTable(std::vector<std::string> names, std::vector<std::vector<double>> columns)
      : names_(std::move(names)), columns_(std::move(columns)) {}
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// A header row, then rows of finite numbers; errors name the origin, line and column
// ("flight.csv:12: column 'ptr': 'abc' is not a number").
Result<RecordingTable> ParseCsv(std::string_view text, std::string_view origin);
Result<RecordingTable> ReadCsvFile(const std::string& path);

}  // namespace augur::plant
