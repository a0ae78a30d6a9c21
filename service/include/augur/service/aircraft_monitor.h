// The monitor of one aircraft (DESIGN §5): a state machine driven only by timestamped
// samples, so it runs the same live, accelerated, in replay and in offline evaluation.
//
//   warming up -> nominal -> alarm -> stabilising -> collecting -> consulting
//   consulting -> recognised -> (the adopted model watches on: warming up / nominal)
//   consulting -> unrecognised -> (collects fresh data, consults again)
//
// Nominal: the current model judges each row at its own interval (Detector: the
// thesis's alarm filter, or Augur's accumulated surprise). Alarm: the filter fired; the
// event carries the evidence. In Augur mode the monitor watches all the time: after the
// alarm the same watch judges on (without learning) through stabilising, collecting and
// unrecognised. If it stays quiet for `return_rows` rows the alarm was false: back to
// nominal with it. If it alarms again after at least `new_change_rows` quiet rows, that
// is a new change (an accident after a false alarm): the stabilisation and the
// collection start again from it. Any other alarm of it shows the change persists:
// neither happens any more, and the consultations decide. Stabilising: the transients are waited out (thesis 600 s,
// Augur 180 s). Collecting: samples are kept; the thesis consults once every library
// model has its past + future rows at its own interval, Augur consults every minute
// from the first rows on and publishes each provisional ranking until one is decisive
// (ConsultAugur). Consulting: the ranked hypotheses are published; the best accepted
// model is adopted, or the aircraft is in an unrecognised condition and the library is
// consulted again on fresh data.
//
// Bad samples (a NaN or infinite channel, a time that does not increase, jumps more
// than max_time_jump_s ahead or lies beyond ±kMaxTime_s, a level channel that is not a
// level, another aircraft's id) are rejected, counted by cause, and change nothing else.
// One exception keeps a feed alive whose clock really changed (a publisher restarted,
// or one sample ahead in time was accepted): when kRestartSamples refused samples in a
// row follow one another as a live feed's do (each after the one before, no further
// apart than the watch's gap), the last of them is accepted as a restart of the time
// base: the rows restart as after a gap, a collection starts again, and the event says
// so. An accepted sample ends such a run.
//
// Thread safety: a monitor is owned by one thread; the library snapshot it holds is
// immutable and may be shared.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/consultation.h"
#include "augur/service/detector.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/telemetry.h"
#include "augur/service/watch_rows.h"
#include "augur/status.h"
#include "augur/wire_names.h"

namespace augur::service {

// The wire's enum, with its names (augur/wire_names.h).
using MonitorState = wire_names::MonitorState;
const char* MonitorStateName(MonitorState state);  // for people: "warming up"

struct MonitorConfig {
  std::string initial_model = "B4";  // watches a new aircraft
  DetectorConfig detector;           // the mode, and each mode's detector settings
  ConsultationConfig consultation;   // the thesis's consultation (and the rows Augur's may use)
  AugurScoringConfig scoring;        // the consultation's scoring in Augur mode
  double max_gap_s = 6.0;            // samples further apart break the rows
  // A sample further ahead of the aircraft's last accepted one is refused (REJECT_TIME_JUMP).
  double max_time_jump_s = kDefaultMaxTimeJump_s;
  // Augur: the warm-up of a model adopted after a consultation, which starts from the
  // data collected for it (augur-eval: 0.08 false alarms an hour after 60 rows, 0.06
  // after the 200 of a new aircraft's watch).
  int adopted_warmup_rows = 60;
  // Augur: after an alarm the watch judges on, without learning, whatever the state.
  // As many of its rows without another alarm show the alarm was false: the monitor
  // returns to nominal with the model that watched.
  int return_rows = 30;
  // Its first alarm again after at least this many quiet rows is a new change (e.g. an
  // accident after a false alarm): the collection starts again from it.
  int new_change_rows = 20;

  // The knobs in their ranges (monitor_settings.h), and what no knob reaches: the
  // initial model named, the other row counts, max_gap_s, max_time_jump_s.
  Status Validate() const;
  // The wait after an alarm before collecting, in the detector's mode.
  double stabilisation_s() const {
    return detector.mode == DecisionMode::kThesis ? consultation.stabilisation_s : scoring.stabilisation_s;
  }
};

// The monitor's refusals; the wire's RejectCause also has the service's own
// REJECT_RATE, between them.
enum class RejectCause { kNonFinite, kNotIncreasing, kWrongAircraft, kNotALevel, kTimeJump, kTimeRange };
wire_names::RejectCause WireCause(RejectCause cause);
const char* RejectCauseName(RejectCause cause);  // for people: "non-finite channel"

// Refused samples in a row that agree on a new time base before it is accepted.
inline constexpr int kRestartSamples = 3;

struct MonitorEvent {
  enum class Kind { kStateChanged, kAlarm, kHypotheses, kSampleRejected, kTimeBaseRestarted };
  Kind kind;
  double time_s;
  MonitorState state;                            // after the event
  std::optional<Judgement> alarm;                // kAlarm: the row that raised it
  std::optional<ConsultationResult> hypotheses;  // kHypotheses
  std::optional<RejectCause> rejected;           // kSampleRejected
  std::string detail;                            // one line for the log
};

class AircraftMonitor {
 public:
  static Result<AircraftMonitor> Create(AircraftId aircraft, std::shared_ptr<const library::LibrarySnapshot> library,
                                        const MonitorConfig& config);

