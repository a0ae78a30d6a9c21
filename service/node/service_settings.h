// The settings of augur-service, one table: every field of idl/service_config.proto by
// its name, the numbers as Settings (augur/service/setting.h) of ServiceSettings with
// their unit, range, default and help, the others with their help and default. The
// configuration's defaults, its validation, the flags' help and --check-config's
// comments come from here; the test of the configuration checks that every field of
// the proto has its row and every row its field.
//
// Thread safety: immutable tables; pure functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "augur/service/fleet.h"
#include "augur/service/setting.h"

namespace augur::service::node {

// The numbers augur-service runs with. Their initialisers, with FleetConfig's and its
// MonitorConfig's, are the defaults of the configuration (DefaultServiceConfig);
// ServiceNode reads the values from its ServiceConfig.
struct ServiceSettings {
  int domain = 0;
  int service_id = 1;
  double status_period_s = 5;
  double health_period_s = 2;
  double library_poll_s = 2;
  FleetConfig fleet;  // its limits and feed rules, and fleet.monitor.max_time_jump_s
};

// The numeric fields, in the proto's order.
const std::vector<Setting<ServiceSettings>>& NumericSettings();

// A field that is not a number: a path, a name, a list.
struct TextSetting {
  std::string_view name;
  std::string_view help;           // one line
  std::string (*default_value)();  // nullptr: none (the library is required; a list is empty)
};

// The other fields, in the proto's order.
const std::vector<TextSetting>& TextSettings();

// The field's row, or nullptr.
const Setting<ServiceSettings>* FindNumericSetting(std::string_view field);
const TextSetting* FindTextSetting(std::string_view field);

// The field's help with its range and default: "DDS domain id, 0..232 (default 0)";
// empty for a name that is no field.
std::string SettingHelp(std::string_view field);

}  // namespace augur::service::node
