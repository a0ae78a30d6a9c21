#include "augur/service/aircraft_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "augur/number_text.h"
#include "augur/service/monitor_settings.h"
#include "augur_score.h"

namespace augur::service {
namespace {

namespace v1 = ::augur::library::v1;

v1::Verdict ToLibraryVerdict(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAccepted: return v1::VERDICT_ACCEPTED;
    case Verdict::kPutAside: return v1::VERDICT_PUT_ASIDE;
    default: return v1::VERDICT_REJECTED;
  }
}

}  // namespace

const char* MonitorStateName(MonitorState state) { return wire_names::Words(state).data(); }

wire_names::RejectCause WireCause(RejectCause cause) {
  switch (cause) {
    case RejectCause::kNonFinite: return wire_names::RejectCause::kNonFinite;
    case RejectCause::kNotIncreasing: return wire_names::RejectCause::kNotIncreasing;
    case RejectCause::kWrongAircraft: return wire_names::RejectCause::kWrongAircraft;
    case RejectCause::kNotALevel: return wire_names::RejectCause::kNotALevel;
    case RejectCause::kTimeJump: return wire_names::RejectCause::kTimeJump;
    case RejectCause::kTimeRange: return wire_names::RejectCause::kTimeRange;
  }
  return wire_names::RejectCause::kNonFinite;
}

const char* RejectCauseName(RejectCause cause) { return wire_names::Words(WireCause(cause)).data(); }

Status MonitorConfig::Validate() const {
  const auto invalid = [](const std::string& what) { return Status::InvalidArgument(what); };
  if (initial_model.empty()) return invalid("the initial model is not named");
  if (detector.thesis.warmup_rows < 1) return invalid("detector.thesis.warmup_rows must be at least 1");
  AUGUR_RETURN_IF_ERROR(CheckMonitorKnobs(*this));
  if (consultation.future_rows < 1) return invalid("consultation.future_rows must be at least 1");
  if (scoring.min_rows > consultation.past_rows + consultation.future_rows)
    return invalid("scoring.min_rows must not exceed consultation.past_rows + consultation.future_rows");
  if (!(max_gap_s > 0)) return invalid("max_gap_s must be positive");
  if (!(max_time_jump_s > 0) || max_time_jump_s > kMaxTime_s)
    return invalid("max_time_jump_s must be positive and at most " + FormatSignificant(kMaxTime_s));
  return Status::Ok();
}

std::int64_t AircraftMonitor::rejected(RejectCause cause) const {
  const auto it = rejected_.find(cause);
  return it == rejected_.end() ? 0 : it->second;
}

Result<AircraftMonitor> AircraftMonitor::Create(AircraftId aircraft,
                                                std::shared_ptr<const library::LibrarySnapshot> library,
                                                const MonitorConfig& config) {
  AUGUR_RETURN_IF_ERROR(config.Validate());
  if (!library) return Status::InvalidArgument("a monitor needs a library");
  AircraftMonitor monitor(aircraft, std::move(library), config);
  monitor.level_fields_ = LevelFields(*monitor.library_);
  monitor.collect_spacing_s_ = CollectSpacing_s(*monitor.library_);
  std::vector<MonitorEvent> ignored;
  AUGUR_RETURN_IF_ERROR(monitor.StartWatch(config.initial_model, {}, /*adopted=*/false, ignored));
  return monitor;
}

void AircraftMonitor::SetLibrary(std::shared_ptr<const library::LibrarySnapshot> library) {
  library_ = std::move(library);
  level_fields_ = LevelFields(*library_);
  collect_spacing_s_ = CollectSpacing_s(*library_);
}

double AircraftMonitor::CollectSpacing_s(const library::LibrarySnapshot& library) {
  double shortest_s = std::numeric_limits<double>::infinity();
  for (const auto& model : library.models) shortest_s = std::min(shortest_s, model.model.sampling_interval_s());
  return std::isfinite(shortest_s) ? shortest_s / 20 : 0;
}

