// augur-bench-ingest: the real augur-service process over real Cyclone DDS on the
// loopback-only configuration, measured against the ingest targets (issue 6): sustained
// ingest with no sample lost, ≤ 32 KiB of resident memory per monitored aircraft, the
// highest sustainable ingest rate against ddsperf's reliable throughput on the same
// configuration (target: at least half), and the alarm latency under load (target:
// p99 ≤ 2 ms). It prints figures; it asserts nothing (no timing belongs in the tests).
//
// Every part starts a fresh service as a child process (library bootstrapped into a
// temporary folder, or --db), in a domain id of the bench's own, waits for it to report
// its first ServiceHealth and for the bench's writer to match its reader, publishes
// paced on the steady clock (ingest_probe.h: one participant, KEEP_ALL Telemetry
// writers), waits until the service has taken everything (a health report with nothing
// taken over a whole period), stops it with SIGTERM and reads the final MonitorStatus of
// every aircraft, which the service publishes on stopping: Σ samples_seen + rejected
// against the samples written is the loss. Status republishing is set to every 30 s
// (--status-period-s) so it does not weigh on ingest: the runs are shorter than that,
// and republishing 10,000 statuses would otherwise be a burst of its own every period.
// Health is reported every 0.5 s: its ingest rate over each period is what the service
// took, compared with what the bench wrote over the same periods of the steady part
// (the first seconds, when every aircraft's monitor is created, are left out). CPU is
// utime + stime of /proc over the steady part, per thread name; resident memory is
// VmRSS before the first sample and after the service has taken the last.
//
// The bench and the service share the machine: the bench's own CPU is reported beside
// the service's, and a rate the bench cannot offer in full fails a max-rate step
// ("offered only") whoever is short of CPU. Alarm latency is the steady clock from just
// before the write of the sample that completed the alarm's row (the first sample of
// the aircraft with time_s >= Alarm.raised_s) to the bench's take of the Alarm (a
// waitset thread); the Alarm's source timestamp splits it into the service's part
// (write -> the service's dds_write of the Alarm, wall clock) and the way back.
//
// Samples are a replayed normal B4 flight (INPT 4, CINT 1 s, seed 555, flown once with
// the plant): each aircraft starts at its own offset into the flight, one sample per
// second of flight time. The accident aircraft of the latency part replay a B4 -> B747
// flight recorded at CINT 6 s (B4's interval: each sample is a row of the B4 model), from
// 230 rows before the accident (200 of warm-up, 30 nominal) to 60 rows after it.
#include <dds/dds.h>
#include <dds/version.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "augur.h"
#include "augur/cli.h"
#include "augur/json.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/flight.h"
#include "augur/telemetry_channels.h"
#include "augur/wire_qos.h"
#include "child_process.h"
#include "ingest_probe.h"
#include "process_figures.h"
#include "test_domain.h"

namespace augur::bench {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using testing::ChildProcess;

constexpr std::string_view kUsage =
    R"(augur-bench-ingest: measure the augur-service process over Cyclone DDS on loopback

usage: augur-bench-ingest [options]

Parts (--parts, all by default):
  ingest     N aircraft at R Hz each for D s (--ingest NxR, default 1000x10 and 10000x1):
             samples/s offered and taken, samples lost, the service's CPU in cores,
             its resident memory before the first aircraft and at the end, per aircraft
  max-rate   1000 aircraft, the rate doubling from 10 Hz each, then bisected: the
             highest total rate the bench offered in full with no sample lost and >= 98 %
             of it taken (a step the bench could not offer in full is run once more),
             and the most the service took in any step where it kept up with what was
             offered (--max-rate-writes: a datagram per sample, or Cyclone's write
             batching as ddsperf writes); ddsperf's reliable throughput on the same
             configuration and sample size beside it (its defaults, and reading as the
             service does)
  latency    1000 aircraft at 10 Hz as background, and 200 aircraft replaying a
             B4 -> B747 accident at 50 Hz each, staggered: the time from the write of
             the sample that completed the alarm's row to the Alarm's receipt

The service runs as a child process (its log in the work folder), CYCLONEDDS_URI is
the repository's deploy/cyclonedds-loopback.xml, the domain id a free one of 1..230
(claimed as the tests claim theirs). Run one benchmark at a time: the figures are the
machine's.
)";

const std::vector<cli::Option> kOptions = {
    {"parts", "A,B", "ingest, max-rate, latency (default all three)"},
    {"ingest", "NxR", "an ingest run: N aircraft at R Hz each (default 1000x10 and 10000x1)", true},
    {"duration-s", "D", "seconds of each ingest run (default 20)"},
    {"warm-up", "",
     "ingest: before measuring, feed each aircraft the 1260 samples its monitor's warm-up takes, "
     "so CPU and memory are those of nominal monitors (slow for many aircraft)"},
    {"warm-up-rate", "X", "ingest --warm-up: total samples/s of the warm-up feed (default 20000)"},
    {"max-rate-aircraft", "N", "max-rate: aircraft (default 1000)"},
    {"max-rate-start-hz", "R", "max-rate: first rate per aircraft (default 10), doubled each step"},
    {"max-rate-limit-hz", "R", "max-rate: highest rate per aircraft tried (default 1280)"},
    {"max-rate-step-s", "S", "max-rate: seconds per step (default 6)"},
    {"max-rate-refine", "K", "max-rate: bisection steps after the first failure (default 2)"},
    {"max-rate-writes", "KIND",
     "max-rate: plain (a datagram per sample), batched (Cyclone write batching, as "
     "ddsperf writes, flushed at most every millisecond) or both (the default)"},
    {"ddsperf", "PATH", "ddsperf binary (default " AUGUR_DDSPERF_BIN ")"},
    {"ddsperf-s", "S", "seconds ddsperf publishes (default 10)"},
    {"no-ddsperf", "", "max-rate: leave ddsperf out"},
    {"latency-aircraft", "N", "latency: accident aircraft (default 200)"},
    {"latency-rate-hz", "R", "latency: rate of each accident aircraft (default 50)"},
    {"latency-background", "NxR", "latency: background aircraft and rate (default 1000x10)"},
    {"latency-duration-s", "D", "latency: seconds of the run (default 30)"},
    {"status-period-s", "X", "the service's status republishing period (default 30)"},
    {"bench-cyclone", "XML",
     "more Cyclone configuration for the bench's own participant only, e.g. "
     "'<Internal><Watermarks><WhcHigh>2MB</WhcHigh></Watermarks></Internal>' (a tuned publisher)"},
    {"db", "FILE", "the mask library (default: bootstrapped afresh into the work folder)"},
    {"domain", "N", "DDS domain id (default: a free one, claimed as the tests claim theirs)"},
    {"keep", "DIR", "work folder to keep (service and ddsperf logs); default a temporary one, removed"},
    {"json", "", "print the figures as JSON instead of tables"},
    {"help", "", "show this help"},
};

// A broken set-up is a broken benchmark, not a figure.
// Thrown, so every child process is stopped on the way out (ChildProcess's destructor).
[[noreturn]] void Fail(const std::string& what) { throw std::runtime_error(what); }
template <class T>
T Must(Result<T> result, const char* what) {
  if (!result.ok()) Fail(std::string(what) + ": " + result.status().message());
  return std::move(result).value();
}

void Progress(const std::string& line) { std::fprintf(stderr, "augur-bench-ingest: %s\n", line.c_str()); }

double SecondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// The flights, flown once with the plant.

augur_wire_Telemetry ToWire(const plant::Record& r) {
  augur_wire_Telemetry t{};
  t.time_s = r.t_s;
  CopyTelemetryChannels(r, t);
  return t;
}

std::vector<augur_wire_Telemetry> Fly(double cint_s, double duration_s, std::optional<double> accident_s) {
  plant::Scenario s;
  if (accident_s) {
    s.broken = Must(plant::LoadAircraft("B747"), "the broken aircraft");
    s.settings.accident_time_s = *accident_s;
  }
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = cint_s;
  s.settings.seed = 555;
  s.settings.duration_s = duration_s;
  std::vector<augur_wire_Telemetry> rows;
  for (const auto& r : Must(plant::Simulate(s), "flying the plant")) rows.push_back(ToWire(r));
  return rows;
}

