// The recording format, and its reader: CSV with a header row of column names and one
// row per sample, every number in its shortest exact form (FormatNumber, it parses back
// to the same double). Augur's recordings (augur-plant simulate, plant/recording.h
// writes them) have a column per Telemetry channel (augur/telemetry_channels.h), the
// time t_s first. The reader takes any CSV of numbers with a header row, so recordings
// of other publishers with other columns load the same way (augur-replay --map,
// augur-library analyze). DDS-free and plant-free: whoever reads a recording needs only
// this.
//
// Thread safety: reentrant; a RecordingTable is a value.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "augur/status.h"

namespace augur {

// A recording as named columns of numbers.
class RecordingTable {
 public:
  // Validates: distinct non-empty column names, equal column lengths.
  static Result<RecordingTable> Create(std::vector<std::string> names, std::vector<std::vector<double>> columns);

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

}  // namespace augur