std::vector<AircraftMonitor::LevelField> AircraftMonitor::LevelFields(const library::LibrarySnapshot& library) {
  std::vector<LevelField> fields;
  for (const auto& model : library.models)
    for (const auto& v : model.stored.variables()) {
      if (v.preprocessing() != v1::PREPROCESSING_LEVELS) continue;
      const auto channel = std::find_if(TelemetryChannels().begin(), TelemetryChannels().end(),
                                        [&](const TelemetryChannel& c) { return c.name == v.telemetry_field(); });
      if (channel == TelemetryChannels().end()) continue;  // the model cannot be watched; StartWatch says why
      const int top = static_cast<int>(v.levels()) + 1;
      const auto known =
          std::find_if(fields.begin(), fields.end(), [&](const LevelField& f) { return f.channel == &*channel; });
      if (known == fields.end())
        fields.push_back({&*channel, top});
      else
        known->top = std::min(known->top, top);
    }
  return fields;
}

void AircraftMonitor::Enter(MonitorState state, double time_s, std::string detail, std::vector<MonitorEvent>& events) {
  state_ = state;
  MonitorEvent event{MonitorEvent::Kind::kStateChanged, time_s, state, {}, {}, {}, std::move(detail)};
  events.push_back(std::move(event));
}

// Watches with `model`; `history` (the data collected after an accident) fills the
// warm-up so an adopted model watches on at once.
Status AircraftMonitor::StartWatch(const std::string& model, std::span<const TelemetrySample> history, bool adopted,
                                   std::vector<MonitorEvent>& events) {
  const library::LoadedModel* loaded = library_->Find(model);
  if (!loaded) return Status::NotFound("model '" + model + "' is not an enabled model of the library");
  DetectorConfig detector = config_.detector;
  if (adopted) detector.augur.warmup_rows = config_.adopted_warmup_rows;
  AUGUR_ASSIGN_OR_RETURN(auto watch, Detector::Create(*loaded, detector));
  AUGUR_ASSIGN_OR_RETURN(auto rows, WatchRows::Create(*loaded, config_.max_gap_s, config_.detector.mode));
  watch_.emplace(std::move(watch));
  watch_library_ = library_;
  rows_.emplace(std::move(rows));
  watch_model_ = model;
  following_ = false;
  state_ = MonitorState::kWarmingUp;
  operating_sum_ = {};
  operating_rows_ = 0;
  for (const auto& sample : history)
    for (const auto& row : rows_->Push(sample)) {
      AUGUR_ASSIGN_OR_RETURN(auto step, watch_->Observe(row));
    }
  if (!history.empty())
    Enter(watch_->warming_up() ? MonitorState::kWarmingUp : MonitorState::kNominal, history.back().time_s,
          "watching with " + model, events);
  return Status::Ok();
}

Status AircraftMonitor::Watch(const TelemetrySample& sample, std::vector<MonitorEvent>& events) {
  for (const auto& row : rows_->Push(sample)) {
    auto step = watch_->Observe(row);
    if (!step.ok()) return step.status().WithContext("watching with " + watch_model_);
    for (const auto& channel : TelemetryChannels()) operating_sum_.*channel.member += row.sample.*channel.member;
    ++operating_rows_;
    if (state_ == MonitorState::kWarmingUp && !watch_->warming_up())
      Enter(MonitorState::kNominal, row.time_s, "the normal flight is learned; forecasting with " + watch_model_,
            events);
    if (!*step || !(*step)->alarm) continue;
    const Judgement& j = **step;
    watched_ = OperatingPoint{watch_model_, operating_sum_, {}};
    if (const library::LoadedModel* model = watch_library_->Find(watch_model_))
      watched_->learned_means = LearnedMeans(*model);
    for (const auto& channel : TelemetryChannels())
      watched_->mean.*channel.member /= static_cast<double>(operating_rows_);
    following_ = watch_->can_follow();
    watch_->set_adapting(false);
    RaiseAlarm(j, "", events);
    return Status::Ok();
  }
  return Status::Ok();
}

