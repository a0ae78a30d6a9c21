#include "augur/recording.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "augur/number_text.h"
#include "augur/telemetry_channels.h"

namespace augur {

Result<RecordingTable> RecordingTable::Create(std::vector<std::string> names,
                                              std::vector<std::vector<double>> columns) {
  if (names.size() != columns.size()) return Status::InvalidArgument("a recording needs one name per column");
  std::set<std::string, std::less<>> seen;
  for (const auto& name : names) {
    if (name.empty()) return Status::InvalidArgument("a column has no name");
    if (!seen.insert(name).second) return Status::InvalidArgument("column '" + name + "' appears twice");
  }
  for (const auto& column : columns)
    if (column.size() != columns.front().size())
      return Status::InvalidArgument("the columns of a recording must have equal lengths");
  return RecordingTable(std::move(names), std::move(columns));
}

Result<std::span<const double>> RecordingTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return std::span<const double>(columns_[i]);
  std::string known;
  for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
  return Status::NotFound("the recording has no column '" + std::string(name) + "' (it has " + known + ")");
}

Result<RecordingTable> RecordingTable::SampledEvery(double interval_s) const {
  if (!(interval_s > 0)) return Status::InvalidArgument("the sampling interval must be positive");
  AUGUR_ASSIGN_OR_RETURN(auto t, Column(kTelemetryTimeChannel));
  std::vector<std::vector<double>> columns(columns_.size());
  std::optional<double> previous;
  for (std::size_t row = 0; row < rows(); ++row) {
    const double k = std::round(t[row] / interval_s);
    if (std::abs(t[row] - k * interval_s) > 1e-6) continue;
    // Kept rows must follow each other at the interval: a recording whose own step does
    // not divide it would silently be read at a multiple of it.
    if (previous && std::abs(t[row] - *previous - interval_s) > 1e-6)
      return Status::InvalidArgument("the recording cannot be read every " + FormatNumber(interval_s) +
                                     " s: after t = " + FormatNumber(*previous) +
                                     " s the next row on that grid is t = " + FormatNumber(t[row]) + " s");
    previous = t[row];
    for (std::size_t c = 0; c < columns_.size(); ++c) columns[c].push_back(columns_[c][row]);
  }
  return RecordingTable(names_, std::move(columns));
}

RecordingTable RecordingTable::Rows(std::size_t first, std::size_t count) const {
  std::vector<std::vector<double>> columns;
  for (const auto& column : columns_) {
    const std::size_t begin = std::min(first, column.size());
    const std::size_t end = std::min(column.size(), begin + count);
    columns.emplace_back(column.begin() + static_cast<std::ptrdiff_t>(begin),
                         column.begin() + static_cast<std::ptrdiff_t>(end));
  }
  return RecordingTable(names_, std::move(columns));
}

namespace {

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

Result<RecordingTable> ParseCsv(std::string_view text, std::string_view origin) {
  const std::string where = std::string(origin);
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const auto fields = SplitFields(line);
    const std::string at = where + ":" + std::to_string(line_number);
    if (names.empty()) {
      for (auto field : fields) names.emplace_back(field);
      columns.resize(names.size());
      auto valid = RecordingTable::Create(names, columns);
      if (!valid.ok()) return valid.status().WithContext(at);
      continue;
    }
    if (fields.size() != names.size())
      return Status::InvalidArgument(at + ": " + std::to_string(fields.size()) + " fields, the header has " +
                                     std::to_string(names.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      auto value = ParseNumber(fields[c]);
      if (!value.ok()) return Status::InvalidArgument(at + ": column '" + names[c] + "': " + value.status().message());
      columns[c].push_back(*value);
    }
  }
  if (names.empty()) return Status::InvalidArgument(where + ": empty, no header row");
  return RecordingTable::Create(std::move(names), std::move(columns));
}

Result<RecordingTable> ReadCsvFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
    return Status::InvalidArgument("'" + path + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::NotFound("cannot read recording '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseCsv(text.str(), path);
}

}  // namespace augur
