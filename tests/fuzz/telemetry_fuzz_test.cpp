// The telemetry path as a fuzz target (seeded_fuzz.h): a stream of samples, as a
// publisher could send them, into the service's fleet of monitors (service/node/
// fleet.h: admission, rate, the monitor's checks, resampling, detection, collection,
// consultation), over the committed corpus corpus/telemetry/ (made by
// make_telemetry_corpus.sh with the real plant: flights and hostile streams made of
// them, as CSV rows "aircraft,t_s,pde,...,range_ft"). The decisions are made fast (a
// short warm-up, no stabilisation, consultations on a few rows) so a short stream
// reaches every state. The properties:
// - every sample is accepted by its aircraft's monitor or refused and counted, once;
// - the monitor itself never fails, and no input takes longer than the fuzzer allows;
// - an innocent aircraft flying among the fuzzed samples has every sample accepted.
#include <gtest/gtest.h>

#include <charconv>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "augur/service/fleet.h"
#include "plant_flights.h"
#include "seeded_fuzz.h"

namespace augur::service::node {
namespace {

constexpr AircraftId kInnocent = 424242;

// The rows of a stream that parse as samples: an int32 aircraft id and the 16 numbers
// of TelemetryChannels() (time first), comma-separated; other lines are passed over,
// as a publisher's bytes that do not make a sample never reach the fleet.
std::vector<TelemetrySample> Samples(const std::string& bytes) {
  std::vector<TelemetrySample> samples;
  for (std::size_t start = 0; start < bytes.size();) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    const char* at = bytes.data() + start;
    const char* const stop = bytes.data() + end;
    start = end + 1;
    TelemetrySample s;
    auto [next, error] = std::from_chars(at, stop, s.aircraft_id);
    bool whole = error == std::errc();
    for (const auto& channel : TelemetryChannels()) {
      if (!whole || next == stop || *next != ',') {
        whole = false;
        break;
      }
      const auto parsed = std::from_chars(next + 1, stop, s.*channel.member);
      whole = parsed.ec == std::errc();
      next = parsed.ptr;
    }
    if (!whole || next != stop) continue;
    if (s.aircraft_id == kInnocent) s.aircraft_id = kInnocent + 1;  // the innocent's id is its own
    samples.push_back(s);
  }
  return samples;
}

FleetConfig FastDecisions() {
  FleetConfig config;
  config.max_aircraft = 16;  // the fleet fills too
  config.monitor.detector.augur.warmup_rows = 10;
  config.monitor.adopted_warmup_rows = 10;
  config.monitor.scoring.stabilisation_s = 0;
  config.monitor.scoring.min_rows = 10;
  config.monitor.scoring.consult_every_s = 10;
  return config;
}

TEST(TelemetryFuzz, EverySampleIsAcceptedOrRefusedOnceTheMonitorNeverFailsAndAnInnocentAircraftIsUntouched) {
  const auto library = std::make_shared<const library::LibrarySnapshot>(testing::LearnedLibrary());
  const std::vector<TelemetrySample>& innocent = testing::Flight("", 0, 2000);
  std::int64_t accepted = 0, refused = 0, alarms = 0, consultations = 0;
  const auto outcome =
      augur::testing::SeededFuzz({.name = "telemetry", .seed = 20261219, .max_inputs = 2000, .max_seconds = 3})
          .Run(augur::testing::LoadCorpus(AUGUR_FUZZ_CORPUS "/telemetry"),
               [&](const augur::testing::FuzzInput& input) -> std::optional<std::string> {
                 Fleet fleet(library, FastDecisions());
                 MonotonicTime now{};
                 std::size_t flown = 0;  // of the innocent's samples
                 const auto ingest = [&](const TelemetrySample& sample) -> std::optional<std::string> {
                   const std::int64_t rejected = fleet.samples_rejected();
                   const AircraftRecord* before = fleet.Find(sample.aircraft_id);
                   const std::int64_t seen = before ? before->monitor.samples_seen() : 0;
                   const FleetOutcome out = fleet.Ingest(sample, now);
                   if (out.error)
                     return "the monitor failed at t = " + std::to_string(sample.time_s) + ": " + out.error->message();
                   const AircraftRecord* after = fleet.Find(sample.aircraft_id);
                   const bool taken = after && after->monitor.samples_seen() == seen + 1;
                   const std::int64_t counted = fleet.samples_rejected() - rejected;
                   if (taken == (counted == 1) || counted > 1)
                     return "a sample of aircraft " + std::to_string(sample.aircraft_id) +
                            " at t = " + std::to_string(sample.time_s) + " was " + (taken ? "taken" : "not taken") +
                            " and counted " + std::to_string(counted) + " times as refused";
                   (taken ? accepted : refused) += 1;
                   for (const Publication& p : out.publish) {
                     alarms +=
                         p.topic() == Publication::Topic::kAlarm && after && after->alarm.state == AlarmState::kRaised;
                     consultations += p.topic() == Publication::Topic::kHypotheses;
                   }
                   return std::nullopt;
                 };
                 std::size_t row = 0;
                 for (const TelemetrySample& sample : Samples(input.bytes)) {
                   if (row++ % 4 == 0 && flown < innocent.size()) {  // the innocent aircraft, 1 Hz against 4 Hz
                     TelemetrySample own = innocent[flown++];
                     own.aircraft_id = kInnocent;
                     const std::int64_t seen =
                         fleet.Find(kInnocent) ? fleet.Find(kInnocent)->monitor.samples_seen() : 0;
                     if (auto broken = ingest(own)) return broken;
                     if (fleet.Find(kInnocent)->monitor.samples_seen() != seen + 1)
                       return "the innocent aircraft's sample at " + std::to_string(own.time_s) + " s was refused";
                   }
                   if (auto broken = ingest(sample)) return broken;
                   now += std::chrono::milliseconds(20);
                   if (row % 100 == 0) fleet.CheckFeeds(now);
                 }
                 return std::nullopt;
               });
  EXPECT_FALSE(outcome.failure) << *outcome.failure;
  if (!augur::testing::OneFuzzInput()) {
    EXPECT_GT(accepted, 0);
    EXPECT_GT(refused, 0);
    EXPECT_GT(consultations, 0) << "the streams reach the library's consultation";
  }
  std::cout << "[   INFO   ] " << outcome.inputs << " inputs: " << accepted << " samples accepted, " << refused
            << " refused, " << alarms << " alarms, " << consultations << " consultations\n";
}

}  // namespace
}  // namespace augur::service::node