  // Runs the pipeline on one sample; the events it caused, in order. An error is a
  // failure of the monitor itself (e.g. a model that cannot read the telemetry).
  Result<std::vector<MonitorEvent>> Observe(const TelemetrySample& sample);

  // A reloaded library: the next watch and consultation use it; the running watch
  // goes on with the model it started with.
  void SetLibrary(std::shared_ptr<const library::LibrarySnapshot> library);

  AircraftId aircraft() const { return aircraft_; }
  MonitorState state() const { return state_; }
  const std::string& current_model() const { return watch_model_; }
  // Samples further apart than this break the watch's rows (max_gap_s, or the watched
  // model's interval when that is longer).
  double watch_gap_s() const { return rows_->max_gap_s(); }
  std::int64_t samples_seen() const { return samples_seen_; }
  std::int64_t rejected(RejectCause cause) const;
  // The samples refused, by cause: only the causes seen.
  const std::map<RejectCause, std::int64_t>& rejected() const { return rejected_; }
  std::optional<double> last_sample_time_s() const { return last_time_s_; }
  std::int64_t time_base_restarts() const { return time_base_restarts_; }

 private:
  AircraftMonitor(AircraftId aircraft, std::shared_ptr<const library::LibrarySnapshot> library, MonitorConfig config)
      : aircraft_(aircraft), library_(std::move(library)), config_(std::move(config)) {}

  // A channel some model of the library reads as levels (pde, ptr): a sample must
  // carry a whole level 0..top there (top: the fewest levels of those models, + 1).
  struct LevelField {
    const TelemetryChannel* channel;
    int top;
  };
  static std::vector<LevelField> LevelFields(const library::LibrarySnapshot& library);
  // Collected samples closer together than this are not kept (a twentieth of the
  // library's shortest interval): the collection's memory is bounded by its span, not
  // by the rate a publisher sends at, and every model still finds a sample within a
  // twentieth of an interval of each of its instants.
  static double CollectSpacing_s(const library::LibrarySnapshot& library);

  Status StartWatch(const std::string& model, std::span<const TelemetrySample> history, bool adopted,
                    std::vector<MonitorEvent>& events);
  Status Watch(const TelemetrySample& sample, std::vector<MonitorEvent>& events);
  // After an alarm: the watch judges the sample's rows on; a new change restarts the
  // stabilisation, enough rows without surprise return to nominal.
  Status Follow(const TelemetrySample& sample, std::vector<MonitorEvent>& events);
  Result<bool> WatchedModelFitsAgain() const;
  void RaiseAlarm(const Judgement& judgement, const std::string& cause, std::vector<MonitorEvent>& events);
  Status Consult(double time_s, std::vector<MonitorEvent>& events);
  Status Collect(const TelemetrySample& sample, std::vector<MonitorEvent>& events);
  // A refused sample's time: whether it completes a run of kRestartSamples on a new time base.
  bool CompletesNewTimeBase(double time_s);
  void RestartTimeBase(const TelemetrySample& sample, std::vector<MonitorEvent>& events);
  void Enter(MonitorState state, double time_s, std::string detail, std::vector<MonitorEvent>& events);

  AircraftId aircraft_;
  std::shared_ptr<const library::LibrarySnapshot> library_;
  std::vector<LevelField> level_fields_;  // of library_
  double collect_spacing_s_ = 0;          // of library_
  MonitorConfig config_;
  MonitorState state_ = MonitorState::kWarmingUp;
  std::string watch_model_;
  std::shared_ptr<const library::LibrarySnapshot> watch_library_;  // the watch reads its model
  std::optional<Detector> watch_;
  std::optional<WatchRows> rows_;
  double alarm_time_s_ = 0.0;
  std::optional<double> last_consult_s_;
  bool following_ = false;      // the watch judges on after its alarm (Augur mode)
  int quiet_rows_ = 0;          // its rows since its last alarm
  bool alarmed_again_ = false;  // it alarmed again since the alarm: the change persists
  std::vector<TelemetrySample> collected_;
  // The watched model's operating point: every channel summed over its rows.
  TelemetrySample operating_sum_;
  std::int64_t operating_rows_ = 0;
  std::optional<OperatingPoint> watched_;  // at the last alarm
  library::ConsultationContext context_;   // outcomes of earlier consultations
  std::optional<double> last_time_s_;
  struct TimeBaseRun {
    double last_s;
    int samples;
  };
  std::optional<TimeBaseRun> new_time_base_;  // refused samples in a row that agree
  std::int64_t time_base_restarts_ = 0;
  std::int64_t samples_seen_ = 0;
  std::map<RejectCause, std::int64_t> rejected_;
};

}  // namespace augur::service
