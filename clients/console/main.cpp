// augur-console: the operator console (clients/README.md, README "augur-console").
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>

#include "augur/cli.h"
#include "augur/printable.h"
#include "modes.h"

namespace augur::console {
namespace {

constexpr std::string_view kUsage = R"(augur-console: the operator console of the Augur service

usage: augur-console [--domain N] [--aircraft ID]... [--partition NAME]...   interactive, on a terminal
       augur-console --follow [--wait SECONDS] [--domain N] [--aircraft ID]...
       augur-console --once [--json] [--wait SECONDS] [--domain N] [--aircraft ID]...

Reads the service's Alarm, Hypotheses, MonitorStatus and ServiceHealth topics on DDS
(TRANSIENT_LOCAL: a console that starts late receives every aircraft's current state).
The DDS transport is Cyclone's configuration, CYCLONEDDS_URI. The domain is --domain,
else $AUGUR_DOMAIN, else 0.

Interactive (the default; needs a terminal): the fleet, one line per aircraft with
raised alarms first; the alarm list; the event log; an aircraft's detail with the
alarm's evidence, the ranked hypotheses and sparklines of its outputs (from the
Telemetry topic, in the --partition partitions of the publishers). Keys: Up/Down or
k/j select, Enter detail, Esc/Backspace back, a alarms, l log, f fleet, ? help, q quit.

--follow prints a line per event on stdout as it arrives, flushed, until SIGINT or
SIGTERM, or for --wait seconds:

  <ISO 8601 UTC time> <topic> <subject key=value> [<event word>] <key=value>...

  alarm aircraft=A state=clear|raised|recognised|unrecognised since_s=T raised_s=T
        model=M mode=augur|thesis [surprise_bits=X | filter_levels=X saturation_alarm=B]
        [recognised=M confidence=X]
  hypotheses aircraft=A consultation=N time_s=T mode=... complete=B recognised=M|""
        confidence=X first=M score=X models=N ranked=M:score:verdict,...
  status aircraft=A service=S state=<pipeline state> since_s=T feed=live|stale|lost
        model=M samples=N            (when the state, the feed or the model changed)
  status aircraft=A gone service=S state=... model=M   (the service's writer is gone)
  service id=S up pid=P version="..." library=V models=N aircraft=N
  service id=S error errors=N last_error="..."
  service id=S gone pid=P
  service id=S stalled ingest_age_s=X  (its ingest completed no turn for more than 5 s)
  service id=S resumed ingest_age_s=X
  service id=S refused new_aircraft_refused=N last_aircraft=A  (new aircraft not admitted)
  service id=S stale health_age_s=X pid=P  (no health for 3 of its periods, 2 s at least)
  service id=S fresh silent_s=X

  A value is bare, or "quoted" (\" and \\ escaped, control characters made visible
  as \x1b, \n, \u202e) when empty or holding a blank, '"', '\' or '='. score: bits
  per row (augur mode), the sum of |errors| (thesis mode). Keys are not removed from a
  line kind; new keys come at the end.

--once waits --wait seconds (default 2) for the current state, prints it and exits:
as one JSON document with --json (aircraft: id, state, feed, data age, current model,
samples, rejected by cause, alarm with its evidence, hypotheses with the ranking;
services), else as the fleet table.

--aircraft limits the console to those aircraft (services are always shown).

Exit codes: 0 done, 1 DDS failed, 2 a bad flag (or no terminal for the interactive console).
)";

const std::vector<cli::Option>& Options() {
  static const std::vector<cli::Option> options = {
      {"domain", "N", "the DDS domain id (default $AUGUR_DOMAIN, else 0)"},
      {"follow", "", "print a line per event on stdout until SIGINT / SIGTERM or --wait"},
      {"once", "", "print the current state and exit"},
      {"json", "", "with --once: as one JSON document"},
      {"wait", "SECONDS", "--once: how long to gather the state (default 2); --follow: stop after"},
      {"aircraft", "ID", "show only this aircraft", true},
      {"partition", "NAME", "a DDS partition of the Telemetry publishers, for the sparklines", true},
      {"version", "", "print the version"},
      {"help", "", "show this help"},
  };
  return options;
}

// A flag's error quotes the flag: shown Printable.
int BadInput(const std::string& message) {
  std::cerr << "augur-console: " << Printable(message) << "\n";
  return cli::kExitBadInput;
}

// An integer in [low, high], or nullopt.
std::optional<long long> Integer(const std::string& text, long long low, long long high) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || value < low || value > high) return std::nullopt;
  return value;
}

int Main(int argc, char** argv) {
  auto args = cli::Arguments::Parse(Options(), argc, argv, 1);
  if (!args.ok()) return BadInput(args.status().message());
  if (args->Has("help")) {
    std::cout << kUsage << "\noptions:\n" << cli::FormatOptions(Options());
    return cli::kExitOk;
  }
  if (args->Has("version")) {
    std::cout << "augur-console " AUGUR_VERSION "\n";
    return cli::kExitOk;
  }
  if (!args->positional().empty()) return BadInput("unexpected argument '" + args->positional().front() + "'");

  ModeOptions options;
  // Cyclone's default port mapping takes domain ids 0..232.
  const char* environment = std::getenv("AUGUR_DOMAIN");
  if (auto domain = args->Value("domain")) {
    const auto n = Integer(*domain, 0, 232);
    if (!n) return BadInput("--domain must be an integer 0..232, not '" + *domain + "'");
    options.subscriber.domain = static_cast<std::uint32_t>(*n);
  } else if (environment != nullptr && *environment != '\0') {
    const auto n = Integer(environment, 0, 232);
    if (!n) return BadInput(std::string("AUGUR_DOMAIN must be an integer 0..232, not '") + environment + "'");
    options.subscriber.domain = static_cast<std::uint32_t>(*n);
  }
  for (const auto& id : args->Values("aircraft")) {
    const auto n = Integer(id, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max());
    if (!n) return BadInput("--aircraft must be an aircraft id (an int32), not '" + id + "'");
    options.fleet.only.insert(static_cast<AircraftId>(*n));
  }
  if (auto wait = args->Value("wait")) {
    char* end = nullptr;
    const double seconds = std::strtod(wait->c_str(), &end);
    if (wait->empty() || *end != '\0' || !std::isfinite(seconds) || seconds < 0 || seconds > 1e6)
      return BadInput("--wait must be a number of seconds 0..1e6, not '" + *wait + "'");
    options.wait_s = seconds;
  }
  options.subscriber.telemetry_partitions = args->Values("partition");
  const bool once = args->Has("once"), follow = args->Has("follow");
  options.json = args->Has("json");
  if (once && follow) return BadInput("--once and --follow exclude each other");
  if (options.json && !once) return BadInput("--json goes with --once");
  if (!once && !follow && options.wait_s) return BadInput("--wait goes with --once or --follow");
  if ((once || follow) && args->Has("partition"))
    return BadInput("--partition is for the interactive console's sparklines");

  // Before DDS starts its threads, which inherit the mask.
  const sigset_t stop = BlockStopSignals();
  if (once) return RunOnce(options, stop);
  if (follow) return RunFollow(options, stop);
  options.subscriber.telemetry = true;
  return RunInteractive(options, stop);
}

}  // namespace
}  // namespace augur::console

int main(int argc, char** argv) {
  try {
    return augur::console::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augur-console: internal error: %s\n", e.what());
    return augur::cli::kExitFailure;
  }
}
