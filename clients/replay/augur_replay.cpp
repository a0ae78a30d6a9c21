// augur-replay: publishes a recording as DDS Telemetry, one sample per row, with the
// pacing, flow control and QoS of `augur-plant publish` (the shared feed,
// augur/publishing/telemetry_feed.h). The recording is read whole and checked before
// the first sample: a bad file publishes nothing. It is the template for feeding Augur
// real data: read your rows, fill augur_wire_Telemetry, Send() them in time order.
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "augur/cli.h"
#include "augur/number_text.h"
#include "augur/printable.h"
#include "augur/publishing/telemetry_feed.h"
#include "augur/recording.h"
#include "augur/telemetry_channels.h"
#include "augur/wire_columns.h"

namespace augur::replay {
namespace {

constexpr std::string_view kUsage = R"(usage: augur-replay RECORDING.csv --aircraft-id N [options]

Publishes a recording as DDS Telemetry samples of aircraft N, one per row, in the
recording's order, paced by its time column (--speed), after waiting for a reader.

The recording is CSV with a header row, every field a number. By default it is the
plant's format (augur-plant simulate): the time in t_s, each Telemetry channel in the
column of its name. For any other CSV, --map FIELD=COLUMN reads a channel from a column
(repeat it; unmapped channels are 0) and --time-column names the time. Augur does not
convert units: each column must already be in the unit its field's name says (lift_lbf
in pounds, airspeed_ft_s in feet per second, flight_path_rad in radians, ...).

The whole file is checked before the first sample is published: a missing file, a bad
header, a missing column, a field that is not a number or times that do not increase
publish nothing and exit 2, naming the line and the column.

Exit codes: 0 done (or stopped by SIGINT / SIGTERM), 1 DDS failed or no reader came,
2 bad input.
)";

// The Telemetry channels a column can feed: every one but the time (--time-column);
// aircraft_id comes from --aircraft-id.
constexpr std::span<const wire::RecordingColumn> kFields = std::span(wire::kRecordingColumns).subspan(1);

std::vector<cli::Option> Options() {
  std::vector<cli::Option> options = {
      {"aircraft-id", "N", "the aircraft's Telemetry key, an int32 (required)"},
      {"map", "FIELD=COLUMN", "read the Telemetry field from this column; with any --map, unmapped fields are 0", true},
      {"time-column", "NAME", "the column of the sample time in seconds, increasing (default t_s)"},
  };
  for (const auto& option : publishing::FeedOptions()) options.push_back(option);
  options.push_back({"help", "", "show this help"});
  return options;
}

// A Telemetry field and the recording column that feeds it.
struct Mapped {
  double augur_wire_Telemetry::*member;
  std::vector<double> values;  // one per row
};

// What to publish, checked: the aircraft, the times and the mapped columns.
struct Replay {
  std::int32_t aircraft_id = 0;
  std::vector<double> time_s;  // one per row, increasing
  std::vector<Mapped> mapped;
};

// The line of the file a data row came from (blank lines are skipped, as the reader
// skips them). Only for messages.
std::size_t LineOfRow(const std::string& path, std::size_t row) {
  std::ifstream in(path);
  std::size_t line = 0, rows_with_header = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!text.empty() && rows_with_header++ == row + 1) return line;
  }
  return line;
}