void AircraftMonitor::RaiseAlarm(const Judgement& j, const std::string& cause, std::vector<MonitorEvent>& events) {
  alarm_time_s_ = j.time_s;
  quiet_rows_ = 0;
  alarmed_again_ = false;
  collected_.clear();
  last_consult_s_.reset();
  const bool saturated = std::any_of(j.saturation.begin(), j.saturation.end(), [](int s) { return s != 0; });
  MonitorEvent event{MonitorEvent::Kind::kAlarm,
                     j.time_s,
                     MonitorState::kAlarm,
                     j,
                     {},
                     {},
                     cause + (saturated ? "saturated outputs" : "outputs the model cannot forecast") + " under " +
                         watch_model_ + " (" + DecisionModeName(config_.detector.mode) + " mode)"};
  state_ = MonitorState::kAlarm;
  events.push_back(std::move(event));
  Enter(MonitorState::kStabilising, j.time_s,
        "waiting " + FormatSeconds(config_.stabilisation_s(), 0) + " for the transients", events);
}

// Quiet rows alone do not make an alarm false: an accident that keeps the watched
// model's dynamics (a jammed flap, a shifted centre of gravity) leaves its watch
// quiet. The model must also explain the data collected since, as a consultation
// would accept it: scored, not ruled out by a moved operating point.
Result<bool> AircraftMonitor::WatchedModelFitsAgain() const {
  if (state_ != MonitorState::kCollecting) return false;
  const library::LoadedModel* model = watch_library_->Find(watch_model_);
  if (!model) return false;
  AUGUR_ASSIGN_OR_RETURN(auto evidence, ScoreModel(*model, collected_, config_.consultation, config_.scoring, watched_,
                                                   NoiseOf(collected_, NoiseChannels({model, 1}))));
  return evidence.verdict == Verdict::kAccepted;
}

Status AircraftMonitor::Follow(const TelemetrySample& sample, std::vector<MonitorEvent>& events) {
  for (const auto& row : rows_->Push(sample)) {
    auto step = watch_->Observe(row);
    if (!step.ok()) return step.status().WithContext("watching with " + watch_model_);
    if (!*step) continue;
    const Judgement& j = **step;
    if (j.alarm && !alarmed_again_ && quiet_rows_ >= config_.new_change_rows) {
      const std::string during = MonitorStateName(state_);
      context_ = {};
      RaiseAlarm(j, "a new change while " + during + ": ", events);
      return Status::Ok();
    }
    alarmed_again_ = alarmed_again_ || j.alarm;
    quiet_rows_ = j.alarm ? 0 : quiet_rows_ + 1;
    if (!alarmed_again_ && quiet_rows_ >= config_.return_rows) {
      AUGUR_ASSIGN_OR_RETURN(const bool fits, WatchedModelFitsAgain());
      if (!fits) continue;
      following_ = false;
      watch_->set_adapting(true);
      collected_.clear();
      last_consult_s_.reset();
      context_ = {};
      Enter(MonitorState::kNominal, j.time_s,
            std::to_string(quiet_rows_) + " rows without an alarm: the alarm was false; " + watch_model_ +
                " forecasts again",
            events);
      return Status::Ok();
    }
  }
  return Status::Ok();
}

