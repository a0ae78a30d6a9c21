// The parameter files of plant/data/aircraft/, compiled in by CMake so every tool finds
// the shipped conditions wherever it runs. The definition is generated at configure
// time from the files themselves.
#pragma once

#include <span>
#include <string_view>

namespace augur::plant::detail {

struct ShippedAircraft {
  std::string_view name;  // the file name without ".params"
  std::string_view text;  // the file's contents
};

std::span<const ShippedAircraft> ShippedAircraftTable();

}  // namespace augur::plant::detail