Result<Replay> Load(const std::string& path, const cli::Arguments& args, const publishing::FeedSettings& feed) {
  if (!args.Has("aircraft-id"))
    return Status::InvalidArgument("--aircraft-id is required: the aircraft's Telemetry key");
  AUGUR_ASSIGN_OR_RETURN(auto id,
                         publishing::IntegerOption(args, "aircraft-id", 0, std::numeric_limits<std::int32_t>::min(),
                                                   std::numeric_limits<std::int32_t>::max()));
  auto table = ReadCsvFile(path);  // names the line and column of a bad field
  if (!table.ok()) return table.status();
  Replay replay{static_cast<std::int32_t>(id), {}, {}};

  // The mapping: --map's, or every field from the column of its name.
  std::vector<std::pair<std::string, std::string>> wanted;  // field, column
  for (const auto& text : args.Values("map")) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) return Status::InvalidArgument("--map " + text + ": not FIELD=COLUMN");
    wanted.emplace_back(text.substr(0, eq), text.substr(eq + 1));
  }
  if (wanted.empty())
    for (const wire::RecordingColumn& field : kFields) wanted.emplace_back(field.name, field.name);
  const std::string time_column = args.Value("time-column").value_or(std::string(kTelemetryTimeChannel));
  auto time = table->Column(time_column);
  if (!time.ok()) return time.status().WithContext(path + ": the time column");
  replay.time_s.assign(time->begin(), time->end());
  for (const auto& [name, column] : wanted) {
    const std::string where = args.Has("map") ? "--map " + name + "=" + column : path;
    if (name == "time_s") return Status::InvalidArgument(where + ": the time's column is --time-column");
    const wire::RecordingColumn* field = nullptr;
    for (const wire::RecordingColumn& f : kFields)
      if (f.name == name) field = &f;
    if (field == nullptr) {
      std::string known;
      for (const wire::RecordingColumn& f : kFields) known += (known.empty() ? "" : ", ") + std::string(f.name);
      return Status::InvalidArgument(where + ": no Telemetry field '" + name + "' (one of " + known + ")");
    }
    for (const Mapped& m : replay.mapped)
      if (m.member == field->member) return Status::InvalidArgument(where + ": " + name + " is mapped twice");
    auto values = table->Column(column);
    if (!values.ok())
      return values.status().WithContext(args.Has("map") ? where : path + " (not the plant's format? give --map)");
    replay.mapped.push_back({field->member, std::vector<double>(values->begin(), values->end())});
  }

  if (replay.time_s.empty()) return Status::InvalidArgument(path + ": no rows after the header");
  for (std::size_t row = 0; row < replay.time_s.size(); ++row) {
    const auto where = [&] {
      return path + ":" + std::to_string(LineOfRow(path, row)) + ": column '" + time_column + "'";
    };
    const std::optional<double> previous = row == 0 ? std::nullopt : std::optional(replay.time_s[row - 1]);
    if (previous && !(replay.time_s[row] > *previous))
      return Status::InvalidArgument(where() + ": " + FormatNumber(replay.time_s[row]) +
                                     " is not after the previous row's " + FormatNumber(*previous) +
                                     "; the times must increase");
    AUGUR_RETURN_IF_ERROR(publishing::CheckSampleTime(previous, replay.time_s[row], feed).WithContext(where()));
  }
  return replay;
}

// An error quotes the recording (a column's name, a field): shown Printable.
int Fail(const Status& status, int code) {
  std::cerr << "augur-replay: " << Printable(status.message()) << "\n";
  return code;
}

int Main(int argc, char** argv) {
  const std::vector<cli::Option> options = Options();
  auto args = cli::Arguments::Parse(options, argc, argv, 1);
  if (!args.ok()) return Fail(args.status(), cli::kExitBadInput);
  if (args->Has("help")) {
    std::cout << kUsage << "\noptions:\n" << cli::FormatOptions(options);
    return cli::kExitOk;
  }
  if (args->positional().size() != 1)
    return Fail(Status::InvalidArgument("give one RECORDING.csv (see --help)"), cli::kExitBadInput);
  auto settings = publishing::FeedSettingsFromArguments(*args);
  if (!settings.ok()) return Fail(settings.status(), cli::kExitBadInput);
  const std::string& path = args->positional().front();
  auto replay = Load(path, *args, *settings);
  if (!replay.ok()) return Fail(replay.status(), cli::kExitBadInput);

  auto feed = publishing::Feed::Open(*settings);
  if (!feed.ok()) return Fail(feed.status(), cli::kExitFailure);
  std::size_t written = 0;
  for (; written < replay->time_s.size(); ++written) {
    augur_wire_Telemetry sample{};  // unmapped channels stay 0
    sample.aircraft_id = replay->aircraft_id;
    sample.time_s = replay->time_s[written];
    for (const Mapped& m : replay->mapped) sample.*m.member = m.values[written];
    auto sent = feed->Send(sample);
    if (!sent.ok()) return Fail(sent.status(), cli::kExitFailure);
    if (*sent == publishing::WaitOutcome::kStopped) break;
  }
  const Status lingered = feed->Finish();  // the readers have every sample, or an error
  if (feed->stopped()) std::cerr << "augur-replay: stopped by " << feed->StoppedBy() << "\n";
  std::cerr << "augur-replay: aircraft " << replay->aircraft_id << ", " << written << " samples, ";
  if (written > 0)
    std::cerr << FormatNumber(replay->time_s[0]) << ".." << FormatNumber(replay->time_s[written - 1]) << " s, ";
  std::cerr << "domain " << settings->domain << "\n";
  return lingered.ok() ? cli::kExitOk : Fail(lingered, cli::kExitFailure);
}

}  // namespace
}  // namespace augur::replay

int main(int argc, char** argv) {
  try {
    return augur::replay::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "augur-replay: internal error: " << e.what() << "\n";
    return augur::cli::kExitFailure;
  }
}
