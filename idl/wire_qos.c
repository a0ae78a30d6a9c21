/* The QoS of Augur's DDS topics (augur/wire_qos.h, DESIGN §6). */
#include "augur/wire_qos.h"

/* A dead feed is seen: a missed deadline when samples stop, lost liveliness when the
 * publisher's process stops; neither disposes the aircraft. */
dds_qos_t* augur_wire_telemetry_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, AUGUR_WIRE_MAX_BLOCKING);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, AUGUR_WIRE_TELEMETRY_DEPTH);
  dds_qset_deadline(qos, AUGUR_WIRE_TELEMETRY_DEADLINE);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, AUGUR_WIRE_TELEMETRY_LEASE);
  dds_qset_writer_data_lifecycle(qos, false);
  return qos;
}

/* The current state of every instance, kept by its writer for readers that join late.
 * Cyclone keeps the TRANSIENT_LOCAL history at the durability service's depth, so it
 * is set to 1 as well. */
static dds_qos_t* current_state_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, AUGUR_WIRE_MAX_BLOCKING);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED);
  dds_qset_writer_data_lifecycle(qos, false);
  return qos;
}

dds_qos_t* augur_wire_alarm_qos(void) { return current_state_qos(); }
dds_qos_t* augur_wire_hypotheses_qos(void) { return current_state_qos(); }
dds_qos_t* augur_wire_monitor_status_qos(void) { return current_state_qos(); }
dds_qos_t* augur_wire_service_health_qos(void) { return current_state_qos(); }