Status AircraftMonitor::Consult(double time_s, std::vector<MonitorEvent>& events) {
  const bool thesis = config_.detector.mode == DecisionMode::kThesis;
  last_consult_s_ = time_s;
  AUGUR_ASSIGN_OR_RETURN(auto result, thesis ? ConsultThesis(collected_, *library_, context_, config_.consultation)
                                             : ConsultAugur(collected_, *library_, context_, config_.consultation,
                                                            config_.scoring, watched_));
  const bool final = result.recognised || result.complete;
  if (!final) {  // Augur: a provisional ranking; collecting goes on
    const std::string best = result.ranked.empty() ? "none" : result.ranked.front().model;
    events.push_back({MonitorEvent::Kind::kHypotheses,
                      time_s,
                      state_,
                      {},
                      result,
                      {},
                      "provisional, " + std::to_string(collected_.size()) + " samples: " + best + " leads"});
    return Status::Ok();
  }
  Enter(MonitorState::kConsulting, time_s, "the library decides on " + std::to_string(collected_.size()) + " samples",
        events);
  for (const auto& e : result.ranked)
    if (e.verdict != Verdict::kNotTried) context_.outcomes[e.model] = ToLibraryVerdict(e.verdict);
  MonitorEvent event{MonitorEvent::Kind::kHypotheses,
                     time_s,
                     state_,
                     {},
                     result,
                     {},
                     result.recognised                     ? "recognised " + *result.recognised
                     : result.unrecognised_because.empty() ? "no model accepted"
                                                           : "unrecognised: " + result.unrecognised_because};
  events.push_back(std::move(event));
  if (result.recognised) {
    Enter(MonitorState::kRecognised, time_s, "adopting " + *result.recognised, events);
    const std::vector<TelemetrySample> history = std::move(collected_);
    collected_.clear();
    context_ = {};
    if (Status started = StartWatch(*result.recognised, history, /*adopted=*/true, events); !started.ok()) {
      // Never left in a transient state: the aircraft is unrecognised, and collects again.
      Enter(MonitorState::kUnrecognised, time_s, "cannot watch with " + *result.recognised + "; collecting again",
            events);
      return started;
    }
    return Status::Ok();
  }
  // Unrecognised: collect fresh data and consult again, the verdicts now in the context.
  collected_.clear();
  Enter(MonitorState::kUnrecognised, time_s, "unrecognised condition; collecting again", events);
  return Status::Ok();
}

// Keeps the sample and consults when the data are due: the thesis once every model
// has all its rows, Augur every `consult_every_s` once every model has its first rows;
// both counted from the last gap.
Status AircraftMonitor::Collect(const TelemetrySample& sample, std::vector<MonitorEvent>& events) {
  // A gap breaks every model's rows: the collection starts again after it.
  if (!collected_.empty() && sample.time_s - collected_.back().time_s > config_.max_gap_s) {
    collected_.clear();
    last_consult_s_.reset();
  }
  if (collected_.empty() || sample.time_s - collected_.back().time_s >= collect_spacing_s_)
    collected_.push_back(sample);
  const double span = sample.time_s - collected_.front().time_s;
  if (config_.detector.mode == DecisionMode::kThesis) {
    if (span >= RequiredSpan_s(*library_, config_.consultation)) return Consult(sample.time_s, events);
    return Status::Ok();
  }
  if (span >= SpanForRows(*library_, config_.scoring.min_rows) &&
      (!last_consult_s_ || sample.time_s - *last_consult_s_ >= config_.scoring.consult_every_s))
    return Consult(sample.time_s, events);
  return Status::Ok();
}

bool AircraftMonitor::CompletesNewTimeBase(double time_s) {
  if (new_time_base_ && time_s > new_time_base_->last_s && time_s - new_time_base_->last_s <= watch_gap_s())
    ++new_time_base_->samples;
  else
    new_time_base_ = TimeBaseRun{time_s, 1};
  new_time_base_->last_s = time_s;
  if (new_time_base_->samples < kRestartSamples) return false;
  new_time_base_.reset();
  return true;
}

// What was anchored on the old clock starts again on the new one; the monitor's state
// (and the model watching) stays.
void AircraftMonitor::RestartTimeBase(const TelemetrySample& sample, std::vector<MonitorEvent>& events) {
  ++time_base_restarts_;
  rows_->Restart();
  collected_.clear();
  last_consult_s_.reset();
  if (state_ == MonitorState::kStabilising) alarm_time_s_ = sample.time_s;
  events.push_back({MonitorEvent::Kind::kTimeBaseRestarted,
                    sample.time_s,
                    state_,
                    {},
                    {},
                    {},
                    std::to_string(kRestartSamples) +
                        " samples in a row agree on t = " + FormatSignificant(sample.time_s) + " s, after " +
                        FormatSignificant(*last_time_s_) + " s: the feed's time base restarted"});
}

