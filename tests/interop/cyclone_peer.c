/* Cyclone DDS 0.10 peer for the interoperability tests. Usage: atm_cyclone_peer [--advice |
 * --gateway] DOMAIN [TIMEOUT_S]. Default mode: reads a Fast DDS track and flight plan, publishes a
 * track of its own; prints one line per received sample ("track ..." / "plan ..."), keeps
 * publishing its own track "CYCLONE1" every 20 ms, and exits 0 one second after it has both.
 * --advice: reads atm/conflicts and atm/advisories as a display would; prints "ready" once both
 * have a writer, then one line per sample ("conflict ID STATE" / "advisory ID STATE REASON", STATE
 * an IDL ConflictState name, or DISPOSED / NO_WRITERS for an instance state change without data,
 * REASON an IDL Unverified name or "-") and one per atm/health sample ("health INSTANCE
 * PROCESSED_THROUGH_NS CONFLICTS CONFLICTS_UNVERIFIED"), and exits 0 once conflicts and advisories
 * have lost their writers. --gateway: reads atm/tracks as the advisor does; prints "ready" once it
 * has a writer, then one line per sample ("track ID TIME_NS LAT LON ALT_M SOURCE CALLSIGN",
 * CALLSIGN
 * "-" when empty), and exits 0 once the writer is gone. Every mode exits 1 on timeout or error. QoS
 * as in the ICD, set explicitly (Cyclone's defaults differ from Fast DDS's). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atm.h"
#include "dds/dds.h"

#define MAX_SAMPLES 16

static dds_qos_t* icd_qos(int reliable, int transient_local) {
  dds_qos_t* qos = dds_create_qos();
  if (reliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(qos,
                      transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_resource_limits(qos, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, 1);
  return qos;
}

static const char* source_name(atm_TrackSource s) {
  switch (s) {
    case atm_SOURCE_SIMULATED:
      return "SOURCE_SIMULATED";
    case atm_SOURCE_ADSB:
      return "SOURCE_ADSB";
    case atm_SOURCE_RADAR:
      return "SOURCE_RADAR";
    case atm_SOURCE_FUSED:
      return "SOURCE_FUSED";
  }
  return "UNKNOWN";
}

/* Default mode: tracks and flight plans both ways. */
static int run_tracks(dds_entity_t participant, int timeout_s) {
  const dds_entity_t track_topic =
      dds_create_topic(participant, &atm_Track_desc, "atm/tracks", NULL, NULL);
  const dds_entity_t plan_topic =
      dds_create_topic(participant, &atm_FlightPlan_desc, "atm/flight_plans", NULL, NULL);
  dds_qos_t* track_qos = icd_qos(0, 0);
  dds_qos_t* plan_qos = icd_qos(1, 1);
  const dds_entity_t track_reader = dds_create_reader(participant, track_topic, track_qos, NULL);
  const dds_entity_t plan_reader = dds_create_reader(participant, plan_topic, plan_qos, NULL);
  const dds_entity_t track_writer = dds_create_writer(participant, track_topic, track_qos, NULL);
  dds_delete_qos(track_qos);
  dds_delete_qos(plan_qos);
  if (track_topic < 0 || plan_topic < 0 || track_reader < 0 || plan_reader < 0 ||
      track_writer < 0) {
    fprintf(stderr, "atm_cyclone_peer: cannot create topics, readers or writers\n");
    return 1;
  }

  atm_Track own;
  memset(&own, 0, sizeof own);
  strcpy(own.track_id, "CYCLONE1");
  strcpy(own.callsign, "CYC123");
  strcpy(own.aircraft_type, "B77W");
  own.icao24 = 0x780ABCu;
  own.time_ns = INT64_C(1527840000987654321);
  own.lat_deg = 31.25;
  own.lon_deg = 121.5;
  own.alt_m = 10668.0;
  own.alt_quantum_m = 30.48;
  own.gs_mps = 250.0;
  own.track_deg = 270.0;
  own.vs_mps = 1.5;
  own.source = atm_SOURCE_ADSB;

  void* tracks[MAX_SAMPLES] = {NULL};
  void* plans[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  int have_track = 0;
  int have_plan = 0;
  const dds_time_t start = dds_time();
  dds_time_t both_at = 0;
  int rc = 1;
  for (;;) {
    const dds_time_t now = dds_time();
    if (both_at != 0 && now - both_at > DDS_SECS(1)) {
      rc = 0;
      break;
    }
    if (now - start > DDS_SECS(timeout_s)) {
      fprintf(stderr, "atm_cyclone_peer: timeout (track %s, flight plan %s)\n",
              have_track ? "received" : "missing", have_plan ? "received" : "missing");
      break;
    }
    own.time_ns += 20000000;
    dds_write(track_writer, &own);

    int n = dds_take(track_reader, tracks, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (int i = 0; i < n; ++i) {
      const atm_Track* t = (const atm_Track*)tracks[i];
      if (infos[i].valid_data && !have_track && strcmp(t->track_id, "FASTDDS1") == 0) {
        printf("track %s %s %s %u %lld %.6f %.6f %.3f %.3f %s\n", t->track_id, t->callsign,
               t->aircraft_type, t->icao24, (long long)t->time_ns, t->lat_deg, t->lon_deg, t->alt_m,
               t->vs_mps, source_name(t->source));
        fflush(stdout);
        have_track = 1;
      }
    }
    if (n > 0) {
      dds_return_loan(track_reader, tracks, n);
    }
    n = dds_take(plan_reader, plans, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (int i = 0; i < n; ++i) {
      const atm_FlightPlan* p = (const atm_FlightPlan*)plans[i];
      if (infos[i].valid_data && !have_plan && strcmp(p->callsign, "FDS001") == 0) {
        printf("plan %s %s %u %s %.6f %u %.1f %lld\n", p->callsign, p->aircraft_type,
               p->route._length, p->route._length > 1 ? p->route._buffer[1].name : "-",
               p->route._length > 1 ? p->route._buffer[1].lat_deg : 0.0, p->active_waypoint,
               p->cleared_alt_m, (long long)p->time_ns);
        fflush(stdout);
        have_plan = 1;
      }
    }
    if (n > 0) {
      dds_return_loan(plan_reader, plans, n);
    }
    if (have_track && have_plan && both_at == 0) {
      both_at = now;
    }
    dds_sleepfor(DDS_MSECS(20));
  }
  return rc;
}

static const char* conflict_state_name(atm_ConflictState s) {
  switch (s) {
    case atm_CONFLICT_PREDICTED:
      return "CONFLICT_PREDICTED";
    case atm_CONFLICT_RESOLVING:
      return "CONFLICT_RESOLVING";
    case atm_CONFLICT_ENDED:
      return "CONFLICT_ENDED";
  }
  return "UNKNOWN";
}

static const char* unverified_name(atm_Unverified u) {
  switch (u) {
    case atm_UNVERIFIED_NONE:
      return "UNVERIFIED_NONE";
    case atm_UNVERIFIED_SEARCHING:
      return "UNVERIFIED_SEARCHING";
    case atm_UNVERIFIED_TOO_LATE:
      return "UNVERIFIED_TOO_LATE";
    case atm_UNVERIFIED_NO_SEPARATION:
      return "UNVERIFIED_NO_SEPARATION";
    case atm_UNVERIFIED_INSTRUCTED:
      return "UNVERIFIED_INSTRUCTED";
    case atm_UNVERIFIED_NO_INTENT:
      return "UNVERIFIED_NO_INTENT";
  }
  return "UNKNOWN";
}

#define NO_FIELD ((size_t)-1)

/* Takes all that `reader` holds and prints one line per sample, "KIND ID STATE", and " REASON"
 * (an IDL Unverified name, "-" without data) when `unverified_at` is a field. Conflict and
 * Advisory share the fields printed: `id_at`, `state_at` and `unverified_at` are their offsets in
 * the sample. */
static void print_advice(dds_entity_t reader, const char* kind, size_t id_at, size_t state_at,
                         size_t unverified_at) {
  void* samples[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  int n;
  do {
    n = dds_take(reader, samples, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (int i = 0; i < n; ++i) {
      const char* sample = (const char*)samples[i];
      const char* state = "NO_WRITERS";
      const char* reason = "-";
      if (infos[i].valid_data) {
        state = conflict_state_name(*(const atm_ConflictState*)(sample + state_at));
        if (unverified_at != NO_FIELD) {
          reason = unverified_name(*(const atm_Unverified*)(sample + unverified_at));
        }
      } else if (infos[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
        state = "DISPOSED";
      }
      if (unverified_at == NO_FIELD) {
        printf("%s %s %s\n", kind, sample + id_at, state);
      } else {
        printf("%s %s %s %s\n", kind, sample + id_at, state, reason);
      }
    }
    if (n > 0) {
      dds_return_loan(reader, samples, n);
    }
  } while (n == MAX_SAMPLES);
  fflush(stdout);
}

/* Takes all atm/health samples and prints "health INSTANCE PROCESSED_THROUGH_NS CONFLICTS
 * CONFLICTS_UNVERIFIED" for each. */
static void print_health(dds_entity_t reader) {
  void* samples[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  int n;
  do {
    n = dds_take(reader, samples, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (int i = 0; i < n; ++i) {
      const atm_ServiceHealth* h = (const atm_ServiceHealth*)samples[i];
      if (infos[i].valid_data) {
        printf("health %s %lld %u %u\n", h->instance, (long long)h->processed_through_ns,
               h->conflicts, h->conflicts_unverified);
      }
    }
    if (n > 0) {
      dds_return_loan(reader, samples, n);
    }
  } while (n == MAX_SAMPLES);
  fflush(stdout);
}

static uint32_t matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  return dds_get_subscription_matched_status(reader, &status) == DDS_RETCODE_OK
             ? status.current_count
             : 0;
}

/* --advice: atm/conflicts and atm/advisories from their writers' start to their end. */
static int run_advice(dds_entity_t participant, int timeout_s) {
  const dds_entity_t conflict_topic =
      dds_create_topic(participant, &atm_Conflict_desc, "atm/conflicts", NULL, NULL);
  const dds_entity_t advisory_topic =
      dds_create_topic(participant, &atm_Advisory_desc, "atm/advisories", NULL, NULL);
  dds_qos_t* qos = icd_qos(1, 1);
  const dds_entity_t conflict_reader = dds_create_reader(participant, conflict_topic, qos, NULL);
  const dds_entity_t advisory_reader = dds_create_reader(participant, advisory_topic, qos, NULL);
  dds_delete_qos(qos);
  const dds_entity_t health_topic =
      dds_create_topic(participant, &atm_ServiceHealth_desc, "atm/health", NULL, NULL);
  dds_qos_t* health_qos = icd_qos(0, 0);
  const dds_entity_t health_reader = dds_create_reader(participant, health_topic, health_qos, NULL);
  dds_delete_qos(health_qos);
  if (conflict_topic < 0 || advisory_topic < 0 || conflict_reader < 0 || advisory_reader < 0 ||
      health_topic < 0 || health_reader < 0) {
    fprintf(stderr, "atm_cyclone_peer: cannot create topics or readers\n");
    return 1;
  }

  const dds_time_t start = dds_time();
  int ready = 0;
  for (;;) {
    if (dds_time() - start > DDS_SECS(timeout_s)) {
      fprintf(stderr, "atm_cyclone_peer: timeout (%s)\n",
              ready ? "the writers did not go away" : "no writers");
      return 1;
    }
    /* Counted before the take, so that everything received before the writers left is printed. */
    const uint32_t conflict_writers = matched_writers(conflict_reader);
    const uint32_t advisory_writers = matched_writers(advisory_reader);
    print_advice(conflict_reader, "conflict", offsetof(atm_Conflict, conflict_id),
                 offsetof(atm_Conflict, state), NO_FIELD);
    print_advice(advisory_reader, "advisory", offsetof(atm_Advisory, conflict_id),
                 offsetof(atm_Advisory, state), offsetof(atm_Advisory, unverified));
    print_health(health_reader);
    if (!ready && conflict_writers > 0 && advisory_writers > 0) {
      printf("ready\n");
      fflush(stdout);
      ready = 1;
    } else if (ready && conflict_writers == 0 && advisory_writers == 0) {
      return 0;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
}

/* --gateway: atm/tracks from its writer's start to its end. */
static int run_gateway(dds_entity_t participant, int timeout_s) {
  const dds_entity_t topic =
      dds_create_topic(participant, &atm_Track_desc, "atm/tracks", NULL, NULL);
  dds_qos_t* qos = icd_qos(0, 0);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (topic < 0 || reader < 0) {
    fprintf(stderr, "atm_cyclone_peer: cannot create the track reader\n");
    return 1;
  }
  const dds_time_t start = dds_time();
  int ready = 0;
  for (;;) {
    if (dds_time() - start > DDS_SECS(timeout_s)) {
      fprintf(stderr, "atm_cyclone_peer: timeout (%s)\n",
              ready ? "the writer did not go away" : "no writer");
      return 1;
    }
    const uint32_t writers = matched_writers(reader);
    void* samples[MAX_SAMPLES] = {NULL};
    dds_sample_info_t infos[MAX_SAMPLES];
    int n;
    do {
      n = dds_take(reader, samples, infos, MAX_SAMPLES, MAX_SAMPLES);
      for (int i = 0; i < n; ++i) {
        const atm_Track* t = (const atm_Track*)samples[i];
        if (!infos[i].valid_data) continue;
        printf("track %s %lld %.7f %.7f %.4f %s %s\n", t->track_id, (long long)t->time_ns,
               t->lat_deg, t->lon_deg, t->alt_m, source_name(t->source),
               t->callsign[0] != '\0' ? t->callsign : "-");
      }
      if (n > 0) {
        dds_return_loan(reader, samples, n);
      }
    } while (n == MAX_SAMPLES);
    fflush(stdout);
    if (!ready && writers > 0) {
      printf("ready\n");
      fflush(stdout);
      ready = 1;
    } else if (ready && writers == 0) {
      return 0;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
}

int main(int argc, char** argv) {
  const int advice = argc > 1 && strcmp(argv[1], "--advice") == 0;
  const int gateway = argc > 1 && strcmp(argv[1], "--gateway") == 0;
  const int mode = advice || gateway;
  if (argc < 2 + mode) {
    fprintf(stderr, "usage: atm_cyclone_peer [--advice | --gateway] DOMAIN [TIMEOUT_S]\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)strtoul(argv[1 + mode], NULL, 10);
  const int timeout_s = argc > 2 + mode ? atoi(argv[2 + mode]) : 15;

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "atm_cyclone_peer: dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const int rc = advice    ? run_advice(participant, timeout_s)
                 : gateway ? run_gateway(participant, timeout_s)
                           : run_tracks(participant, timeout_s);
  dds_delete(participant);
  return rc;
}