// The normal flight the ingest aircraft replay (the thesis's detection flight's length).
constexpr double kNormalFlight_s = 16100;
// The accident flight: B4's interval, warm-up rows, the accident at the first instant
// after TBREAK, rows replayed before and after it.
constexpr double kAccidentInterval_s = 6;
constexpr int kWarmupRows = 200;  // the Augur detector's default warmup_rows
constexpr double kAccidentTbreak_s = 6000;
constexpr double kAccident_s = 6006;
constexpr int kRowsBeforeAccident = kWarmupRows + 30;
constexpr int kRowsAfterAccident = 60;
// Samples of 1 s that take a B4 monitor through its warm-up (200 rows of 6 s) and a little.
constexpr int kWarmupSamples = (kWarmupRows + 10) * 6;

// Publishing, paced on the steady clock.

// The times of one write of a recorded stream.
struct WriteStamp {
  double time_s;
  Clock::time_point steady;
  dds_time_t wall_ns;
};

// Aircraft [first_id, first_id + aircraft) each writing samples k_begin..k_end-1 of a
// recording at rate_hz: aircraft i's sample k at start_s + i·stagger_s + (k − k_begin)/rate_hz
// after the publishing start. Its values are row (offset(i) + k) mod rows (the recording
// repeats; time_s goes on increasing) and its time_s is (offset(i) + k)·row_interval_s.
struct Stream {
  const std::vector<augur_wire_Telemetry>* rows;
  double row_interval_s;
  int first_id;
  int aircraft;
  double rate_hz;
  double start_s;
  double stagger_s;
  std::int64_t k_begin, k_end;
  std::function<std::int64_t(int)> offset;
  bool record = false;  // keep the WriteStamp of every write
};

// Aircraft spread evenly over each period: n aircraft at rate_hz, one write every
// 1/(n·rate_hz), so the load is smooth rather than a burst per period.
Stream EvenFleet(const std::vector<augur_wire_Telemetry>& rows, int first_id, int n, double rate_hz,
                 std::int64_t k_begin, std::int64_t k_end) {
  const auto size = static_cast<std::int64_t>(rows.size());
  // 7919 is prime and the flight is not a multiple of it: offsets spread over the flight.
  return {&rows, 1.0, first_id, n, rate_hz, 0.0, 1.0 / (n * rate_hz), k_begin, k_end, [size](int i) {
            return (static_cast<std::int64_t>(i) * 7919) % size;
          }};
}

struct Published {
  std::int64_t written = 0;
  std::int64_t write_timeouts = 0;  // writes that waited max_blocking_time for room: written again
  std::int64_t written_at_steady = 0;
  Clock::time_point begin, steady, end;  // first write's schedule, the steady part's start, the last write
  dds_time_t steady_wall_ns = 0, end_wall_ns = 0;
  double max_late_s = 0;  // worst lateness of a write against its schedule
  double in_write_s = 0;  // time spent inside dds_write (blocked on acknowledgements, or sending)
  std::vector<std::vector<std::vector<WriteStamp>>> stamps;  // [stream][aircraft][k - k_begin] when recorded
  dds_time_t begin_wall_ns = 0;
  std::vector<std::pair<dds_time_t, std::int64_t>> progress;  // (wall clock, written) every kProgressEvery
};

constexpr auto kProgressEvery = milliseconds(5);

// Samples written by `wall_ns` (linear between two progress notes).
double WrittenAt(const Published& p, dds_time_t wall_ns) {
  const auto& notes = p.progress;
  if (notes.empty() || wall_ns <= notes.front().first) return 0;
  const auto next = std::lower_bound(notes.begin(), notes.end(), std::pair{wall_ns, std::int64_t{0}});
  if (next == notes.end()) return static_cast<double>(notes.back().second);
  const auto prev = next - 1;
  const double share = static_cast<double>(wall_ns - prev->first) / static_cast<double>(next->first - prev->first);
  return static_cast<double>(prev->second) + share * static_cast<double>(next->second - prev->second);
}

// The shortest sleep of a batched publisher between two flushes.
constexpr auto kBatchPeriod = milliseconds(1);

