#include "augur/plant/aircraft_catalog.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "augur/number_text.h"
#include "shipped_aircraft.h"

namespace augur::plant {
namespace {

bool SameName(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
  });
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string KnownNames() {
  std::string names;
  for (auto name : ShippedAircraftNames()) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

// Parameter files are a few kilobytes; anything far larger is not one.
constexpr std::streamsize kMaxFileBytes = 1 << 20;

}  // namespace

std::vector<std::string_view> ShippedAircraftNames() {
  std::vector<std::string_view> names;
  for (const auto& set : detail::ShippedAircraftTable()) names.push_back(set.name);
  return names;
}

Result<std::string_view> ShippedAircraftText(std::string_view name) {
  for (const auto& set : detail::ShippedAircraftTable())
    if (SameName(set.name, name)) return set.text;
  return Status::NotFound("unknown aircraft '" + std::string(name) + "' (shipped: " + KnownNames() +
                          "; or give a .params file)");
}

Result<AircraftParameters> ParseAircraft(std::string_view text, std::string_view origin) {
  AircraftParameters set;
  std::set<std::string, std::less<>> seen;
  int line_number = 0;
  std::istringstream lines{std::string(text)};
  for (std::string raw; std::getline(lines, raw);) {
    ++line_number;
    const std::string where = std::string(origin) + ":" + std::to_string(line_number);
    std::string_view line = raw;
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    auto assignment = ParseAssignment(line);
    if (!assignment.ok()) return assignment.status().WithContext(where);
    const std::string& name = assignment->name;
    auto resolved = ResolveParameterName(name);
    if (!resolved.ok()) return resolved.status().WithContext(where);
    if (resolved->kind == ParameterKind::kFlight)
      return Status::InvalidArgument(where + ": " + name +
                                     " is a flight setting, not an aircraft parameter "
                                     "(give it with --set)");
    if (resolved->kind == ParameterKind::kBrokenAircraft)
      return Status::InvalidArgument(where + ": " + name +
                                     " is the listing's broken-set name; "
                                     "a file describes one set, write " +
                                     std::string(resolved->name));
    if (!seen.insert(name).second) return Status::InvalidArgument(where + ": " + name + " is given twice");
    AUGUR_RETURN_IF_ERROR(SetAircraftParameter(set, name, assignment->value).WithContext(where));
  }
  AUGUR_RETURN_IF_ERROR(set.Validate().WithContext(origin));
  return set;
}

Result<AircraftParameters> LoadAircraft(std::string_view name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string_view::npos || name_or_path.ends_with(".params");
  if (!is_path) {
    AUGUR_ASSIGN_OR_RETURN(auto text, ShippedAircraftText(name_or_path));
    return ParseAircraft(text, name_or_path);
  }
  const std::string path(name_or_path);
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
    return Status::InvalidArgument("'" + path + "' is not a regular file");
  std::ifstream file(path, std::ios::binary);
  if (!file) return Status::NotFound("cannot read aircraft file '" + path + "'");
  std::string text(static_cast<std::size_t>(kMaxFileBytes) + 1, '\0');
  file.read(text.data(), kMaxFileBytes + 1);
  if (file.gcount() > kMaxFileBytes)
    return Status::InvalidArgument("'" + path + "' is larger than 1 MiB: not a parameter file");
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.find('\0') != std::string::npos)
    return Status::InvalidArgument("'" + path + "' is a binary file, not a parameter file");
  return ParseAircraft(text, path);
}

std::string FormatAircraft(const AircraftParameters& set, std::string_view title) {
  std::string out = "# " + std::string(title) + "\n";
  std::size_t width = 0;
  for (const auto& spec : AircraftSpecs()) width = std::max(width, spec.name.size());
  const auto line = [&](std::string_view name, double value, std::string_view unit, std::string_view meaning) {
    std::string left = std::string(name) + std::string(width - name.size(), ' ') + " = " + FormatNumber(value);
    left.resize(std::max<std::size_t>(left.size(), 28), ' ');
    out += left + "  # " + std::string(meaning);
    if (!unit.empty()) out += ", " + std::string(unit);
    out += "\n";
  };
  for (const auto& spec : AircraftSpecs()) line(spec.name, set.*(spec.member), spec.unit, spec.meaning);
  if (set.mass_override_slug) line("MASS", *set.mass_override_slug, "slug", "mass, pinned (otherwise WT/G)");
  return out;
}

}  // namespace augur::plant
