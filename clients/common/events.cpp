#include "events.h"

#include <cctype>

#include "text.h"

namespace augur::console {
namespace {

// key=value pairs and event words, blank-separated.
class Fields {
 public:
  Fields& Add(std::string_view key, std::string_view value) {
    Separate();
    out_.append(key).append("=").append(FollowValue(value));
    return *this;
  }
  Fields& Add(std::string_view key, double value, int significant = 4) { return Add(key, Number(value, significant)); }
  Fields& SampleTime(std::string_view key, double t_s) { return Add(key, Number(t_s, 10)); }
  Fields& Int(std::string_view key, long long value) { return Add(key, std::to_string(value)); }
  Fields& Bool(std::string_view key, bool value) { return Add(key, value ? "true" : "false"); }
  Fields& Word(std::string_view word) {
    Separate();
    out_.append(word);
    return *this;
  }
  std::string str() && { return std::move(out_); }

 private:
  void Separate() {
    if (!out_.empty()) out_ += ' ';
  }
  std::string out_;
};

// The mode's score of a hypothesis: bits per row (augur), Σ|error| levels (thesis).
double Score(const HypothesisRecord& h, DecisionMode mode) {
  return mode == DecisionMode::kAugur ? h.score_bits : static_cast<double>(h.error_sum_levels);
}

std::string Ranked(const HypothesesRecord& h) {
  std::string out;
  for (const auto& model : h.ranked) {
    if (!out.empty()) out += ',';
    out += model.model + ":" + Number(Score(model, h.mode), 3) + ":" + std::string(Name(model.verdict));
  }
  return out;
}

// The feed's words, in capitals when it is not live: "live", "STALE", "LOST".
std::string FeedWords(FeedState feed) {
  std::string words(Words(feed));
  if (feed != FeedState::kLive)
    for (char& c : words) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return words;
}

}  // namespace

std::string_view Name(EventTopic topic) {
  switch (topic) {
    case EventTopic::kAlarm: return "alarm";
    case EventTopic::kHypotheses: return "hypotheses";
    case EventTopic::kStatus: return "status";
    case EventTopic::kService: return "service";
  }
  return "?";
}

std::string FollowLine(const Event& event) {
  return IsoTime(event.at) + " " + std::string(Name(event.topic)) + " " + event.fields;
}

std::string AlarmWords(const AlarmRecord& a) {
  const std::string evidence = a.mode == DecisionMode::kAugur
                                   ? "surprise " + Number(a.surprise_cusum_bits, 3) + " bits"
                                   : (a.saturation_alarm ? std::string("saturation")
                                                         : "filter " + Number(a.filter_average_levels, 3) + " levels");
  const std::string raised = "raised at " + SampleSeconds(a.raised_s) + " under " + a.watching_model;
  switch (a.state) {
    case AlarmState::kClear: return "alarm clear since " + SampleSeconds(a.since_s);
    case AlarmState::kRaised: return "ALARM " + raised + " (" + evidence + ")";
    case AlarmState::kRecognised:
      return "RECOGNISED as " + a.recognised_model + " (confidence " + Number(a.recognition_confidence, 2) + ") at " +
             SampleSeconds(a.since_s) + "; " + raised;
    case AlarmState::kUnrecognised:
      return "UNRECOGNISED at " + SampleSeconds(a.since_s) + ": no library model explains it; " + raised;
  }
  return "?";
}

std::string RankingWords(const HypothesesRecord& h, std::size_t models) {
  std::string out;
  for (std::size_t k = 0; k < h.ranked.size() && k < models; ++k) {
    const HypothesisRecord& m = h.ranked[k];
    if (!out.empty()) out += ", ";
    out += m.model + " ";
    if (h.mode == DecisionMode::kAugur)
      out += Number(m.score_bits, 2) + (k == 0 ? " bits" : "");
    else
      out += Words(m.verdict);
    if (k == 0 && h.recognised && m.model == h.recognised_model) out += " (recognised)";
  }
  if (h.ranked.size() > models) out += ", +" + std::to_string(h.ranked.size() - models) + " more";
  if (out.empty()) out = "no model ranked";
  return out;
}

Event AlarmEvent(const AlarmRecord& a, WallTime at) {
  Fields f;
  f.Int("aircraft", a.aircraft).Add("state", Name(a.state)).SampleTime("since_s", a.since_s);
  f.SampleTime("raised_s", a.raised_s);
  f.Add("model", a.watching_model).Add("mode", Name(a.mode));
  if (a.state != AlarmState::kClear) {
    if (a.mode == DecisionMode::kAugur)
      f.Add("surprise_bits", a.surprise_cusum_bits);
    else
      f.Add("filter_levels", a.filter_average_levels).Bool("saturation_alarm", a.saturation_alarm);
  }
  if (a.state == AlarmState::kRecognised)
    f.Add("recognised", a.recognised_model).Add("confidence", a.recognition_confidence, 3);
  const Severity severity = a.state == AlarmState::kRaised         ? Severity::kAlarm
                            : a.state == AlarmState::kUnrecognised ? Severity::kWarning
                            : a.state == AlarmState::kRecognised   ? Severity::kNotice
                                                                   : Severity::kInfo;
  return {at, EventTopic::kAlarm, a.aircraft, severity, std::move(f).str(), AlarmWords(a)};
}

Event HypothesesEvent(const HypothesesRecord& h, WallTime at) {
  Fields f;
  f.Int("aircraft", h.aircraft).Int("consultation", h.consultation).SampleTime("time_s", h.time_s);
  f.Add("mode", Name(h.mode)).Bool("complete", h.complete).Add("recognised", h.recognised ? h.recognised_model : "");
  f.Add("confidence", h.confidence, 3);
  f.Add("first", h.ranked.empty() ? "" : h.ranked.front().model);
  f.Add("score", h.ranked.empty() ? 0.0 : Score(h.ranked.front(), h.mode), 3);
  f.Int("models", h.models_consulted).Add("ranked", Ranked(h));
  std::string summary =
      "HYPOTHESES #" + std::to_string(h.consultation) + (h.complete ? " (final) " : " ") + RankingWords(h, 4);
  return {at, EventTopic::kHypotheses, h.aircraft, Severity::kNotice, std::move(f).str(), std::move(summary)};
}

Event StatusEvent(const StatusRecord& s, const StatusRecord* before, bool back, WallTime at) {
  Fields f;
  f.Int("aircraft", s.aircraft).Int("service", s.service_id).Add("state", Name(s.state));
  f.SampleTime("since_s", s.state_since_s).Add("feed", Name(s.feed)).Add("model", s.current_model);
  f.Int("samples", s.samples_seen);
  std::string summary;
  if (before == nullptr || back) {
    summary = std::string(back ? "back: " : "new aircraft: ") + std::string(Words(s.state)) + ", feed " +
              FeedWords(s.feed) + ", model " + s.current_model + ", service " + std::to_string(s.service_id);
  } else {
    const auto add = [&](const std::string& part) { summary += (summary.empty() ? "" : ", ") + part; };
    if (s.state != before->state) add("state " + std::string(Words(s.state)));
    if (s.feed != before->feed) add(s.feed == FeedState::kLive ? "feed live again" : "feed " + FeedWords(s.feed));
    if (s.current_model != before->current_model) add("model " + s.current_model);
    if (summary.empty()) summary = std::string(Words(s.state));
  }
  const Severity severity = s.feed != FeedState::kLive ? Severity::kWarning : Severity::kInfo;
  return {at, EventTopic::kStatus, s.aircraft, severity, std::move(f).str(), std::move(summary)};
}

Event AircraftGoneEvent(const StatusRecord& last, WallTime at) {
  Fields f;
  f.Int("aircraft", last.aircraft).Word("gone").Int("service", last.service_id).Add("state", Name(last.state));
  f.Add("model", last.current_model);
  return {at,
          EventTopic::kStatus,
          last.aircraft,
          Severity::kWarning,
          std::move(f).str(),
          "GONE: service " + std::to_string(last.service_id) + " no longer publishes its status"};
}

Event ServiceUpEvent(const HealthRecord& h, bool restarted, WallTime at) {
  Fields f;
  f.Int("id", h.service_id).Word("up").Int("pid", h.process_id).Add("version", h.software_version);
  f.Int("library", h.library_snapshot_version).Int("models", h.library_models_enabled);
  f.Int("aircraft", h.aircraft_monitored);
  std::string summary = "service " + std::to_string(h.service_id) + (restarted ? " restarted" : " up") + ": pid " +
                        std::to_string(h.process_id) + ", " + h.software_version + ", library v" +
                        std::to_string(h.library_snapshot_version) + " (" + std::to_string(h.library_models_enabled) +
                        " models)";
  return {at,
          EventTopic::kService,
          h.service_id,
          restarted ? Severity::kWarning : Severity::kInfo,
          std::move(f).str(),
          std::move(summary)};
}

Event ServiceErrorEvent(const HealthRecord& h, WallTime at) {
  Fields f;
  f.Int("id", h.service_id).Word("error").Int("errors", h.errors).Add("last_error", h.last_error);
  return {at,
          EventTopic::kService,
          h.service_id,
          Severity::kWarning,
          std::move(f).str(),
          "service " + std::to_string(h.service_id) + " error #" + std::to_string(h.errors) + ": " + h.last_error};
}

Event ServiceGoneEvent(const HealthRecord& last, WallTime at) {
  Fields f;
  f.Int("id", last.service_id).Word("gone").Int("pid", last.process_id);
  return {at,
          EventTopic::kService,
          last.service_id,
          Severity::kWarning,
          std::move(f).str(),
          "service " + std::to_string(last.service_id) + " GONE (pid " + std::to_string(last.process_id) + ")"};
}

Event ServiceIngestEvent(const HealthRecord& h, bool stalled, WallTime at) {
  Fields f;
  f.Int("id", h.service_id).Word(stalled ? "stalled" : "resumed").Add("ingest_age_s", h.ingest_turn_age_s, 3);
  const std::string service = "service " + std::to_string(h.service_id);
  return {at,
          EventTopic::kService,
          h.service_id,
          stalled ? Severity::kAlarm : Severity::kNotice,
          std::move(f).str(),
          stalled ? service + " INGEST STALLED: no turn completed for " + Age(h.ingest_turn_age_s) +
                        "; its aircraft are not monitored"
                  : service + " ingest turning again"};
}

Event ServiceRefusedEvent(const HealthRecord& h, WallTime at) {
  Fields f;
  f.Int("id", h.service_id).Word("refused").Int("new_aircraft_refused", h.new_aircraft_refused);
  f.Int("last_aircraft", h.last_refused_aircraft_id);
  return {at,
          EventTopic::kService,
          h.service_id,
          Severity::kWarning,
          std::move(f).str(),
          "service " + std::to_string(h.service_id) + " " + RefusedWords(h)};
}

Event ServiceStaleEvent(const HealthRecord& last, double health_age_s, WallTime at) {
  Fields f;
  f.Int("id", last.service_id).Word("stale").Add("health_age_s", health_age_s, 3).Int("pid", last.process_id);
  return {at,
          EventTopic::kService,
          last.service_id,
          Severity::kWarning,
          std::move(f).str(),
          "service " + std::to_string(last.service_id) + " STALE: no health for " + Age(health_age_s) +
              " (it reports every " + Age(last.health_period_s) + ")"};
}

Event ServiceFreshEvent(const HealthRecord& h, double silent_s, WallTime at) {
  Fields f;
  f.Int("id", h.service_id).Word("fresh").Add("silent_s", silent_s, 3);
  return {at,
          EventTopic::kService,
          h.service_id,
          Severity::kNotice,
          std::move(f).str(),
          "service " + std::to_string(h.service_id) + " reporting again after " + Age(silent_s) + " of silence"};
}

std::string RefusedWords(const HealthRecord& h) {
  return "refused " + std::to_string(h.new_aircraft_refused) + " new-aircraft samples, last aircraft " +
         std::to_string(h.last_refused_aircraft_id);
}

}  // namespace augur::console
