/* augur_c_publisher.c: the smallest third-party publisher of Augur telemetry, in C11.
 *
 * Copy this file to feed the Augur service from your own system. It uses nothing of
 * Augur but the wire: the C types idlc generates from idl/augur.idl ("augur.h") and the
 * shared QoS (augur/wire_qos.h), both in the CMake target augur::wire, and the C API of
 * Cyclone DDS. It publishes a synthetic steady cruise of the thesis's aircraft B4, one
 * sample every 1/RATE_HZ s of wall time; replace read_sensors() with your measurements.
 *
 *   augur-c-publisher [-d DOMAIN] [-p PARTITION] [-a AIRCRAFT_ID] [-n SAMPLES] [-r RATE_HZ]
 *
 * DOMAIN: -d, else $AUGUR_DOMAIN (the service's variable), else Cyclone's default domain.
 * The network is Cyclone's usual configuration, $CYCLONEDDS_URI (on one machine:
 * file://.../deploy/cyclonedds-loopback.xml). Defaults: aircraft 1, 600 samples, 1 Hz.
 * Exit codes: 0 done or stopped by SIGINT / SIGTERM, 1 DDS failed or no reader came
 * within 30 s, 2 bad arguments. */
#define _POSIX_C_SOURCE 200809L /* getopt, sigaction, clock_gettime, nanosleep */

#include <dds/dds.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "augur.h"          /* augur_wire_Telemetry and its descriptor, augur_wire_Telemetry_desc */
#include "augur/wire_qos.h" /* augur_wire_telemetry_qos(), AUGUR_WIRE_TELEMETRY_TOPIC */

/* Set by SIGINT / SIGTERM. The handler may run on any thread (Cyclone has its own), so
 * the wait for a reader and the pacing look at it at least every 100 ms; a wait for
 * acknowledgements (instant while the service keeps up) is not cut short. */
static volatile sig_atomic_t stop = 0;
static void on_signal(int signal_number) {
  (void)signal_number;
  stop = 1;
}

/* The monotonic clock in seconds: for pacing only, never for the sample time. */
static double monotonic_s(void) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}

/* Sleeps until monotonic_s() reaches due_s, or stop is set. */
static void sleep_until(double due_s) {
  for (double left_s = due_s - monotonic_s(); left_s > 0 && !stop; left_s = due_s - monotonic_s()) {
    const double slice_s = left_s < 0.1 ? left_s : 0.1;
    const struct timespec nap = {0, (long)(slice_s * 1e9)};
    nanosleep(&nap, NULL); /* EINTR is fine: the loop looks again */
  }
}

/* One measurement of every channel. Here: B4 trimmed in level cruise at 20000 ft and
 * 500 ft/s, the first row of `augur-plant simulate --tmx 0 --cint 1` (t = 0 s, the
 * plant's trim), held constant. The units are in the field names; Augur converts none.
 * The channels are spelt out here on purpose, as a stranger's code would: Augur's own
 * C++ takes them from its one list (base/include/augur/telemetry_channels.h), which a C
 * publisher neither needs nor sees. */
static void read_sensors(augur_wire_Telemetry* sample) {
  sample->pde = 0.0; /* the listing's perturbation levels: 0 = this publisher does not know them */
  sample->ptr = 0.0;
  sample->elevator_rad = 0.027886;
  sample->elevator_trim_rad = 0.027886;
  sample->thrust_lbf = 33005.49996974168;
  sample->thrust_trim_lbf = 33005.5;
  sample->lift_lbf = 500002.54737365636;
  sample->drag_lbf = 33005.57558117439;
  sample->airspeed_ft_s = 500.1375;
  sample->flight_path_rad = 0.0;
  sample->pitch_rad = -5.5e-05;
  sample->pitch_rate_rad_s = 0.0;
  sample->alpha_rad = -5.5e-05;
  sample->altitude_ft = 20000.0;
  sample->range_ft = sample->airspeed_ft_s * sample->time_s; /* level flight: the distance grows */
}

/* A whole decimal integer in [low, high], or 0 (false). */
static int parse_long(const char* text, long low, long high, long* value) {
  char* end = NULL;
  *value = strtol(text, &end, 10);
  return *text != '\0' && *end == '\0' && *value >= low && *value <= high;
}

static int usage(void) {
  fprintf(stderr,
          "usage: augur-c-publisher [-d DOMAIN 0..232] [-p PARTITION] [-a AIRCRAFT_ID int32]"
          " [-n SAMPLES] [-r RATE_HZ 1..1000]\n");
  return 2;
}

/* The participant, deleted on every way out: deleting it deletes all it holds. */
static dds_entity_t participant = 0;

static int fail(const char* call, dds_return_t rc) {
  fprintf(stderr, "augur-c-publisher: %s: %s\n", call, dds_strretcode(rc));
  if (participant > 0) dds_delete(participant);
  return 1;
}

