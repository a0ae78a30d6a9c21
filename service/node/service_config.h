// The configuration of augur-service: idl/service_config.proto's ServiceConfig, read
// from a text-format file, then AUGUR_<FIELD> environment variables, then --<field>
// flags, each layer overriding the one before field by field (a repeated field given
// in a layer replaces the earlier layers' list). The flags and the variables are the
// proto's fields; each field's default, range, unit and help are its row of the
// settings' table (service_settings.h).
//
// Thread safety: pure functions.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "augur/cli.h"
#include "augur/idl/service_config.pb.h"
#include "augur/service/aircraft_monitor.h"
#include "augur/status.h"

namespace augur::service::node {

using v1::ServiceConfig;

// Every setting at its default (library left empty: it has none).
ServiceConfig DefaultServiceConfig();

// The flag of every field (--service-id for service_id, repeatable when the field is),
// with its help.
const std::vector<cli::Option>& ConfigOptions();
// "AUGUR_SERVICE_ID" for service_id.
std::string EnvironmentName(const std::string& field);

struct ConfigSources {
  std::optional<std::string> file;                 // --config
  std::map<std::string, std::string> environment;  // AUGUR_* variables present
  const cli::Arguments* flags = nullptr;           // parsed with ConfigOptions()
};

// The defaults, overridden by the file, the environment and the flags; validated.
// Errors name the field and the source ("AUGUR_DOMAIN: 'x' is not an integer",
// "domain must be 0..232 (is 233) [set by AUGUR_DOMAIN]").
Result<ServiceConfig> LoadServiceConfig(const ConfigSources& sources);

// The AUGUR_* variables of this process's environment.
std::map<std::string, std::string> AugurEnvironment();
// Those that name no setting (a typo, or another tool's), for a warning.
std::vector<std::string> UnknownEnvironment(const std::map<std::string, std::string>& environment);

Status ValidateServiceConfig(const ServiceConfig& config);

// The monitor's settings: mode, initial model and the `tune` knobs, validated.
Result<MonitorConfig> MonitorConfigFrom(const ServiceConfig& config);

// The whole effective configuration as text format, one field per line (--check-config).
std::string FormatServiceConfig(const ServiceConfig& config);

}  // namespace augur::service::node
