#include "augur/plant/recording.h"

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

}  // namespace augur::plant
