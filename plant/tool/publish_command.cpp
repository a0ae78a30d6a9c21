#include "publish_command.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "augur/number_text.h"
#include "augur/plant/parameters.h"
#include "augur/telemetry_channels.h"

namespace augur::plant::tool {
namespace {

using publishing::Feed;
using publishing::WaitOutcome;

// The Telemetry sample of one recording row: the same channels, t_s as time_s.
augur_wire_Telemetry ToTelemetry(const Record& record, std::int32_t aircraft_id) {
  augur_wire_Telemetry sample{};
  sample.aircraft_id = aircraft_id;
  sample.time_s = record.t_s;
  CopyTelemetryChannels(record, sample);
  return sample;
}

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  if (text.empty()) return parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// One `--fleet ID[:NAME=VALUE,...]` entry: the command line's scenario options with the
// entry's own in place of (single-valued) or after (repeatable) them, read by the same
// ScenarioFromArguments as a single aircraft.
Result<PublishedAircraft> FleetEntry(const cli::Arguments& args, const std::string& text) {
  PublishedAircraft aircraft;
  aircraft.entry = "--fleet " + text;
  const auto fail = [&](const std::string& message) {
    return Status::InvalidArgument(aircraft.entry + ": " + message);
  };
  const std::size_t colon = text.find(':');
  const std::string_view id_text = std::string_view(text).substr(0, colon);
  auto id = publishing::ParseInt32(id_text);
  if (!id.ok()) return fail("the aircraft id must be an int32 before the ':', not '" + std::string(id_text) + "'");
  aircraft.aircraft_id = *id;

  std::vector<cli::Option> options = ScenarioOptions();
  options.push_back(MeasurementOptions().front());  // --sensors; --no-pilot-levels is the command's
  std::map<std::string, std::vector<std::string>, std::less<>> values;
  for (const auto& option : options) values[std::string(option.name)] = args.Values(option.name);
  std::set<std::string, std::less<>> own;  // the options the entry sets
  const std::string_view items =
      colon == std::string::npos ? std::string_view() : std::string_view(text).substr(colon + 1);
  for (std::string_view item : Split(items, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) return fail("'" + std::string(item) + "' is not NAME=VALUE");
    const std::string_view name = item.substr(0, eq);
    const auto option =
        std::find_if(options.begin(), options.end(), [&](const cli::Option& o) { return o.name == name; });
    if (option == options.end()) {
      std::string known;
      for (const auto& o : options) known += (known.empty() ? "" : ", ") + std::string(o.name);
      return fail("unknown scenario option '" + std::string(name) + "' (one of " + known + ")");
    }
    const std::string value(item.substr(eq + 1));
    const bool first = own.insert(std::string(name)).second;
    std::vector<std::string>& list = values.find(name)->second;
    if (option->repeatable) {
      list.push_back(value);
    } else {
      if (!first) return fail(std::string(name) + " is given more than once");
      list = {value};
    }
  }
  // A shared --tbreak or --set-broken is for the aircraft that have a broken model.
  if (values["broken"].empty())
    for (const char* name : {"tbreak", "set-broken"})
      if (!own.contains(name)) values[name].clear();

  std::vector<std::string> words = {"augur-plant"};
  for (const auto& [name, list] : values)
    for (const auto& value : list) words.push_back("--" + name + "=" + value);
  std::vector<const char*> argv;
  for (const auto& word : words) argv.push_back(word.c_str());
  auto entry_args = cli::Arguments::Parse(options, static_cast<int>(argv.size()), argv.data(), 1);
  if (!entry_args.ok()) return entry_args.status().WithContext(aircraft.entry);
  auto named = ScenarioFromArguments(*entry_args);
  if (!named.ok()) return named.status().WithContext(aircraft.entry);
  aircraft.named = std::move(*named);
  aircraft.named.pilot_levels = !args.Has("no-pilot-levels");
  return aircraft;
}

// A flying aircraft and what it has published.
struct Flying {
  const PublishedAircraft* aircraft;
  Flight flight;
  Sensors sensors;
  bool landed = false;  // its last record is written
  std::int64_t written = 0;
  double first_s = 0, last_s = 0;
};

}  // namespace

std::string PublishedAircraft::Name() const {
  return "aircraft " + std::to_string(aircraft_id) + (entry.empty() ? "" : " (" + entry + ")");
}

std::vector<cli::Option> PublishOptions() {
  std::vector<cli::Option> options = {
      {"aircraft-id", "N", "the aircraft's Telemetry key, an int32 (default 1); without --fleet"},
      {"fleet", "ID[:NAME=VALUE,...]",
       "one aircraft of a fleet: its key and its own scenario options (2:broken=B747,seed=7); the flags are the defaults",
       true},
  };
  for (const auto& option : publishing::FeedOptions()) options.push_back(option);
  options.push_back({"progress", "", "one line on stderr per 1000 s of flight: time, samples written"});
  return options;
}

Result<PublishSettings> PublishSettingsFromArguments(const cli::Arguments& args) {
  PublishSettings settings;
  if (!args.Has("fleet")) {
    PublishedAircraft aircraft;
    AUGUR_ASSIGN_OR_RETURN(auto named, ScenarioFromArguments(args));
    aircraft.named = std::move(named);
    AUGUR_ASSIGN_OR_RETURN(auto id, publishing::IntegerOption(args, "aircraft-id", aircraft.aircraft_id,
                                                              std::numeric_limits<std::int32_t>::min(),
                                                              std::numeric_limits<std::int32_t>::max()));
    aircraft.aircraft_id = static_cast<std::int32_t>(id);
    settings.fleet.push_back(std::move(aircraft));
  } else {
    if (args.Has("aircraft-id"))
      return Status::InvalidArgument(
          "--aircraft-id and --fleet exclude each other: give each aircraft's id in its --fleet entry");
    std::set<std::int32_t> ids;
    for (const auto& text : args.Values("fleet")) {
      AUGUR_ASSIGN_OR_RETURN(auto aircraft, FleetEntry(args, text));
      if (!ids.insert(aircraft.aircraft_id).second)
        return Status::InvalidArgument(aircraft.entry + ": aircraft " + std::to_string(aircraft.aircraft_id) +
                                       " is already in the fleet");
      settings.fleet.push_back(std::move(aircraft));
    }
  }
  AUGUR_ASSIGN_OR_RETURN(auto feed, publishing::FeedSettingsFromArguments(args));
  settings.feed = std::move(feed);
  // The flight's times are k·CINT up to TMX: the service must take them all.
  for (const auto& aircraft : settings.fleet) {
    const FlightSettings& flight = aircraft.named.scenario.settings;
    for (const auto& [previous, time_s] : {std::pair{std::optional<double>(), flight.duration_s},
                                           std::pair{std::optional<double>(0.0), flight.communication_interval_s}})
      AUGUR_RETURN_IF_ERROR(publishing::CheckSampleTime(previous, time_s, settings.feed)
                                .WithContext(aircraft.Name() + (previous ? ": CINT" : ": TMX")));
  }
  settings.progress = args.Has("progress");
  return settings;
}

Status Publish(const PublishSettings& settings, std::ostream& log) {
  // Every aircraft is trimmed before the first DDS call: a scenario that cannot fly
  // publishes nothing.
  std::vector<Flying> fleet;
  for (const auto& aircraft : settings.fleet) {
    auto flight = Flight::Start(aircraft.named.scenario);
    if (!flight.ok()) return flight.status().WithContext(aircraft.Name());
    fleet.push_back(
        {&aircraft, std::move(*flight), Sensors(aircraft.named.sensors, aircraft.named.scenario.settings.seed)});
  }
  AUGUR_ASSIGN_OR_RETURN(auto feed, Feed::Open(settings.feed));

  std::int64_t written = 0;
  std::optional<double> next_progress_s;
  Status flight_status = Status::Ok();
  for (;;) {
    // The next sample in sample-time order: the earliest current record, ties in the
    // order the aircraft were given.
    Flying* next = nullptr;
    for (auto& f : fleet)
      if (!f.landed && (next == nullptr || f.flight.record().t_s < next->flight.record().t_s)) next = &f;
    if (next == nullptr) break;
    if (const auto reading = next->aircraft->named.Reading(next->sensors, next->flight.record())) {
      AUGUR_ASSIGN_OR_RETURN(auto sent, feed.Send(ToTelemetry(*reading, next->aircraft->aircraft_id)));
      if (sent == WaitOutcome::kStopped) break;
      if (next->written++ == 0) next->first_s = reading->t_s;
      next->last_s = reading->t_s;
      ++written;
      if (!next_progress_s) next_progress_s = 1000.0 * (std::floor(reading->t_s / 1000.0) + 1.0);
      if (settings.progress && reading->t_s >= *next_progress_s) {
        log << "augur-plant publish: t = " << FormatNumber(reading->t_s) << " s, " << written << " samples written\n";
        next_progress_s = 1000.0 * (std::floor(reading->t_s / 1000.0) + 1.0);
      }
    }
    if (next->flight.finished()) {
      next->landed = true;
    } else if (flight_status = next->flight.Advance(); !flight_status.ok()) {
      flight_status = flight_status.WithContext(next->aircraft->Name());
      break;
    }
  }

  // The participant (and with it the writer) lives on until the readers have the last
  // samples, or the linger is over.
  Status linger_status = feed.Finish();
  if (feed.stopped()) log << "augur-plant publish: stopped by " << feed.StoppedBy() << "\n";
  for (const auto& f : fleet) {
    log << "augur-plant publish: aircraft " << f.aircraft->aircraft_id << ", " << f.written << " samples, ";
    if (f.written > 0) log << FormatNumber(f.first_s) << ".." << FormatNumber(f.last_s) << " s, ";
    log << "domain " << settings.feed.domain << "\n";
  }
  if (!flight_status.ok()) return flight_status;
  return linger_status;
}

}  // namespace augur::plant::tool