int main(int argc, char** argv) {
  long domain = -1, aircraft = 1, samples = 600, value = 0;
  double rate_hz = 1.0;
  const char* partition = NULL; /* NULL: the default partition */
  const char* from_env = getenv("AUGUR_DOMAIN");
  if (from_env != NULL && !parse_long(from_env, 0, 232, &domain)) {
    fprintf(stderr, "augur-c-publisher: AUGUR_DOMAIN must be 0..232, not %s\n", from_env);
    return 2;
  }
  for (int option; (option = getopt(argc, argv, "d:p:a:n:r:")) != -1;) {
    int ok = 1;
    if (option == 'd')
      ok = parse_long(optarg, 0, 232, &domain);
    else if (option == 'p')
      partition = optarg;
    else if (option == 'a')
      ok = parse_long(optarg, -2147483647L - 1, 2147483647L, &aircraft);
    else if (option == 'n')
      ok = parse_long(optarg, 1, 1000000000L, &samples);
    else if (option == 'r') {
      ok = parse_long(optarg, 1, 1000, &value);
      rate_hz = (double)value;
    } else
      ok = 0;
    if (!ok) return usage();
  }
  if (optind < argc) return usage(); /* no positional arguments */
  /* SIGINT / SIGTERM end the cruise; the last samples are still delivered (step 7). */
  struct sigaction action = {0};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, NULL);
  sigaction(SIGTERM, &action, NULL);

  /* 1. A participant on the domain. Deleting it at the end deletes everything in it. */
  participant = dds_create_participant(domain < 0 ? DDS_DOMAIN_DEFAULT : (dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  /* 2. The topic and 4. the writer take the shared Telemetry QoS unchanged (RELIABLE,
   * KEEP_LAST 64, deadline 10 s, liveliness 5 s): the service never matches a writer that
   * offers less, and nothing in the data would say why. */
  dds_qos_t* qos = augur_wire_telemetry_qos();
  const dds_entity_t topic =
      dds_create_topic(participant, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, qos, NULL);
  if (topic < 0) {
    dds_delete_qos(qos);
    return fail("dds_create_topic", topic);
  }
  /* 3. A publisher in the partition, if one is given (the service's --partitions). */
  dds_qos_t* publisher_qos = dds_create_qos();
  if (partition != NULL) dds_qset_partition1(publisher_qos, partition);
  const dds_entity_t publisher = dds_create_publisher(participant, publisher_qos, NULL);
  dds_delete_qos(publisher_qos);
  if (publisher < 0) {
    dds_delete_qos(qos);
    return fail("dds_create_publisher", publisher);
  }
  const dds_entity_t writer = dds_create_writer(publisher, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("dds_create_writer", writer);

  /* 5. Wait for a reader (the service) to match: a VOLATILE sample written before that
   * is lost to it. dds_get_publication_matched_status() also resets the trigger. */
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, writer, 0);
  const double give_up_s = monotonic_s() + 30;
  while (!stop) {
    dds_publication_matched_status_t matched = {0};
    dds_get_publication_matched_status(writer, &matched);
    if (matched.current_count > 0) break;
    if (monotonic_s() > give_up_s) {
      fprintf(stderr, "augur-c-publisher: no Telemetry reader matched within 30 s\n");
      dds_delete(participant);
      return 1;
    }
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100)); /* woken by a match, or 100 ms */
  }

  /* 6. The cruise: sample k is due k / RATE_HZ after the first (a late one is caught up,
   * never accumulated) and stamped with its own sample time, increasing, at least one
   * per 10 s per aircraft (the deadline). A real publisher stamps the time of its
   * measurement in seconds on its own clock. */
  const double start_s = monotonic_s();
  long published = 0;
  for (long k = 0; k < samples && !stop; ++k) {
    sleep_until(start_s + (double)k / rate_hz);
    if (stop) break;
    augur_wire_Telemetry sample = {0};
    sample.aircraft_id = (int32_t)aircraft; /* the key: one instance per aircraft */
    sample.time_s = (double)k / rate_hz;
    read_sensors(&sample);
    /* KEEP_LAST 64 never blocks: a 65th unacknowledged sample would push out the oldest.
     * Every 60 samples, wait for the readers to have them (instant at modest rates). */
    if (k > 0 && k % (AUGUR_WIRE_TELEMETRY_DEPTH - 4) == 0) {
      const dds_return_t rc = dds_wait_for_acks(writer, DDS_SECS(30));
      if (rc < 0) return fail("dds_wait_for_acks", rc);
    }
    const dds_return_t rc = dds_write(writer, &sample);
    if (rc < 0) return fail("dds_write", rc);
    ++published;
  }
  /* 7. Linger until the readers acknowledged the last samples, then let go. */
  const dds_return_t acked = dds_wait_for_acks(writer, DDS_SECS(5));
  if (stop) printf("augur-c-publisher: stopped by a signal\n");
  printf("augur-c-publisher: published %ld samples of aircraft %ld, time_s 0..%g\n", published, aircraft,
         published > 0 ? (double)(published - 1) / rate_hz : 0.0);
  dds_delete(participant);
  return acked < 0 ? fail("dds_wait_for_acks", acked) : 0;
}
