#include "augur/library/rule_features.h"

#include <algorithm>
#include <vector>

#include "augur/telemetry_channels.h"

namespace augur::library {

std::span<const std::string> KnownRuleFeatures() {
  static const std::vector<std::string> features = [] {
    std::vector<std::string> names;
    for (const auto& channel : kTelemetryChannels) {
      if (channel.name == kTelemetryTimeChannel) continue;
      names.push_back("mean_" + std::string(channel.name));
      names.push_back("change_" + std::string(channel.name));
    }
    return names;
  }();
  return features;
}

Status CheckRuleFeature(std::string_view feature) {
  const auto known = KnownRuleFeatures();
  if (std::find(known.begin(), known.end(), feature) != known.end()) return Status::Ok();
  std::string list;
  for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
  return Status::InvalidArgument("unknown feature '" + std::string(feature) + "' (known: " + list + ")");
}

}  // namespace augur::library
