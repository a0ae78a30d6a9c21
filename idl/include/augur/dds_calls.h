// Cyclone DDS's C API calls the Augur way, for every Augur program that speaks DDS: a
// failed call becomes a Status that says what was being done, and a QoS object is
// freed with its scope.
//
// Thread safety: plain functions and a scope guard.
#pragma once

#include <dds/dds.h>

#include <string>

#include "augur/status.h"

namespace augur {

// A Cyclone return code as a Status naming what failed, e.g. "taking Telemetry: Timeout".
inline Status DdsError(const std::string& what, dds_return_t code) {
  return Status::Internal(what + ": " + dds_strretcode(code));
}

// A created entity, or (a negative handle) the error of creating it.
inline Result<dds_entity_t> DdsEntity(dds_entity_t entity, const std::string& what) {
  if (entity < 0) return DdsError(what, entity);
  return entity;
}

// A QoS (dds_create_qos, or one of augur/wire_qos.h), deleted when it goes out of scope.
struct DdsQos {
  dds_qos_t* qos;
  explicit DdsQos(dds_qos_t* q) : qos(q) {}
  ~DdsQos() { dds_delete_qos(qos); }
  DdsQos(const DdsQos&) = delete;
  DdsQos& operator=(const DdsQos&) = delete;
};

}  // namespace augur
