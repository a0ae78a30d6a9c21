/* The names and the QoS of Augur's DDS topics (DESIGN §6), in one place so the service,
 * the publishers, the consoles and the plain-C example ask for the same: a reader whose
 * requested QoS the writer does not offer (reliability, durability, deadline,
 * liveliness) never matches it, and nothing in the data says why.
 *
 * Each function returns a new QoS for the topic and for its readers and writers alike
 * (Cyclone takes from it the policies that apply to each entity); the caller frees it
 * with dds_delete_qos(). The types are in the generated "augur.h" (idl/augur.idl).
 *
 *   Telemetry      RELIABLE, VOLATILE, KEEP_LAST AUGUR_WIRE_TELEMETRY_DEPTH per aircraft,
 *                  deadline AUGUR_WIRE_TELEMETRY_DEADLINE, AUTOMATIC liveliness with lease
 *                  AUGUR_WIRE_TELEMETRY_LEASE, writer autodispose off
 *   Alarm, Hypotheses, MonitorStatus, ServiceHealth
 *                  RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per instance (also the history
 *                  kept for late joiners), writer autodispose off
 *
 * Writer autodispose is off everywhere: a writer that goes away (a feed that dies, a
 * service that restarts) says nothing about the aircraft; its readers see the instance
 * lose its writer (NOT_ALIVE_NO_WRITERS) rather than a disposal.
 *
 * Thread safety: reentrant; each call returns a QoS of its own. */
#ifndef AUGUR_WIRE_QOS_H
#define AUGUR_WIRE_QOS_H

#include <dds/dds.h>

#ifdef __cplusplus
extern "C" {
#endif

#define AUGUR_WIRE_TELEMETRY_TOPIC "Telemetry"
#define AUGUR_WIRE_ALARM_TOPIC "Alarm"
#define AUGUR_WIRE_HYPOTHESES_TOPIC "Hypotheses"
#define AUGUR_WIRE_MONITOR_STATUS_TOPIC "MonitorStatus"
#define AUGUR_WIRE_SERVICE_HEALTH_TOPIC "ServiceHealth"

/* Telemetry samples kept per aircraft, by a writer for readers that have not
 * acknowledged them and by a reader until they are taken: a minute at 1 Hz, a second of
 * a replay at 64x. */
#define AUGUR_WIRE_TELEMETRY_DEPTH 64
/* The longest a writer may go between two samples of one aircraft, in wall time. The
 * slowest feed, the plant publishing at the thesis's 6 s in real time, stays inside
 * it; an accelerated replay is faster, never slower. A reader's requested deadline must
 * be at least its writers' offered one, so both use this value. */
#define AUGUR_WIRE_TELEMETRY_DEADLINE DDS_SECS(10)
/* A publisher whose process hangs or dies is declared not alive after this. */
#define AUGUR_WIRE_TELEMETRY_LEASE DDS_SECS(5)
/* How long a RELIABLE write may wait for room in the writer's history. */
#define AUGUR_WIRE_MAX_BLOCKING DDS_MSECS(100)
/* The sample times augur-service takes: |time_s| at most AUGUR_WIRE_MAX_TIME_S (317
 * years: any flight clock, or Unix time), and each sample of an aircraft at most its
 * max_time_jump_s (by default AUGUR_WIRE_DEFAULT_MAX_TIME_JUMP_S) after the one before.
 * Others are refused and counted (REJECT_TIME_RANGE, REJECT_TIME_JUMP). */
#define AUGUR_WIRE_MAX_TIME_S 1e10
#define AUGUR_WIRE_DEFAULT_MAX_TIME_JUMP_S 3600.0
/* A service whose ingest thread has completed no turn for this long (ServiceHealth
 * ingest_turn_age_s) is stuck and monitors nothing: it stops telling systemd's watchdog
 * it is alive, and consoles show it stalled. A turn takes milliseconds, a library
 * reload or a consultation a fraction of a second. In seconds. */
#define AUGUR_WIRE_INGEST_STALLED_S 5.0

dds_qos_t* augur_wire_telemetry_qos(void);
dds_qos_t* augur_wire_alarm_qos(void);
dds_qos_t* augur_wire_hypotheses_qos(void);
dds_qos_t* augur_wire_monitor_status_qos(void);
dds_qos_t* augur_wire_service_health_qos(void);

#ifdef __cplusplus
}
#endif

#endif /* AUGUR_WIRE_QOS_H */
