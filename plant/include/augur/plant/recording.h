// The plant's records in the recording format (augur/recording.h): a header row of the
// RecordColumns() names, then one row per communication instant, every number in its
// shortest exact form, so the same seed and scenario give a byte-identical file.
//
// Thread safety: reentrant.
#pragma once

#include <span>
#include <string>

#include "augur/plant/flight.h"
#include "augur/recording.h"

namespace augur::plant {

void AppendCsvHeader(std::string& out);
void AppendCsvRow(std::string& out, const Record& record);
std::string FormatCsv(std::span<const Record> records);

// The records as a table of their columns, as ReadCsvFile would read FormatCsv's text.
RecordingTable RecordingOf(std::span<const Record> records);

}  // namespace augur::plant
