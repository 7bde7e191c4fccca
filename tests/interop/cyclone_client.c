/* A Momentum client written against Eclipse Cyclone DDS (C) from the IDL files alone: it submits
 * the paper's reach_single task to momentumd (a Fast DDS participant) and receives its PlanResult
 * and its ROS 2 JointTrajectory. Proof that any conforming DDS implementation can use the daemon.
 * usage: cyclone_client DOMAIN TIMEOUT_S   (transport settings from CYCLONEDDS_URI) */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "momentum_msgs.h"
#include "trajectory_msgs.h"

static dds_time_t now(void) { return dds_time(); }

/* partition: NULL for the default one. Plan results come in the client's own partition,
 * "momentum_client_" + its client id (transport::clientPartition). */
static dds_entity_t reliable_qos_reader(dds_entity_t participant, dds_entity_t topic, const char* partition) {
  if (partition != NULL) {
    dds_qos_t* sqos = dds_create_qos();
    dds_qset_partition1(sqos, partition);
    participant = dds_create_subscriber(participant, sqos, NULL);
    dds_delete_qos(sqos);
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 64);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  return reader;
}

static void fill_request(momentum_msgs_msg_dds__PlanRequest_* r) {
  static momentum_msgs_msg_dds__EndEffectorGoal_ goal;
  memset(r, 0, sizeof(*r));
  r->request_id = "cyclone-1";
  r->client_id = "cyclone-client";
  r->target_daemon_id = "";
  r->model_hash = ""; /* any model */
  momentum_msgs_msg_dds__TaskSpec_* t = &r->task;
  t->name = "reach_single";
  t->intervals = 40;
  t->dt = 0.1;
  memset(&goal, 0, sizeof(goal));
  goal.name = "right";
  goal.position.x = 0.3;
  goal.position.y = 1.0;
  goal.position.z = 1.0;
  goal.position_weight.x = goal.position_weight.y = goal.position_weight.z = 100.0;
  goal.orientation.w = 1.0;
  t->end_effectors._buffer = &goal;
  t->end_effectors._length = t->end_effectors._maximum = 1;
  t->momentum_rate_linear_weight.x = t->momentum_rate_linear_weight.y = t->momentum_rate_linear_weight.z = 0.01;
  t->momentum_rate_angular_weight.x = t->momentum_rate_angular_weight.y = t->momentum_rate_angular_weight.z = 0.1;
  t->com_over_contact_weight = 0.001;
  static double qdd_weight = 1.0;
  t->joint_acceleration_weight._buffer = &qdd_weight;
  t->joint_acceleration_weight._length = t->joint_acceleration_weight._maximum = 1;
  t->friction_coefficient = 0.8;
  t->terminal_weight = 10.0;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: cyclone_client DOMAIN TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double timeout = atof(argv[2]);
  dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_client: no participant: %s\n", dds_strretcode(-participant));
    return 2;
  }
  dds_entity_t request_topic =
      dds_create_topic(participant, &momentum_msgs_msg_dds__PlanRequest__desc, "rt/momentum/plan_request", NULL, NULL);
  dds_entity_t result_topic =
      dds_create_topic(participant, &momentum_msgs_msg_dds__PlanResult__desc, "rt/momentum/plan_result", NULL, NULL);
  dds_entity_t trajectory_topic = dds_create_topic(participant, &trajectory_msgs_msg_dds__JointTrajectory__desc,
                                                   "rt/momentum/joint_trajectory", NULL, NULL);
  dds_entity_t result_reader = reliable_qos_reader(participant, result_topic, "momentum_client_cyclone-client");
  dds_entity_t trajectory_reader = reliable_qos_reader(participant, trajectory_topic, NULL);
  dds_qos_t* wqos = dds_create_qos();
  dds_qset_reliability(wqos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(wqos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(wqos, DDS_HISTORY_KEEP_LAST, 16);
  dds_entity_t writer = dds_create_writer(participant, request_topic, wqos, NULL);
  dds_delete_qos(wqos);
  if (request_topic < 0 || result_topic < 0 || trajectory_topic < 0 || result_reader < 0 || trajectory_reader < 0 ||
      writer < 0) {
    fprintf(stderr, "cyclone_client: cannot create the topics, readers and writer\n");
    return 2;
  }

  const dds_time_t deadline = now() + (dds_time_t)(timeout * 1e9);
  dds_publication_matched_status_t matched;
  do {
    dds_get_publication_matched_status(writer, &matched);
    if (matched.current_count > 0) break;
    dds_sleepfor(DDS_MSECS(20));
  } while (now() < deadline);
  if (matched.current_count == 0) {
    fprintf(stderr, "cyclone_client: no momentumd matched the request writer\n");
    return 3;
  }
  dds_sleepfor(DDS_SECS(1)); /* the daemon's reader must match this writer too */

  momentum_msgs_msg_dds__PlanRequest_ request;
  fill_request(&request);
  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  int got_result = 0, got_trajectory = 0, rc = 1;
  dds_time_t next_send = 0;
  while (now() < deadline && !(got_result && got_trajectory)) {
    if (!got_result && now() >= next_send) {
      /* Unanswered requests are sent again under the same id; the daemon plans an id once. */
      dds_write(writer, &request);
      next_send = now() + DDS_SECS(3);
    }
    if (!got_result && dds_take(result_reader, samples, info, 1, 1) > 0) {
      const momentum_msgs_msg_dds__PlanResult_* r = samples[0];
      if (info[0].valid_data && strcmp(r->request_id, "cyclone-1") == 0) {
        printf("cyclone PlanResult: request %s from %s, status %u (%s), %u knots, %u joints, error %.4f m\n",
               r->request_id, r->daemon_id, (unsigned)r->status, r->message, r->knots._length, r->joint_names._length,
               r->goal_errors.position_errors._length > 0 ? r->goal_errors.position_errors._buffer[0] : -1.0);
        got_result = 1;
        rc = r->status == 1 ? 0 : 1;
      }
      dds_return_loan(result_reader, samples, 1);
      samples[0] = NULL;
    }
    if (!got_trajectory && dds_take(trajectory_reader, samples, info, 1, 1) > 0) {
      const trajectory_msgs_msg_dds__JointTrajectory_* t = samples[0];
      if (info[0].valid_data && t->points._length > 0) {
        printf("cyclone JointTrajectory: %u joints, %u points, frame %s, last at %d s\n", t->joint_names._length,
               t->points._length, t->header.frame_id, t->points._buffer[t->points._length - 1].time_from_start.sec);
        got_trajectory = 1;
      }
      dds_return_loan(trajectory_reader, samples, 1);
      samples[0] = NULL;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  if (!got_result) printf("cyclone_client: no PlanResult within %.0f s\n", timeout);
  if (!got_trajectory) printf("cyclone_client: no JointTrajectory within %.0f s\n", timeout);
  dds_delete(participant);
  return got_result && got_trajectory ? rc : 1;
}
