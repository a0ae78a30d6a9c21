// The data files of plant/data/ (aircraft/*.params, sensors/*.sensors), compiled in by
// CMake so every tool finds the shipped sets wherever it runs. The definitions are
// generated at configure time from the files themselves.
#pragma once

#include <span>
#include <string_view>

namespace augur::plant::detail {

struct ShippedFile {
  std::string_view name;  // the file name without its extension
  std::string_view text;  // the file's contents
};

std::span<const ShippedFile> ShippedAircraftTable();
std::span<const ShippedFile> ShippedSensorsTable();

}  // namespace augur::plant::detail