Result<std::vector<MonitorEvent>> AircraftMonitor::Observe(const TelemetrySample& sample) {
  std::vector<MonitorEvent> events;
  const auto reject = [&](RejectCause cause, std::string detail) {
    ++rejected_[cause];
    events.push_back({MonitorEvent::Kind::kSampleRejected, sample.time_s, state_, {}, {}, cause, std::move(detail)});
    return events;
  };
  if (sample.aircraft_id != aircraft_)
    return reject(RejectCause::kWrongAircraft, "sample of aircraft " + std::to_string(sample.aircraft_id));
  if (auto channel = FirstNonFiniteChannel(sample))
    return reject(RejectCause::kNonFinite, std::string(*channel) + " is not finite");
  if (std::abs(sample.time_s) > kMaxTime_s)
    return reject(RejectCause::kTimeRange,
                  "t = " + FormatSignificant(sample.time_s) + " s is beyond ±" + FormatSignificant(kMaxTime_s) + " s");
  for (const auto& [channel, top] : level_fields_)
    if (const double x = sample.*(channel->member); x != std::floor(x) || x < 0 || x > top)
      return reject(RejectCause::kNotALevel, std::string(channel->name) + " = " + FormatSignificant(x) +
                                                 " is not a level 0.." + std::to_string(top));
  if (last_time_s_) {
    const double step_s = sample.time_s - *last_time_s_;
    const bool back = !(step_s > 0), jump = step_s > config_.max_time_jump_s;
    if (!back && !jump) {
      new_time_base_.reset();
    } else if (CompletesNewTimeBase(sample.time_s)) {
      RestartTimeBase(sample, events);
    } else if (back) {
      return reject(RejectCause::kNotIncreasing,
                    "t = " + std::to_string(sample.time_s) + " s after " + std::to_string(*last_time_s_) + " s");
    } else {
      return reject(RejectCause::kTimeJump, "t = " + FormatSignificant(sample.time_s) + " s is " +
                                                FormatSignificant(step_s) + " s after " +
                                                FormatSignificant(*last_time_s_) + " s (max_time_jump_s " +
                                                FormatSignificant(config_.max_time_jump_s) + ")");
    }
  }
  last_time_s_ = sample.time_s;
  ++samples_seen_;

  const bool after_alarm = state_ == MonitorState::kStabilising || state_ == MonitorState::kCollecting ||
                           state_ == MonitorState::kUnrecognised;
  if (following_ && after_alarm) {
    AUGUR_RETURN_IF_ERROR(Follow(sample, events));
    if (state_ == MonitorState::kNominal) return events;
  }

  switch (state_) {
    case MonitorState::kWarmingUp:
    case MonitorState::kNominal: AUGUR_RETURN_IF_ERROR(Watch(sample, events)); break;
    case MonitorState::kStabilising:
      if (sample.time_s >= alarm_time_s_ + config_.stabilisation_s()) {
        Enter(MonitorState::kCollecting, sample.time_s,
              "collecting up to " + FormatSeconds(RequiredSpan_s(*library_, config_.consultation), 0) + " of data",
              events);
        last_consult_s_.reset();
        AUGUR_RETURN_IF_ERROR(Collect(sample, events));
      }
      break;
    case MonitorState::kCollecting:
    case MonitorState::kUnrecognised: AUGUR_RETURN_IF_ERROR(Collect(sample, events)); break;
    case MonitorState::kAlarm:
    case MonitorState::kConsulting:
    case MonitorState::kRecognised: break;  // transient states: left within the same sample
  }
  return events;
}

}  // namespace augur::service
