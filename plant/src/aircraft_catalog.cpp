#include "augur/plant/aircraft_catalog.h"

#include <algorithm>
#include <set>

#include "augur/number_text.h"
#include "shipped_files.h"
#include "text_file.h"

namespace augur::plant {

std::vector<std::string_view> ShippedAircraftNames() { return detail::NamesOf(detail::ShippedAircraftTable()); }

Result<std::string_view> ShippedAircraftText(std::string_view name) {
  return detail::TextOf(detail::ShippedAircraftTable(), name, "aircraft", ".params");
}

Result<AircraftParameters> ParseAircraft(std::string_view text, std::string_view origin) {
  AircraftParameters set;
  std::set<std::string, std::less<>> seen;
  for (const auto& line : detail::SettingLines(text)) {
    const std::string where = std::string(origin) + ":" + std::to_string(line.number);
    auto assignment = ParseAssignment(line.text);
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
  AUGUR_ASSIGN_OR_RETURN(auto file,
                         detail::ShippedOrFile(name_or_path, ".params", ShippedAircraftText, "parameter file"));
  return ParseAircraft(file.text, file.origin);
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
