#include "service_settings.h"

#include "augur/wire_qos.h"

namespace augur::service::node {
namespace {

// A feed cannot be stale, nor an aircraft forgotten, before DDS itself would miss a sample.
constexpr double kTelemetryDeadline_s = static_cast<double>(AUGUR_WIRE_TELEMETRY_DEADLINE) / 1e9;
constexpr double kMonth_s = 30 * 86400.0;
constexpr double kHighestRate_hz = 1e9;

}  // namespace

#define AUGUR_SERVICE_SETTING(path) AUGUR_SETTING_MEMBER(ServiceSettings, path)

const std::vector<Setting<ServiceSettings>>& NumericSettings() {
  // Group (none), name (the proto's field), member, unit, range, help.
  static const std::vector<Setting<ServiceSettings>> settings = {
      {"", "domain", AUGUR_SERVICE_SETTING(domain), "", Between(0, 232), "DDS domain id"},
      {"", "service_id", AUGUR_SERVICE_SETTING(service_id), "", Between(0, 2147483647),
       "this instance's id in ServiceHealth and MonitorStatus"},
      {"", "stale_after_s", AUGUR_SERVICE_SETTING(fleet.stale_after_s), "s",
       Because(Between(kTelemetryDeadline_s, 86400), "the Telemetry deadline the publishers offer"),
       "an aircraft without a sample this long is STALE; at least the Telemetry deadline"},
      {"", "status_period_s", AUGUR_SERVICE_SETTING(status_period_s), "s", Between(0.05, 3600),
       "MonitorStatus of every aircraft is republished this often"},
      {"", "health_period_s", AUGUR_SERVICE_SETTING(health_period_s), "s", Between(0.05, 3600),
       "ServiceHealth is published this often"},
      {"", "library_poll_s", AUGUR_SERVICE_SETTING(library_poll_s), "s", Between(0.05, 3600),
       "the library is checked for changes this often"},
      {"", "max_aircraft", AUGUR_SERVICE_SETTING(fleet.max_aircraft), "", Between(1, 1000000),
       "aircraft monitored at most; samples of more are refused and counted"},
      {"", "max_aircraft_rate_hz", AUGUR_SERVICE_SETTING(fleet.max_aircraft_rate_hz), "Hz",
       Between(0.01, kHighestRate_hz), "samples per second of one aircraft beyond which they are refused and counted"},
      // Independent of stale_after_s: an aircraft may be forgotten before it would be stale.
      {"", "forget_after_s", AUGUR_SERVICE_SETTING(fleet.forget_after_s), "s",
       OrZeroForNever(Between(kTelemetryDeadline_s, kMonth_s)),
       "an aircraft without a sample this long, stale or not yet, is forgotten: its monitor is dropped and its "
       "instances unregistered, and a later sample starts afresh; at least the Telemetry deadline"},
      {"", "max_time_jump_s", AUGUR_SERVICE_SETTING(fleet.monitor.max_time_jump_s), "s", Between(1, kMaxTime_s),
       "a sample further ahead of its aircraft's last accepted sample is refused and counted (time_jump) "
       "unless 3 in a row agree on the new time"},
      {"", "max_new_aircraft_rate_hz", AUGUR_SERVICE_SETTING(fleet.max_new_aircraft_rate_hz), "Hz",
       Between(0.01, kHighestRate_hz),
       "aircraft never heard before are admitted at most this many a second (a second chance at the same rate "
       "for ids that come again); samples of the others are refused and counted in ServiceHealth"},
      {"", "forget_unproven_after_s", AUGUR_SERVICE_SETTING(fleet.forget_unproven_after_s), "s",
       OrZeroForNever(Between(kTelemetryDeadline_s, kMonth_s)),
       "an aircraft with fewer than 10 accepted samples and none for this long is forgotten, so a flood of "
       "fake ids holds at most 2 x max_new_aircraft_rate_hz x this many places; at least the Telemetry deadline"},
  };
  return settings;
}

#undef AUGUR_SERVICE_SETTING

const std::vector<TextSetting>& TextSettings() {
  static const std::vector<TextSetting> settings = {
      {"library", "the mask library, an SQLite file made by augur-library (required)", nullptr},
      {"partitions",
       "DDS partitions whose Telemetry this instance takes, comma-separated in the environment (default: the "
       "default partition)",
       nullptr},
      {"mode", "decision rules: augur or thesis (chapter 5 literally)",
       [] { return std::string(DecisionModeName(MonitorConfig{}.detector.mode)); }},
      {"initial_model", "the library model that watches a newly heard aircraft",
       [] { return MonitorConfig{}.initial_model; }},
      {"tune", "a monitor setting KNOB=VALUE (the knobs are listed below)", nullptr},
  };
  return settings;
}

const Setting<ServiceSettings>* FindNumericSetting(std::string_view field) {
  for (const auto& setting : NumericSettings())
    if (setting.name == field) return &setting;
  return nullptr;
}

const TextSetting* FindTextSetting(std::string_view field) {
  for (const auto& setting : TextSettings())
    if (setting.name == field) return &setting;
  return nullptr;
}

std::string SettingHelp(std::string_view field) {
  if (const auto* number = FindNumericSetting(field)) return number->Describe();
  const auto* text = FindTextSetting(field);
  if (!text) return "";
  return std::string(text->help) + (text->default_value ? " (default " + text->default_value() + ")" : "");
}

}  // namespace augur::service::node