// Writes the streams in the order of their schedules; at steady_after_s calls
// on_steady() once (the CPU reading of the steady part). `batched`: the writer was
// created with Cyclone's write batching on (dds_write_set_batch, as ddsperf does) and the bench
// flushes whenever it has caught up with its schedule, then sleeps at least
// kBatchPeriod, so what falls due meanwhile leaves in a few datagrams (a gateway that
// forwards its aircraft every millisecond); otherwise every sample leaves in a datagram
// of its own, as augur-plant publish and most publishers send.
Published Publish(dds_entity_t writer, const std::vector<Stream>& streams, double steady_after_s,
                  const std::function<void()>& on_steady, bool batched = false) {
  struct Due {
    Clock::time_point at;
    int stream, aircraft;
    std::int64_t k;
    bool operator>(const Due& o) const { return at > o.at; }
  };
  Published out;
  out.stamps.resize(streams.size());
  const Clock::time_point t0 = Clock::now() + milliseconds(20);
  const auto after = [&](double s) {
    return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  std::priority_queue<Due, std::vector<Due>, std::greater<>> due;
  for (int s = 0; s < static_cast<int>(streams.size()); ++s) {
    const Stream& st = streams[s];
    if (st.record) out.stamps[s].assign(st.aircraft, std::vector<WriteStamp>(st.k_end - st.k_begin));
    for (int i = 0; i < st.aircraft; ++i)
      if (st.k_begin < st.k_end) due.push({after(st.start_s + i * st.stagger_s), s, i, st.k_begin});
  }
  out.begin = t0;
  out.steady = after(steady_after_s);
  bool steady_done = false;
  augur_wire_Telemetry sample;
  Clock::time_point now = Clock::now();
  out.begin_wall_ns = dds_time();
  Clock::time_point next_note = now;
  while (!due.empty()) {
    if (now >= next_note) {
      out.progress.emplace_back(dds_time(), out.written);
      next_note = now + kProgressEvery;
    }
    if (!steady_done && now >= out.steady) {
      steady_done = true;
      on_steady();
      out.steady = Clock::now();
      out.steady_wall_ns = dds_time();
      out.written_at_steady = out.written;
    }
    const Due d = due.top();
    if (d.at > now) {
      Clock::time_point until = batched ? std::max(d.at, now + kBatchPeriod) : d.at;
      if (batched) dds_write_flush(writer);
      std::this_thread::sleep_until(steady_done ? until : std::min(until, out.steady));
      now = Clock::now();
      continue;
    }
    due.pop();
    const Stream& st = streams[d.stream];
    const auto size = static_cast<std::int64_t>(st.rows->size());
    const std::int64_t row = st.offset(d.aircraft) + d.k;
    sample = (*st.rows)[row % size];
    sample.aircraft_id = st.first_id + d.aircraft;
    sample.time_s = static_cast<double>(row) * st.row_interval_s;
    out.max_late_s = std::max(out.max_late_s, SecondsBetween(d.at, now));
    if (st.record) out.stamps[d.stream][d.aircraft][d.k - st.k_begin] = {sample.time_s, Clock::now(), dds_time()};
    const Clock::time_point before_write = Clock::now();
    for (;;) {
      const dds_return_t rc = dds_write(writer, &sample);
      if (rc == DDS_RETCODE_OK) break;
      if (rc != DDS_RETCODE_TIMEOUT) Fail(std::string("writing Telemetry: ") + dds_strretcode(rc));
      ++out.write_timeouts;
    }
    ++out.written;
    now = Clock::now();
    if (steady_done) out.in_write_s += SecondsBetween(before_write, now);
    if (d.k + 1 < st.k_end)
      due.push({after(st.start_s + d.aircraft * st.stagger_s + static_cast<double>(d.k + 1 - st.k_begin) / st.rate_hz),
                d.stream, d.aircraft, d.k + 1});
  }
  if (!steady_done) {  // a run shorter than its skip: the steady part is empty
    on_steady();
    out.steady = Clock::now();
    out.steady_wall_ns = dds_time();
    out.written_at_steady = out.written;
  }
  if (batched) dds_write_flush(writer);
  out.end = Clock::now();
  out.end_wall_ns = dds_time();
  out.progress.emplace_back(out.end_wall_ns, out.written);
  return out;
}

// The service.

constexpr const char* kLoopbackUri = "file://" AUGUR_LOOPBACK_CONFIG;

struct Setup {
  std::string service_bin = AUGUR_SERVICE_BIN;
  std::string library;
  std::string work_dir;
  dds_domainid_t domain;
  double status_period_s = 30;
};

// What the service took, from its health reports: each report's rate over the period
// since the one before, integrated over the service's wall clock. Samples taken up to
// `wall_ns` (linear within a period).
double TakenUpTo(const std::vector<SeenHealth>& healths, dds_time_t wall_ns) {
  const double at_s = static_cast<double>(wall_ns) / 1e9;
  double taken = 0;
  for (std::size_t i = 1; i < healths.size(); ++i) {
    const double a = healths[i - 1].reported_utc_s, b = healths[i].reported_utc_s;
    if (b <= a) continue;
    if (at_s >= b) {
      taken += healths[i].ingest_samples_per_s * (b - a);
    } else {
      if (at_s > a) taken += healths[i].ingest_samples_per_s * (at_s - a);
      break;
    }
  }
  return taken;
}

// What the bench wrote and what the service took over the same stretches of time: the
// service's health periods that lie wholly within [from_ns, to_ns] (a period the
// writes end in is partly idle, and interpolating within it would understate the
// rate). Per second; zeros when no whole period fits.
struct MatchedRates {
  double offered_per_s = 0, taken_per_s = 0;
};
MatchedRates Matched(const std::vector<SeenHealth>& healths, const Published& p, dds_time_t from_ns, dds_time_t to_ns) {
  const double from_s = static_cast<double>(from_ns) / 1e9, to_s = static_cast<double>(to_ns) / 1e9;
  double taken = 0, offered = 0, span_s = 0;
  for (std::size_t i = 1; i < healths.size(); ++i) {
    const double a = healths[i - 1].reported_utc_s, b = healths[i].reported_utc_s;
    if (a < from_s || b > to_s || b <= a) continue;
    taken += healths[i].ingest_samples_per_s * (b - a);
    offered += WrittenAt(p, static_cast<dds_time_t>(b * 1e9)) - WrittenAt(p, static_cast<dds_time_t>(a * 1e9));
    span_s += b - a;
  }
  if (span_s <= 0) return {};
  return {offered / span_s, taken / span_s};
}

struct RunSpec {
  std::string name;
  std::vector<Stream> streams;
  double steady_after_s = 2;                   // the part before (new aircraft, discovery) is not measured
  std::optional<std::vector<Stream>> warm_up;  // fed first, not measured
  int aircraft_total = 0;
  double offered_target_per_s = 0;  // of the measured streams
  bool batched = false;             // Publish's
};

struct RunFigures {
  std::string name;
  int aircraft = 0;
  std::int64_t written = 0, write_timeouts = 0;
  double offered_target_per_s = 0, offered_per_s = 0, taken_per_s = 0;
  double offered_matched_per_s = 0;                      // written over the health periods taken_per_s is measured on
  std::vector<std::pair<double, double>> health_series;  // (s since the first write, ingest samples/s reported)
  std::int64_t seen = 0, rejected = 0, lost = 0;
  int statuses_missing = 0;
  std::int64_t taken_health_total = 0;  // every sample the service took, by its health reports
  std::int64_t gaps = 0;
  double service_cores = 0, bench_cores = 0, max_late_ms = 0, steady_s = 0;
  double in_write_share = 0;  // of the steady part, the bench's time inside dds_write
  std::map<std::string, double> service_cores_by_thread, bench_cores_by_thread;
  std::int64_t rss_start_kib = 0, rss_end_kib = 0;
  double rss_per_aircraft_kib = 0;
  double drain_s = 0;  // from the last write until the service had taken everything
  std::int64_t service_errors = 0;
  int exit_code = -1;
  Published published;
  std::vector<SeenAlarm> alarms;
  std::string service_log;
};

std::string Tail(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (std::size_t n = 0; at > 0 && n <= lines;) {
    --at;
    if (text[at] == '\n') ++n;
  }
  return text.substr(at);
}

// Waits until the service just started reports its first health and its Telemetry
// reader matches the bench's writer.
void AwaitService(Probe& probe, ChildProcess& service, const std::string& log) {
  const int pid = service.pid();
  if (!probe.AwaitHealth([&](const SeenHealth& h) { return h.process_id == pid; }, seconds(20)))
    Fail("the service never reported (" + log + "):\n" + Tail(service.Output(), 20));
  if (!probe.AwaitMatched(1, seconds(10))) Fail("the service's Telemetry reader never matched");
  std::this_thread::sleep_for(milliseconds(300));  // discovery's last exchanges
}

// Waits until the service has taken everything written up to now: every sample
// acknowledged, then a health report with nothing taken. Returns the seconds from
// `from` to the last report that took something, which ends the backlog (to the report
// period).
double Drain(Probe& probe, const RunSpec& spec, int pid, Clock::time_point from) {
  for (const bool batched : {false, true})
    if (dds_return_t rc = dds_wait_for_acks(probe.writer(batched), DDS_SECS(60)); rc < 0)
      Progress(spec.name + ": the service did not acknowledge every sample: " + dds_strretcode(rc));
  const auto acked = Clock::now();
  const auto idle = probe.AwaitHealth(
      [&](const SeenHealth& h) { return h.process_id == pid && h.received > acked && h.ingest_samples_per_s == 0; },
      seconds(120));
  if (!idle) Progress(spec.name + ": the service still takes samples 120 s after the last write");
  double last_busy_s = 0;
  for (const auto& h : probe.Healths())
    if (h.process_id == pid && h.received > from && h.ingest_samples_per_s > 0)
      last_busy_s = std::max(last_busy_s, SecondsBetween(from, h.received));
  return last_busy_s;
}

// Publishes the run's streams into f.published, with the rates offered and the CPU of
// the service (`pid`) and of the bench over the steady part.
void PublishMeasured(Probe& probe, const RunSpec& spec, int pid, RunFigures& f) {
  CpuTimes service_cpu{}, bench_cpu{};
  f.published = Publish(
      probe.writer(spec.batched), spec.streams, spec.steady_after_s,
      [&] {
        service_cpu = ReadCpu(pid);
        bench_cpu = ReadCpu(::getpid());
      },
      spec.batched);
  const CpuTimes service_cpu_end = ReadCpu(pid), bench_cpu_end = ReadCpu(::getpid());
  const Published& p = f.published;
  f.written += p.written;
  f.write_timeouts += p.write_timeouts;
  f.max_late_ms = p.max_late_s * 1e3;
  f.steady_s = SecondsBetween(p.steady, p.end);
  if (f.steady_s > 0) f.in_write_share = p.in_write_s / f.steady_s;
  if (f.steady_s > 0) {
    f.offered_per_s = static_cast<double>(p.written - p.written_at_steady) / f.steady_s;
    f.service_cores = (service_cpu_end.total_s - service_cpu.total_s) / f.steady_s;
    f.bench_cores = (bench_cpu_end.total_s - bench_cpu.total_s) / f.steady_s;
    const auto per_thread = [&](const CpuTimes& a, const CpuTimes& b, std::map<std::string, double>& into) {
      for (const auto& [name, s] : b.by_name_s) {
        const auto before = a.by_name_s.find(name);
        into[name] = (s - (before == a.by_name_s.end() ? 0.0 : before->second)) / f.steady_s;
      }
    };
    per_thread(service_cpu, service_cpu_end, f.service_cores_by_thread);
    per_thread(bench_cpu, bench_cpu_end, f.bench_cores_by_thread);
  }
}

// What the service's health reports (`pid`'s) say it took of what was published.
void AddHealthFigures(Probe& probe, int pid, RunFigures& f) {
  const Published& p = f.published;
  std::vector<SeenHealth> healths;
  for (const auto& h : probe.Healths())
    if (h.process_id == pid) healths.push_back(h);
  const MatchedRates matched = Matched(healths, p, p.steady_wall_ns, p.end_wall_ns);
  f.taken_per_s = matched.taken_per_s;
  f.offered_matched_per_s = matched.offered_per_s;
  for (const auto& h : healths)
    f.health_series.emplace_back(h.reported_utc_s - static_cast<double>(p.begin_wall_ns) / 1e9, h.ingest_samples_per_s);
  f.taken_health_total = std::llround(TakenUpTo(healths, std::numeric_limits<dds_time_t>::max() / 2));
  if (!healths.empty()) f.service_errors = healths.back().errors;
}

// Stops the service and counts, from every aircraft's final MonitorStatus, the samples
// it saw, rejected and found gaps in: the service publishes them on stopping and waits
// (1 s at most) for the acknowledgements, so what the reader holds then is the last word.
void StopAndCount(Probe& probe, ChildProcess& service, const RunSpec& spec, RunFigures& f) {
  service.Signal(SIGTERM);
  const auto code = service.Wait(seconds(60));
  f.exit_code = code ? *code : -1;
  if (!code) Progress(spec.name + ": the service did not stop within 60 s");
  std::map<int, SeenStatus> statuses;
  for (auto quiet_since = Clock::now(), give_up = Clock::now() + seconds(5); Clock::now() < give_up;) {
    if (probe.TakeStatuses(&statuses) > 0) quiet_since = Clock::now();
    if (Clock::now() - quiet_since > milliseconds(300)) break;
    std::this_thread::sleep_for(milliseconds(20));
  }
  for (const Stream& st : spec.streams)
    for (int i = 0; i < st.aircraft; ++i) {
      const auto it = statuses.find(st.first_id + i);
      if (it == statuses.end()) {
        ++f.statuses_missing;
        continue;
      }
      f.seen += it->second.samples_seen;
      f.rejected += it->second.rejected;
      f.gaps += it->second.gaps;
    }
}

RunFigures Run(Probe& probe, const Setup& setup, const RunSpec& spec) {
  RunFigures f;
  f.name = spec.name;
  f.aircraft = spec.aircraft_total;
  f.offered_target_per_s = spec.offered_target_per_s;
  probe.Forget();
  if (!probe.AwaitMatched(0, seconds(10))) Fail("a reader of an earlier service is still matched");
  const std::string log = setup.work_dir + "/service-" + spec.name + ".log";
  ChildProcess service(setup.service_bin,
                       {"--library", setup.library, "--domain", std::to_string(setup.domain), "--status-period-s",
                        Format("%g", setup.status_period_s), "--health-period-s", "0.5", "--max-aircraft",
                        std::to_string(spec.aircraft_total + 16), "--max-aircraft-rate-hz", "1000000",
                        // The whole fleet starts at once: a load, not a flood of fake ids.
                        "--max-new-aircraft-rate-hz", "1000000"},
                       {{"CYCLONEDDS_URI", kLoopbackUri}}, log);
  const int pid = service.pid();
  AwaitService(probe, service, log);
  f.rss_start_kib = ReadRssKiB(pid);
  Progress(spec.name + ": service pid " + std::to_string(pid) + " up, " + std::to_string(f.rss_start_kib) +
           " KiB resident");

  if (spec.warm_up) {
    Progress(spec.name + ": warming the monitors up");
    const Published warm = Publish(probe.writer(), *spec.warm_up, 1e9, [] {});
    f.written += warm.written;
    f.write_timeouts += warm.write_timeouts;
    Drain(probe, spec, pid, warm.end);
  }
  PublishMeasured(probe, spec, pid, f);
  f.drain_s = Drain(probe, spec, pid, f.published.end);
  f.rss_end_kib = ReadRssKiB(pid);
  if (spec.aircraft_total > 0)
    f.rss_per_aircraft_kib = static_cast<double>(f.rss_end_kib - f.rss_start_kib) / spec.aircraft_total;
  AddHealthFigures(probe, pid, f);

  StopAndCount(probe, service, spec, f);
  f.lost = f.written - f.seen - f.rejected;
  f.alarms = probe.Alarms();
  f.service_log = log;
  Progress(spec.name + ": " + std::to_string(f.written) + " written, " + std::to_string(f.seen) + " seen, " +
           std::to_string(f.rejected) + " rejected, " + std::to_string(f.lost) + " lost, " +
           Format("%.0f", f.offered_per_s) + " offered/s, " + Format("%.0f", f.taken_per_s) + " taken/s, " +
           Format("%.2f", f.service_cores) + " cores");
  return f;
}

// ddsperf on the same configuration.

struct DdsperfFigures {
  std::string label;
  bool ran = false;
  double rate_per_s = 0;
  std::int64_t received = 0, lost = 0;
  int sub_exit = -1, pub_exit = -1;
  std::vector<std::string> commands;
};

// `keys` > 0: that many key values (-n) on both sides, and the subscriber reads as the
// service does: KEEP_LAST AUGUR_WIRE_TELEMETRY_DEPTH (-k) taken from a waitset (the
// publisher keeps its default KEEP_ALL, as the bench's writer does). 0: ddsperf's
// defaults (one key, KEEP_ALL, a listener).
DdsperfFigures RunDdsperf(const std::string& binary, const Setup& setup, int seconds_run, int size_bytes, int keys,
                          const std::string& label) {
  DdsperfFigures d;
  d.label = label;
  const std::string domain = std::to_string(setup.domain);
  std::vector<std::string> sub_args = {"-i", domain, "-D", std::to_string(seconds_run + 3)};
  std::vector<std::string> pub_args = {"-i", domain, "-D", std::to_string(seconds_run)};
  if (keys > 0) {
    for (auto* args : {&sub_args, &pub_args}) args->insert(args->end(), {"-n", std::to_string(keys)});
    sub_args.insert(sub_args.end(), {"-k", std::to_string(AUGUR_WIRE_TELEMETRY_DEPTH)});
  }
  sub_args.emplace_back("sub");
  if (keys > 0) sub_args.emplace_back("waitset");
  pub_args.insert(pub_args.end(), {"pub", "size", std::to_string(size_bytes)});
  const auto line = [&](const std::vector<std::string>& args) {
    std::string text = binary;
    for (const auto& a : args) text += " " + a;
    return text;
  };
  d.commands = {line(sub_args), line(pub_args)};
  ChildProcess sub(binary, sub_args, {{"CYCLONEDDS_URI", kLoopbackUri}},
                   setup.work_dir + "/ddsperf-" + label + "-sub.log");
  std::this_thread::sleep_for(seconds(1));
  ChildProcess pub(binary, pub_args, {{"CYCLONEDDS_URI", kLoopbackUri}},
                   setup.work_dir + "/ddsperf-" + label + "-pub.log");
  const auto pub_code = pub.Wait(seconds(seconds_run + 20));
  const auto sub_code = sub.Wait(seconds(seconds_run + 25));
  d.pub_exit = pub_code ? *pub_code : -1;
  d.sub_exit = sub_code ? *sub_code : -1;
  // "[pid] 2.000  size 136 total 456419 lost 0 delta 242804 lost 0 rate 242.80 kS/s ..."
  const std::regex pattern(R"(\]\s+([0-9.]+)\s+size\s+\d+\s+total\s+(\d+)\s+lost\s+(\d+)\s+delta\s+(\d+))");
  struct Line {
    double t_s;
    std::int64_t total, lost, delta;
  };
  std::vector<Line> lines;
  std::istringstream output(sub.Output());
  for (std::string text; std::getline(output, text);) {
    std::smatch m;
    if (std::regex_search(text, m, pattern) && std::stoll(m[4]) > 0)
      lines.push_back({std::stod(m[1]), std::stoll(m[2]), std::stoll(m[3]), std::stoll(m[4])});
  }
  if (lines.empty()) return d;
  d.ran = true;
  d.received = lines.back().total;
  d.lost = lines.back().lost;
  std::int64_t largest = 0;
  for (const Line& l : lines) largest = std::max(largest, l.delta);
  std::erase_if(lines, [&](const Line& l) { return l.delta * 10 < largest; });
  // The first second holds discovery and the last one the end of the publisher: the
  // rate is taken over the whole seconds between.
  if (lines.size() >= 3) {
    const Line& a = lines.front();
    const Line& b = lines[lines.size() - 2];
    d.rate_per_s = static_cast<double>(b.total - a.total) / (b.t_s - a.t_s);
  } else {
    d.rate_per_s = static_cast<double>(lines.back().total) / lines.back().t_s;
  }
  return d;
}

// The parts.

struct FleetSize {
  int aircraft;
  double rate_hz;
};
std::optional<FleetSize> ParseFleet(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  try {
    const FleetSize f{std::stoi(text.substr(0, x)), std::stod(text.substr(x + 1))};
    if (f.aircraft < 1 || !(f.rate_hz > 0)) return std::nullopt;
    return f;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}
std::string FleetName(int aircraft, double rate_hz) { return std::to_string(aircraft) + "x" + Format("%g", rate_hz); }

struct Config {
  std::vector<FleetSize> ingest = {{1000, 10}, {10000, 1}};
  double duration_s = 20;
  bool warm_up = false;
  double warm_up_rate = 20000;
  int max_rate_aircraft = 1000;
  double max_rate_start_hz = 10, max_rate_limit_hz = 1280, max_rate_step_s = 6;
  int max_rate_refine = 2;
  bool max_rate_plain = true, max_rate_batched = true;
  std::string ddsperf = AUGUR_DDSPERF_BIN;
  int ddsperf_s = 10;
  bool use_ddsperf = true;
  int latency_aircraft = 200;
  double latency_rate_hz = 50;
  FleetSize latency_background = {1000, 10};
  double latency_duration_s = 30;
  bool parts_ingest = true, parts_max_rate = true, parts_latency = true;
  bool json = false;
};

double SteadyAfter(FleetSize fleet, double duration_s) {
  return std::min(duration_s / 4, std::max(2.0, 5.0 / fleet.rate_hz));
}

RunFigures IngestRun(Probe& probe, const Setup& setup, const Config& config,
                     const std::vector<augur_wire_Telemetry>& normal, FleetSize fleet, double duration_s,
                     const std::string& name, bool warm_up, bool batched = false) {
  RunSpec spec;
  spec.name = name;
  spec.batched = batched;
  const auto samples = static_cast<std::int64_t>(std::llround(duration_s * fleet.rate_hz));
  const std::int64_t first = warm_up ? kWarmupSamples : 0;
  spec.streams = {EvenFleet(normal, 1, fleet.aircraft, fleet.rate_hz, first, first + samples)};
  if (warm_up)
    spec.warm_up = std::vector<Stream>{
        EvenFleet(normal, 1, fleet.aircraft, config.warm_up_rate / fleet.aircraft, 0, kWarmupSamples)};
  // Skipped: discovery's last exchanges and the first sample of every aircraft, which
  // creates its monitor (and publishes its first Alarm and MonitorStatus): for 10,000
  // aircraft the service needs a few seconds to catch up with that.
  spec.steady_after_s = SteadyAfter(fleet, duration_s);
  spec.aircraft_total = fleet.aircraft;
  spec.offered_target_per_s = fleet.aircraft * fleet.rate_hz;
  return Run(probe, setup, spec);
}

struct MaxRateStep {
  double rate_hz;
  RunFigures figures;
  bool passed;
  bool kept_up;  // the service lost, refused and left nothing of what was offered
  std::string why;
};

MaxRateStep MaxRateRun(Probe& probe, const Setup& setup, const Config& config,
                       const std::vector<augur_wire_Telemetry>& normal, double rate_hz, bool batched) {
  MaxRateStep step{
      rate_hz,
      IngestRun(probe, setup, config, normal, {config.max_rate_aircraft, rate_hz}, config.max_rate_step_s,
                std::string(batched ? "batched-" : "plain-") + FleetName(config.max_rate_aircraft, rate_hz), false,
                batched),
      true, true, ""};
  const RunFigures& f = step.figures;
  std::vector<std::string> why;
  if (f.lost != 0) why.push_back(std::to_string(f.lost) + " lost");
  if (f.rejected != 0) why.push_back(std::to_string(f.rejected) + " rejected");
  if (f.statuses_missing != 0) why.push_back(std::to_string(f.statuses_missing) + " statuses missing");
  if (f.taken_per_s < 0.98 * f.offered_matched_per_s)
    why.push_back("taken " + Format("%.1f", 100 * f.taken_per_s / std::max(1.0, f.offered_matched_per_s)) +
                  " % of offered");
  step.kept_up = why.empty();
  if (f.offered_per_s < 0.98 * f.offered_target_per_s)
    why.push_back("offered only " + Format("%.1f", 100 * f.offered_per_s / f.offered_target_per_s) + " %");
  step.passed = why.empty();
  for (const auto& w : why) step.why += (step.why.empty() ? "" : ", ") + w;
  return step;
}

// The rate per aircraft doubled until a step fails, then bisected between the last
// step that passed and the first that failed. A step that fails only because the bench
// offered too little (the machine is shared) is run once more before it counts.
struct Ladder {
  bool batched;
  std::vector<MaxRateStep> steps;
  std::optional<double> best_hz;
  double best_per_s(int aircraft) const { return best_hz ? *best_hz * aircraft : 0; }
  // The most the service took in a step where it kept up with all that was offered,
  // whether or not the bench offered its target: a lower bound of what it sustains.
  double kept_up_per_s() const {
    double most = 0;
    for (const auto& st : steps)
      if (st.kept_up) most = std::max(most, st.figures.taken_per_s);
    return most;
  }
};

Ladder MaxRateLadder(Probe& probe, const Setup& setup, const Config& config,
                     const std::vector<augur_wire_Telemetry>& normal, bool batched) {
  Ladder ladder{batched, {}, std::nullopt};
  const auto run = [&](double hz) {
    ladder.steps.push_back(MaxRateRun(probe, setup, config, normal, hz, batched));
    if (!ladder.steps.back().passed && ladder.steps.back().kept_up)
      ladder.steps.push_back(MaxRateRun(probe, setup, config, normal, hz, batched));
    return ladder.steps.back().passed;
  };
  std::optional<double> failed_hz;
  for (double hz = config.max_rate_start_hz; hz <= config.max_rate_limit_hz * 1.0001; hz *= 2) {
    if (!run(hz)) {
      failed_hz = hz;
      break;
    }
    ladder.best_hz = hz;
  }
  for (int k = 0; k < config.max_rate_refine && failed_hz; ++k) {
    const double low = ladder.best_hz.value_or(0), hz = std::round((low + *failed_hz) / 2);
    if (hz <= low || hz >= *failed_hz) break;
    if (run(hz))
      ladder.best_hz = hz;
    else
      failed_hz = hz;
  }
  return ladder;
}

struct LatencyFigures {
  RunFigures run;
  int accident_aircraft = 0;
  int alarms = 0, missed = 0, other_alarms = 0;
  std::vector<double> latency_ms, service_ms;  // sorted
};

double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

LatencyFigures LatencyRun(Probe& probe, const Setup& setup, const Config& config,
                          const std::vector<augur_wire_Telemetry>& normal,
                          const std::vector<augur_wire_Telemetry>& accident) {
  constexpr int kFirstAccidentId = 100001;
  const auto first_row =
      static_cast<std::int64_t>(std::llround(kAccident_s / kAccidentInterval_s)) - kRowsBeforeAccident;
  const std::int64_t rows = kRowsBeforeAccident + kRowsAfterAccident + 1;
  if (first_row < 0 || first_row + rows > static_cast<std::int64_t>(accident.size()))
    Fail("the accident flight is too short");
  const FleetSize bg = config.latency_background;
  const double d = config.latency_duration_s;
  const double replay_s = static_cast<double>(rows) / config.latency_rate_hz;
  const double spread_s = d - 1.0 - replay_s - 0.5;
  if (spread_s <= 0) Fail("--latency-duration-s is too short for one accident replay");
  RunSpec spec;
  spec.name = "latency";
  spec.streams = {
      EvenFleet(normal, 1, bg.aircraft, bg.rate_hz, 0, static_cast<std::int64_t>(std::llround(d * bg.rate_hz))),
      Stream{&accident, kAccidentInterval_s, kFirstAccidentId, config.latency_aircraft, config.latency_rate_hz, 1.0,
             spread_s / std::max(1, config.latency_aircraft - 1), 0, rows, [first_row](int) { return first_row; },
             true}};
  spec.steady_after_s = 2;
  spec.aircraft_total = bg.aircraft + config.latency_aircraft;
  spec.offered_target_per_s = bg.aircraft * bg.rate_hz;  // the background; the accident replays come on top
  LatencyFigures out;
  out.accident_aircraft = config.latency_aircraft;
  out.run = Run(probe, setup, spec);
  const auto& stamps = out.run.published.stamps[1];
  std::map<int, const SeenAlarm*> raised;
  for (const SeenAlarm& a : out.run.alarms) {
    if (a.state != augur_wire_ALARM_RAISED) continue;
    if (a.aircraft < kFirstAccidentId || a.aircraft >= kFirstAccidentId + config.latency_aircraft) {
      ++out.other_alarms;
      continue;
    }
    raised.try_emplace(a.aircraft, &a);  // the first alarm of each aircraft
  }
  for (const auto& [aircraft, a] : raised) {
    const auto& writes = stamps[static_cast<std::size_t>(aircraft - kFirstAccidentId)];
    const double raised_s = a->raised_s;  // clang 14 cannot capture a structured binding
    const auto completing =
        std::find_if(writes.begin(), writes.end(), [&](const WriteStamp& w) { return w.time_s >= raised_s; });
    if (completing == writes.end()) continue;
    out.latency_ms.push_back(SecondsBetween(completing->steady, a->received) * 1e3);
    out.service_ms.push_back(static_cast<double>(a->source_ns - completing->wall_ns) / 1e6);
  }
  out.alarms = static_cast<int>(out.latency_ms.size());
  out.missed = config.latency_aircraft - static_cast<int>(raised.size());
  std::sort(out.latency_ms.begin(), out.latency_ms.end());
  std::sort(out.service_ms.begin(), out.service_ms.end());
  return out;
}

// The options.

// A number option at least `low` into `into`; false when it is given but is not one.
bool NumberOption(const cli::Arguments& args, const char* name, double& into, double low) {
  if (auto v = args.Value(name)) {
    try {
      into = std::stod(*v);
    } catch (const std::exception&) {
      return false;
    }
    return into >= low;
  }
  return true;
}

// What to run and for how long. A bad option is InvalidArgument with the message to print.
Result<Config> ParseConfig(const cli::Arguments& args) {
  Config config;
  double max_rate_aircraft = config.max_rate_aircraft, refine = config.max_rate_refine, ddsperf_s = config.ddsperf_s;
  double latency_aircraft = config.latency_aircraft;
  for (auto [name, into, low] :
       {std::tuple{"duration-s", &config.duration_s, 0.5}, std::tuple{"warm-up-rate", &config.warm_up_rate, 1.0},
        std::tuple{"max-rate-aircraft", &max_rate_aircraft, 1.0},
        std::tuple{"max-rate-start-hz", &config.max_rate_start_hz, 0.01},
        std::tuple{"max-rate-limit-hz", &config.max_rate_limit_hz, 0.01},
        std::tuple{"max-rate-step-s", &config.max_rate_step_s, 2.0}, std::tuple{"max-rate-refine", &refine, 0.0},
        std::tuple{"ddsperf-s", &ddsperf_s, 3.0}, std::tuple{"latency-aircraft", &latency_aircraft, 1.0},
        std::tuple{"latency-rate-hz", &config.latency_rate_hz, 0.1},
        std::tuple{"latency-duration-s", &config.latency_duration_s, 5.0}})
    if (!NumberOption(args, name, *into, low))
      return Status::InvalidArgument(std::string("--") + name + ": not a number of at least " + Format("%g", low));
  config.max_rate_aircraft = static_cast<int>(max_rate_aircraft);
  config.max_rate_refine = static_cast<int>(refine);
  config.ddsperf_s = static_cast<int>(ddsperf_s);
  config.latency_aircraft = static_cast<int>(latency_aircraft);
  if (args.Has("ingest")) {
    config.ingest.clear();
    for (const auto& text : args.Values("ingest")) {
      const auto fleet = ParseFleet(text);
      if (!fleet) return Status::InvalidArgument("--ingest: '" + text + "' is not NxR (e.g. 1000x10)");
      config.ingest.push_back(*fleet);
    }
  }
  if (auto text = args.Value("latency-background")) {
    const auto fleet = ParseFleet(*text);
    if (!fleet) return Status::InvalidArgument("--latency-background: '" + *text + "' is not NxR");
    config.latency_background = *fleet;
  }
  if (auto parts = args.Value("parts")) {
    config.parts_ingest = config.parts_max_rate = config.parts_latency = false;
    std::istringstream list(*parts);
    for (std::string part; std::getline(list, part, ',');) {
      if (part == "ingest")
        config.parts_ingest = true;
      else if (part == "max-rate")
        config.parts_max_rate = true;
      else if (part == "latency")
        config.parts_latency = true;
      else
        return Status::InvalidArgument("--parts: '" + part + "' is not ingest, max-rate or latency");
    }
  }
  if (auto writes = args.Value("max-rate-writes")) {
    if (*writes != "plain" && *writes != "batched" && *writes != "both")
      return Status::InvalidArgument("--max-rate-writes: '" + *writes + "' is not plain, batched or both");
    config.max_rate_plain = *writes != "batched";
    config.max_rate_batched = *writes != "plain";
  }
  config.warm_up = args.Has("warm-up");
  config.json = args.Has("json");
  config.use_ddsperf = !args.Has("no-ddsperf");
  if (auto path = args.Value("ddsperf")) config.ddsperf = *path;
  if (config.use_ddsperf && config.parts_max_rate && ::access(config.ddsperf.c_str(), X_OK) != 0)
    return Status::InvalidArgument("ddsperf not found at '" + config.ddsperf + "' (--ddsperf PATH or --no-ddsperf)");
  return config;
}

// The service's status period and the domain (--domain's, or a free one claimed here);
// the work folder and the library come later.
Result<Setup> ParseSetup(const cli::Arguments& args) {
  Setup setup;
  if (!NumberOption(args, "status-period-s", setup.status_period_s, 0.05))
    return Status::InvalidArgument("--status-period-s: not a number");
  if (auto d = args.Value("domain")) {
    try {
      setup.domain = static_cast<dds_domainid_t>(std::stoi(*d));
    } catch (const std::exception&) {
      return Status::InvalidArgument("--domain: not an integer");
    }
    if (setup.domain > 230) return Status::InvalidArgument("--domain must be 0..230");
  } else {
    setup.domain = testing::TestDomain();
  }
  return setup;
}

// The work folder: --keep's, or a temporary one. True when it is temporary, to be
// removed at the end.
bool MakeWorkFolder(const cli::Arguments& args, Setup& setup) {
  if (auto keep = args.Value("keep")) {
    setup.work_dir = std::filesystem::absolute(*keep).string();
    std::filesystem::create_directories(setup.work_dir);
    return false;
  }
  std::string pattern = (std::filesystem::temp_directory_path() / "augur-bench-ingest-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) Fail("cannot create a temporary folder");
  setup.work_dir = pattern;
  return true;
}

// The library: --db's, or one bootstrapped afresh into the work folder.
void MakeLibrary(const cli::Arguments& args, Setup& setup) {
  if (auto db = args.Value("db")) {
    setup.library = std::filesystem::absolute(*db).string();
    return;
  }
  setup.library = setup.work_dir + "/library.db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(setup.library + suffix);  // a kept folder's
  ChildProcess bootstrap(AUGUR_LIBRARY_BIN, {"bootstrap", "--db", setup.library});
  const auto code = bootstrap.Wait(seconds(300));
  if (code != 0) Fail("augur-library bootstrap failed:\n" + bootstrap.Output());
}

// The whole bench.

constexpr int kSampleBytes = sizeof(augur_wire_Telemetry);  // 136: the XCDR1 payload of @final Telemetry

struct Figures {
  std::vector<RunFigures> ingest;
  std::vector<Ladder> ladders;
  std::vector<DdsperfFigures> ddsperfs;  // [0] ddsperf's defaults: the reference of the target
  std::optional<LatencyFigures> latency;
  double elapsed_s = 0;
};

// Runs the parts asked for, in order: ingest, max-rate (and ddsperf), latency.
Figures RunParts(const Config& config, const Setup& setup, Clock::time_point started) {
  const std::vector<augur_wire_Telemetry> normal = Fly(1, kNormalFlight_s, std::nullopt);
  const std::vector<augur_wire_Telemetry> accident =
      Fly(kAccidentInterval_s, kAccident_s + kRowsAfterAccident * kAccidentInterval_s + 30, kAccidentTbreak_s);

  Probe probe(setup.domain);
  Figures figures;
  if (config.parts_ingest)
    for (const FleetSize& fleet : config.ingest)
      figures.ingest.push_back(IngestRun(probe, setup, config, normal, fleet, config.duration_s,
                                         "ingest-" + FleetName(fleet.aircraft, fleet.rate_hz), config.warm_up));

  if (config.parts_max_rate) {
    for (bool batched : {false, true})
      if (batched ? config.max_rate_batched : config.max_rate_plain)
        figures.ladders.push_back(MaxRateLadder(probe, setup, config, normal, batched));
    if (config.use_ddsperf) {
      Progress("ddsperf: 2 x " + std::to_string(config.ddsperf_s) + " s");
      figures.ddsperfs.push_back(RunDdsperf(config.ddsperf, setup, config.ddsperf_s, kSampleBytes, 0, "default"));
      figures.ddsperfs.push_back(
          RunDdsperf(config.ddsperf, setup, config.ddsperf_s, kSampleBytes, config.max_rate_aircraft, "as-service"));
    }
  }

  if (config.parts_latency) figures.latency = LatencyRun(probe, setup, config, normal, accident);
  figures.elapsed_s = SecondsBetween(started, Clock::now());
  return figures;
}

// The report.

std::string Threads(const std::map<std::string, double>& by_thread) {
  std::vector<std::pair<double, std::string>> threads;
  for (const auto& [name, cores] : by_thread)
    if (cores >= 0.005) threads.emplace_back(cores, name);
  std::sort(threads.rbegin(), threads.rend());
  std::string text;
  for (const auto& [cores, name] : threads) text += (text.empty() ? "" : ", ") + name + " " + Format("%.2f", cores);
  return text;
}

void PrintRunTable(const std::vector<RunFigures>& runs) {
  std::printf("%-14s %9s %10s %10s %9s %6s %6s %7s %7s %9s %9s %9s %7s\n", "run", "written", "offered/s", "taken/s",
              "lost", "rej", "cores", "bench", "drain", "RSS0 KiB", "RSS1 KiB", "KiB/acft", "late");
  for (const auto& f : runs)
    std::printf("%-14s %9lld %10.0f %10.0f %9lld %6lld %6.2f %7.2f %6.1fs %9lld %9lld %9.1f %5.0fms\n", f.name.c_str(),
                static_cast<long long>(f.written), f.offered_per_s, f.taken_per_s, static_cast<long long>(f.lost),
                static_cast<long long>(f.rejected), f.service_cores, f.bench_cores, f.drain_s,
                static_cast<long long>(f.rss_start_kib), static_cast<long long>(f.rss_end_kib), f.rss_per_aircraft_kib,
                f.max_late_ms);
  for (const auto& f : runs) {
    std::printf("  %s: cores by thread: service %s; bench %s\n", f.name.c_str(),
                Threads(f.service_cores_by_thread).c_str(), Threads(f.bench_cores_by_thread).c_str());
    if (f.statuses_missing || f.write_timeouts || f.service_errors || f.exit_code != 0 || f.gaps)
      std::printf("  %s: %d statuses missing, %lld write timeouts, %lld gaps, %lld service errors, exit %d (%s)\n",
                  f.name.c_str(), f.statuses_missing, static_cast<long long>(f.write_timeouts),
                  static_cast<long long>(f.gaps), static_cast<long long>(f.service_errors), f.exit_code,
                  f.service_log.c_str());
  }
}

void JsonRun(json::Writer& w, const RunFigures& f) {
  w.BeginObject();
  w.Key("name").String(f.name);
  w.Key("aircraft").Int(f.aircraft);
  w.Key("written").Int(f.written);
  w.Key("offered_target_per_s").Number(f.offered_target_per_s);
  w.Key("offered_per_s").Number(f.offered_per_s);
  w.Key("taken_per_s").Number(f.taken_per_s);
  w.Key("offered_matched_per_s").Number(f.offered_matched_per_s);
  w.Key("health_series").BeginArray();
  for (const auto& [t, rate] : f.health_series) {
    w.BeginArray();
    w.Number(std::round(t * 1000) / 1000).Number(rate);
    w.EndArray();
  }
  w.EndArray();
  w.Key("taken_health_total").Int(f.taken_health_total);
  w.Key("samples_seen").Int(f.seen);
  w.Key("rejected").Int(f.rejected);
  w.Key("lost").Int(f.lost);
  w.Key("statuses_missing").Int(f.statuses_missing);
  w.Key("gaps").Int(f.gaps);
  w.Key("write_timeouts").Int(f.write_timeouts);
  w.Key("steady_s").Number(f.steady_s);
  w.Key("service_cores").Number(f.service_cores);
  w.Key("service_cores_by_thread").BeginObject();
  for (const auto& [name, cores] : f.service_cores_by_thread) w.Key(name).Number(cores);
  w.EndObject();
  w.Key("bench_cores").Number(f.bench_cores);
  w.Key("bench_cores_by_thread").BeginObject();
  for (const auto& [name, cores] : f.bench_cores_by_thread) w.Key(name).Number(cores);
  w.EndObject();
  w.Key("rss_start_kib").Int(f.rss_start_kib);
  w.Key("rss_end_kib").Int(f.rss_end_kib);
  w.Key("rss_per_aircraft_kib").Number(f.rss_per_aircraft_kib);
  w.Key("drain_s").Number(f.drain_s);
  w.Key("max_late_ms").Number(f.max_late_ms);
  w.Key("in_write_share").Number(f.in_write_share);
  w.Key("service_errors").Int(f.service_errors);
  w.Key("service_exit").Int(f.exit_code);
  w.EndObject();
}

void JsonMaxRate(json::Writer& w, const Config& config, const Figures& figures) {
  // The headline: the publisher that writes as ddsperf does, when it ran.
  const auto& ladders = figures.ladders;
  const auto& ddsperfs = figures.ddsperfs;
  const double best_rate = ladders.empty() ? 0 : ladders.back().best_per_s(config.max_rate_aircraft);
  w.Key("max_rate").BeginObject();
  w.Key("ladders").BeginArray();
  for (const Ladder& ladder : ladders) {
    w.BeginObject();
    w.Key("writes").String(ladder.batched ? "batched" : "plain");
    w.Key("highest_passed_samples_per_s").Number(ladder.best_per_s(config.max_rate_aircraft));
    w.Key("most_kept_up_samples_per_s").Number(ladder.kept_up_per_s());
    w.Key("steps").BeginArray();
    for (const auto& st : ladder.steps) {
      w.BeginObject();
      w.Key("rate_hz_per_aircraft").Number(st.rate_hz);
      w.Key("passed").Bool(st.passed);
      w.Key("why").String(st.why);
      w.Key("run");
      JsonRun(w, st.figures);
      w.EndObject();
    }
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.Key("highest_passed_samples_per_s").Number(best_rate);
  w.Key("ddsperf").BeginArray();
  for (const DdsperfFigures& d : ddsperfs) {
    w.BeginObject();
    w.Key("label").String(d.label);
    w.Key("ran").Bool(d.ran);
    w.Key("rate_per_s").Number(d.rate_per_s);
    w.Key("received").Int(d.received);
    w.Key("lost").Int(d.lost);
    w.Key("commands").BeginArray();
    for (const auto& c : d.commands) w.String(c);
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.Key("ratio").Number(!ddsperfs.empty() && ddsperfs[0].rate_per_s > 0 ? best_rate / ddsperfs[0].rate_per_s : NAN);
  w.EndObject();
}

void JsonLatency(json::Writer& w, const LatencyFigures& latency) {
  w.Key("latency").BeginObject();
  w.Key("accident_aircraft").Int(latency.accident_aircraft);
  w.Key("alarms").Int(latency.alarms);
  w.Key("missed").Int(latency.missed);
  w.Key("other_alarms").Int(latency.other_alarms);
  for (auto [key, p] :
       {std::pair{"p50_ms", 50.0}, std::pair{"p90_ms", 90.0}, std::pair{"p99_ms", 99.0}, std::pair{"max_ms", 100.0}})
    w.Key(key).Number(Percentile(latency.latency_ms, p));
  w.Key("service_p50_ms").Number(Percentile(latency.service_ms, 50));
  w.Key("service_p99_ms").Number(Percentile(latency.service_ms, 99));
  w.Key("run");
  JsonRun(w, latency.run);
  w.EndObject();
}

void PrintJson(const Config& config, const Setup& setup, const Figures& figures) {
  json::Writer w;
  w.BeginObject();
  w.Key("domain").Int(setup.domain);
  w.Key("status_period_s").Number(setup.status_period_s);
  w.Key("sample_bytes").Int(kSampleBytes);
  w.Key("elapsed_s").Number(figures.elapsed_s);
  w.Key("ingest").BeginArray();
  for (const auto& f : figures.ingest) JsonRun(w, f);
  w.EndArray();
  if (config.parts_max_rate) JsonMaxRate(w, config, figures);
  if (figures.latency) JsonLatency(w, *figures.latency);
  w.EndObject();
  std::cout << w.str() << "\n";
}

void PrintLadder(const Config& config, const Ladder& ladder) {
  std::printf("%s writes (%s)\n", ladder.batched ? "Batched" : "Plain",
              ladder.batched ? "Cyclone write batching as ddsperf writes, flushed at most every millisecond"
                             : "a datagram per sample, as augur-plant publish writes");
  std::printf("%8s %10s %10s %10s %9s %6s %6s %7s %6s %5s  %s\n", "Hz/acft", "target/s", "offered/s", "taken/s", "lost",
              "rej", "cores", "bench", "in-wr", "tmo", "verdict");
  for (const auto& st : ladder.steps)
    std::printf("%8g %10.0f %10.0f %10.0f %9lld %6lld %6.2f %7.2f %5.0f%% %5lld  %s\n", st.rate_hz,
                st.figures.offered_target_per_s, st.figures.offered_per_s, st.figures.taken_per_s,
                static_cast<long long>(st.figures.lost), static_cast<long long>(st.figures.rejected),
                st.figures.service_cores, st.figures.bench_cores, 100 * st.figures.in_write_share,
                static_cast<long long>(st.figures.write_timeouts), st.passed ? "pass" : ("FAIL: " + st.why).c_str());
  for (const auto& st : ladder.steps)
    std::printf("  %s: cores by thread: service %s; bench %s\n", st.figures.name.c_str(),
                Threads(st.figures.service_cores_by_thread).c_str(), Threads(st.figures.bench_cores_by_thread).c_str());
  std::printf("  highest passed: %.0f samples/s", ladder.best_per_s(config.max_rate_aircraft));
  if (ladder.best_hz) std::printf(" (%g Hz x %d aircraft)", *ladder.best_hz, config.max_rate_aircraft);
  std::printf("; the most taken with nothing lost, refused or left: %.0f samples/s\n", ladder.kept_up_per_s());
}

void PrintDdsperf(const Config& config, const Setup& setup, const DdsperfFigures& d,
                  const std::vector<Ladder>& ladders) {
  if (!d.ran) {
    std::printf("  ddsperf (%s): no rate in its output (%s/ddsperf-%s-sub.log)\n", d.label.c_str(),
                setup.work_dir.c_str(), d.label.c_str());
    return;
  }
  std::printf(
      "  ddsperf reliable, %s, %d-byte samples: %.0f samples/s (%lld received, %lld lost; exit sub %d pub %d)\n",
      d.label == "default" ? "its defaults (1 key, KEEP_ALL, listener)"
                           : "as the service reads (-n keys, sub KEEP_LAST 64 from a waitset)",
      kSampleBytes, d.rate_per_s, static_cast<long long>(d.received), static_cast<long long>(d.lost), d.sub_exit,
      d.pub_exit);
  for (const auto& c : d.commands) std::printf("    %s\n", c.c_str());
  for (const Ladder& ladder : ladders)
    std::printf(
        "    service (%s writes) / ddsperf (%s): highest passed %.0f / %.0f = %.2f, most taken %.0f / %.0f = "
        "%.2f (target >= 0.5)\n",
        ladder.batched ? "batched" : "plain", d.label.c_str(), ladder.best_per_s(config.max_rate_aircraft),
        d.rate_per_s, ladder.best_per_s(config.max_rate_aircraft) / d.rate_per_s, ladder.kept_up_per_s(), d.rate_per_s,
        ladder.kept_up_per_s() / d.rate_per_s);
}

void PrintLatency(const Config& config, const LatencyFigures& latency) {
  std::printf("\nAlarm latency (%s background, %d accident aircraft at %g Hz, %g s)\n",
              FleetName(config.latency_background.aircraft, config.latency_background.rate_hz).c_str(),
              latency.accident_aircraft, config.latency_rate_hz, config.latency_duration_s);
  PrintRunTable({latency.run});
  std::printf("  alarms %d of %d aircraft (%d without an alarm; %d alarms of background aircraft)\n", latency.alarms,
              latency.accident_aircraft, latency.missed, latency.other_alarms);
  std::printf("  write -> Alarm received: p50 %.3f ms, p90 %.3f ms, p99 %.3f ms, max %.3f ms (target p99 <= 2 ms)\n",
              Percentile(latency.latency_ms, 50), Percentile(latency.latency_ms, 90),
              Percentile(latency.latency_ms, 99), Percentile(latency.latency_ms, 100));
  std::printf("  of which write -> the service's Alarm write (source timestamp): p50 %.3f ms, p99 %.3f ms\n",
              Percentile(latency.service_ms, 50), Percentile(latency.service_ms, 99));
}

void PrintText(const Config& config, const Setup& setup, const Figures& figures) {
  std::printf(
      "augur-bench-ingest: augur-service over Cyclone DDS %s on loopback, domain %d, %d-byte samples, "
      "status every %g s, health every 0.5 s\n",
      DDS_VERSION, setup.domain, kSampleBytes, setup.status_period_s);
  if (!figures.ingest.empty()) {
    std::printf(
        "\nSustained ingest (%g s each; rates and CPU over the steady part: after the first 2 s or 5 "
        "samples per aircraft%s)\n",
        config.duration_s, config.warm_up ? "; monitors warmed up first" : "");
    PrintRunTable(figures.ingest);
    std::printf("  target: no sample lost; resident memory per monitored aircraft <= 32 KiB\n");
  }
  if (config.parts_max_rate) {
    std::printf(
        "\nMaximum sustainable ingest rate (%d aircraft, %g s steps; pass: nothing lost or rejected, "
        ">= 98 %% offered and taken)\n",
        config.max_rate_aircraft, config.max_rate_step_s);
    for (const Ladder& ladder : figures.ladders) PrintLadder(config, ladder);
    for (const DdsperfFigures& d : figures.ddsperfs) PrintDdsperf(config, setup, d, figures.ladders);
  }
  if (figures.latency) PrintLatency(config, *figures.latency);
  std::printf("\n%.0f s in all\n", figures.elapsed_s);
}

int Main(int argc, char** argv) {
  auto args = cli::Arguments::Parse(kOptions, argc, argv, 1);
  if (!args.ok()) {
    std::cerr << "augur-bench-ingest: " << args.status().message() << "\n";
    return cli::kExitBadInput;
  }
  if (args->Has("help")) {
    std::cout << kUsage << "\noptions:\n" << cli::FormatOptions(kOptions);
    return cli::kExitOk;
  }
  const auto bad = [](const std::string& what) {
    std::cerr << "augur-bench-ingest: " << what << "\n";
    return cli::kExitBadInput;
  };
  if (!args->positional().empty()) return bad("unexpected argument '" + args->positional().front() + "'");
  const auto config = ParseConfig(*args);
  if (!config.ok()) return bad(config.status().message());
  auto setup = ParseSetup(*args);
  if (!setup.ok()) return bad(setup.status().message());

  const bool remove_work_dir = MakeWorkFolder(*args, *setup);
  // The bench's own participant may take more Cyclone settings (--bench-cyclone); the
  // service and ddsperf always run on the loopback file alone.
  const std::string bench_uri =
      std::string(kLoopbackUri) + (args->Has("bench-cyclone") ? "," + *args->Value("bench-cyclone") : "");
  ::setenv("CYCLONEDDS_URI", bench_uri.c_str(), 1);
  ::prctl(PR_SET_TIMERSLACK, 1UL);  // the pacing sleeps end when asked, not 50 µs later

  const auto started = Clock::now();
  MakeLibrary(*args, *setup);
  Progress("library " + setup->library + ", domain " + std::to_string(setup->domain) + ", work folder " +
           setup->work_dir);
  const Figures figures = RunParts(*config, *setup, started);
  if (config->json)
    PrintJson(*config, *setup, figures);
  else
    PrintText(*config, *setup, figures);
  if (remove_work_dir) std::filesystem::remove_all(setup->work_dir);
  return cli::kExitOk;
}

}  // namespace
}  // namespace augur::bench

int main(int argc, char** argv) {
  try {
    return augur::bench::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augur-bench-ingest: %s\n", e.what());
    return 1;
  }
}
