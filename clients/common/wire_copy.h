// The wire's generated C structs (idl/augur.idl, "augur.h") copied into the console's
// plain records (records.h). The one place that knows both: the rest of the console
// never includes "augur.h".
//
// A sample whose enumerator the console does not know (a newer service) is refused
// with a Status naming the field, never shown with a guessed meaning. Bounded strings
// are read up to their bound, whether or not the writer terminated them.
//
// Thread safety: pure functions.
#pragma once

#include "augur.h"
#include "augur/status.h"
#include "records.h"

namespace augur::console {

Result<StatusRecord> Copy(const augur_wire_MonitorStatus& wire);
Result<AlarmRecord> Copy(const augur_wire_Alarm& wire);
Result<HypothesesRecord> Copy(const augur_wire_Hypotheses& wire);
HealthRecord Copy(const augur_wire_ServiceHealth& wire);
TelemetryRecord Copy(const augur_wire_Telemetry& wire);

}  // namespace augur::console
