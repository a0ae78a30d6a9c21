#include "augur/plant/recording.h"

#include "augur/number_text.h"

namespace augur::plant {

void AppendCsvHeader(std::string& out) {
  for (const auto& column : RecordColumns()) {
    if (&column != RecordColumns().data()) out += ',';
    out += column.name;
  }
  out += '\n';
}

void AppendCsvRow(std::string& out, const Record& record) {
  for (const auto& column : RecordColumns()) {
    if (&column != RecordColumns().data()) out += ',';
    AppendNumber(out, record.*(column.member));
  }
  out += '\n';
}

std::string FormatCsv(std::span<const Record> records) {
  std::string out;
  out.reserve(records.size() * 16 * 20 + 256);
  AppendCsvHeader(out);
  for (const auto& record : records) AppendCsvRow(out, record);
  return out;
}

RecordingTable RecordingOf(std::span<const Record> records) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  for (const auto& column : RecordColumns()) {
    names.emplace_back(column.name);
    auto& values = columns.emplace_back();
    values.reserve(records.size());
    for (const auto& record : records) values.push_back(record.*(column.member));
  }
  // The record's columns have distinct names and one value per record each: valid.
  return std::move(RecordingTable::Create(std::move(names), std::move(columns))).value();
}

}  // namespace augur::plant
