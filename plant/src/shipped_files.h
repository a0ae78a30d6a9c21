// The data files of plant/data/ (aircraft/*.params, sensors/*.sensors), compiled in by
// CMake so every tool finds the shipped sets wherever it runs. The definitions are
// generated at configure time from the files themselves.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "augur/status.h"

namespace augur::plant::detail {

struct ShippedFile {
  std::string_view name;  // the file name without its extension
  std::string_view text;  // the file's contents
};

std::span<const ShippedFile> ShippedAircraftTable();
std::span<const ShippedFile> ShippedSensorsTable();

// The names of a table's files.
std::vector<std::string_view> NamesOf(std::span<const ShippedFile> table);

// The text of `name` in `table`, letters in any case; NotFound naming the `what` ("aircraft")
// and the shipped names, and the `extension` a file of one's own would have.
Result<std::string_view> TextOf(std::span<const ShippedFile> table, std::string_view name, std::string_view what,
                                std::string_view extension);

}  // namespace augur::plant::detail
