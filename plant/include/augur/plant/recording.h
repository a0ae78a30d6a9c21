// The plant's recording format: CSV with a header row of the RecordColumns() names and
// one row per communication instant, every number in its shortest exact form (it
// parses back to the same double).
//
// Thread safety: reentrant.
#pragma once

#include <span>
#include <string>

#include "augur/plant/flight.h"

namespace augur::plant {

void AppendCsvHeader(std::string& out);
void AppendCsvRow(std::string& out, const Record& record);
std::string FormatCsv(std::span<const Record> records);

}  // namespace augur::plant
