/* A FootstepPlan reader written with Cyclone DDS (another vendor), its types compiled by
 * Cyclone's idlc from Footfall's IDL. Prints one digest line per sample, in the format of
 * footfall::test::PlanDigest, so the test can compare contents with what Footfall sent.
 *
 * usage: cyclone_plan_reader DOMAIN TOPIC COUNT TIMEOUT_S */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "footfall/msg/FootstepPlan.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: %s DOMAIN TOPIC COUNT TIMEOUT_S\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int count = atoi(argv[3]);
  const double timeout_s = atof(argv[4]);
  dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  dds_entity_t topic = dds_create_topic(participant, &footfall_msg_dds__FootstepPlan__desc, argv[2], NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic: %s\n", dds_strretcode(-topic));
    return 1;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "dds_create_reader: %s\n", dds_strretcode(-reader));
    return 1;
  }
  printf("READY\n");
  fflush(stdout);
  void* samples[1];
  samples[0] = footfall_msg_dds__FootstepPlan___alloc();
  dds_sample_info_t infos[1];
  int got = 0;
  const dds_time_t end = dds_time() + (dds_time_t)(timeout_s * 1e9);
  while (got < count && dds_time() < end) {
    const dds_return_t rc = dds_take(reader, samples, infos, 1, 1);
    if (rc <= 0 || !infos[0].valid_data) {
      dds_sleepfor(DDS_MSECS(2));
      continue;
    }
    const footfall_msg_dds__FootstepPlan_* p = (const footfall_msg_dds__FootstepPlan_*)samples[0];
    printf("PLAN %d/%u/%s/%u/%u/%d/%s/%d/%f/%u", p->header.stamp.sec, p->header.stamp.nanosec, p->header.frame_id,
           p->request_seq, p->revision, p->unsolicited ? 1 : 0, p->reason, p->map_stamp.sec, p->planning_time_us,
           p->samples);
    for (uint32_t k = 0; k < p->steps._length; ++k) {
      const struct footfall_msg_dds__Footstep_* s = &p->steps._buffer[k];
      printf("|%u,%.9g,%.9g,%.9g,%.9g,%.9g,%d", s->side, s->pose.position.x, s->pose.position.y, s->pose.position.z,
             s->safety_score, s->swing_height, s->region_id);
    }
    printf("\n");
    fflush(stdout);
    ++got;
  }
  footfall_msg_dds__FootstepPlan__free(samples[0], DDS_FREE_ALL);
  dds_delete(participant);
  return got >= count ? 0 : 1;
}
