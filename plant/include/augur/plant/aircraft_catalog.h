// Aircraft parameter sets as files: the shipped conditions (B4, B747, B5, B13, B14 and
// their literal-listing variants, compiled in from plant/data/aircraft/) and the
// user's own files in the same format, which `FormatAircraft` writes.
//
// Format: one listing constant per line, `NAME = VALUE`; `#` starts a comment.
// Constants a file leaves out take the listing's B4 value; MASS is WT/G unless pinned.
//
// Thread safety: the shipped sets are immutable; the functions are reentrant.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "augur/plant/parameters.h"
#include "augur/status.h"

namespace augur::plant {

// The names of the shipped sets, e.g. "B4", "B747", "B5-literal".
std::vector<std::string_view> ShippedAircraftNames();

// The text of a shipped set; NotFound when `name` is not one.
Result<std::string_view> ShippedAircraftText(std::string_view name);

// Parses a set; errors name `origin` and the line ("B5.params:3: ...").
Result<AircraftParameters> ParseAircraft(std::string_view text, std::string_view origin);

// A shipped NAME, or a FILE: an argument with a '/' or ending in ".params" is a path.
Result<AircraftParameters> LoadAircraft(std::string_view name_or_path);

// A complete set in the file format, every constant with its unit and meaning.
std::string FormatAircraft(const AircraftParameters& set, std::string_view title);

}  // namespace augur::plant
