// What the console says about a change it saw: an Event, with the one line --follow
// prints for it and the words the event log and the alarm list show.
//
// A --follow line (README "augur-console"):
//
//   <wall time, ISO 8601 UTC, ms> <topic> <subject key=value> [<event word>] <key=value>...
//
//   2024-05-01T12:00:01.234Z alarm aircraft=1 state=raised since_s=6012 raised_s=6012 model=B4 mode=augur surprise_bits=23.1
//   2024-05-01T12:09:40.002Z hypotheses aircraft=1 consultation=3 time_s=6800 mode=augur complete=false recognised=B747 confidence=0.87 first=B747 score=0.21 models=5 ranked=B747:0.21:accepted,B13:2.4:rejected,...
//   2024-05-01T12:00:00.100Z status aircraft=1 service=1 state=nominal since_s=1206 feed=live model=B4 samples=1207
//   2024-05-01T12:30:00.000Z status aircraft=1 gone service=1 state=nominal model=B4
//   2024-05-01T11:59:58.000Z service id=1 up pid=4242 version="augur 0.1.0" library=3 models=5 aircraft=0
//   2024-05-01T12:10:00.000Z service id=1 error errors=1 last_error="..."
//   2024-05-01T12:30:00.000Z service id=1 gone pid=4242
//   2024-05-01T12:31:05.000Z service id=1 stalled ingest_age_s=65.2
//   2024-05-01T12:31:09.000Z service id=1 resumed ingest_age_s=0.1
//   2024-05-01T12:40:00.000Z service id=1 refused new_aircraft_refused=120 last_aircraft=40001
//   2024-05-01T12:50:02.000Z service id=1 stale health_age_s=6.5 pid=4242
//   2024-05-01T12:50:09.000Z service id=1 fresh silent_s=9
//
// Topics: alarm, hypotheses, status, service. A value is bare, or in double quotes with
// \" and \\ escaped and control characters made visible (\x1b) when it is empty or
// holds a blank, '"', '\\' or '=' (text.h FollowValue); numbers are plain decimals.
// Keys are never removed from a line kind and new keys are added at the end, so a
// script may split on blanks and '='.
//
// Thread safety: plain values and pure functions.
#pragma once

#include <string>
#include <string_view>

#include "records.h"

namespace augur::console {

enum class EventTopic { kAlarm, kHypotheses, kStatus, kService };
std::string_view Name(EventTopic topic);  // "alarm", "hypotheses", "status", "service"

// How an event is drawn in the event log.
enum class Severity { kInfo, kNotice, kWarning, kAlarm };

struct Event {
  WallTime at;  // when the console received what changed
  EventTopic topic;
  std::int32_t subject = 0;  // the aircraft id; the service id for kService
  Severity severity = Severity::kInfo;
  std::string fields;   // the --follow line after the topic
  std::string summary;  // in words, e.g. "ALARM raised at 6012 s under B4 (surprise 23.1 bits)"
};

// "<IsoTime(at)> <topic> <fields>", without a newline.
std::string FollowLine(const Event& event);

// The alarm as it stands now.
Event AlarmEvent(const AlarmRecord& alarm, WallTime at);
// A new consultation.
Event HypothesesEvent(const HypothesesRecord& hypotheses, WallTime at);
// The aircraft's state, feed or model changed from `before`; nullptr when the aircraft
// is new to the console, `back` when its status had lost its writer.
Event StatusEvent(const StatusRecord& status, const StatusRecord* before, bool back, WallTime at);
// The aircraft's MonitorStatus lost its writer: the service that monitored it is gone.
Event AircraftGoneEvent(const StatusRecord& last, WallTime at);
// A service reported for the first time, or with a new process (`restarted`).
Event ServiceUpEvent(const HealthRecord& health, bool restarted, WallTime at);
// A service's error count grew.
Event ServiceErrorEvent(const HealthRecord& health, WallTime at);
// A service's ServiceHealth lost its writer.
Event ServiceGoneEvent(const HealthRecord& last, WallTime at);
// A service's ingest stalled (`stalled`: its report's ingest_turn_age_s passed
// kIngestStalledAfter_s), or turns again.
Event ServiceIngestEvent(const HealthRecord& health, bool stalled, WallTime at);
// A service refused more samples of aircraft it did not admit.
Event ServiceRefusedEvent(const HealthRecord& health, WallTime at);
// A service's health went stale, `health_age_s` after the last one arrived.
Event ServiceStaleEvent(const HealthRecord& last, double health_age_s, WallTime at);
// A stale service's health arrives again, `silent_s` after the one before.
Event ServiceFreshEvent(const HealthRecord& health, double silent_s, WallTime at);

// The alarm in words: "ALARM raised at 6012 s under B4 (surprise 23.1 bits)",
// "RECOGNISED as B747 (confidence 0.87) at 6800 s", ...
std::string AlarmWords(const AlarmRecord& alarm);
// "refused 120 new-aircraft samples, last aircraft 40001".
std::string RefusedWords(const HealthRecord& health);
// "B747 0.21 bits (recognised), B13 2.4, B5 3.1": the first `models` of the ranking.
std::string RankingWords(const HypothesesRecord& hypotheses, std::size_t models);

}  // namespace augur::console
