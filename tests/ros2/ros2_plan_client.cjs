// A ROS 2 service and action client of another implementation: it calls momentumd's GetPlan
// service (/momentum/get_plan, momentum_msgs/srv/GetPlan) and drives its Plan action
// (/momentum/plan, momentum_msgs/action/Plan) on the wire as rmw_fastrtps, ROS 2's default RMW,
// lays services and actions out, from @foxglove/rtps (RTPS in TypeScript). That stack can only subscribe, so
// this client adds the writers a service client needs: each request topic's writer is announced
// (SEDP) and its samples sent with DATA and HEARTBEAT, as rmw_fastrtps's client does, with the
// request's related_sample_identity naming the client's reply reader. Each reply is taken only if
// its related_sample_identity is that reader's GUID and the request's sequence number (the check
// rmw_fastrtps's client makes).
//
// It calls the service once, then sends a goal that plans, a goal that is invalid, and a long goal
// that it cancels while it runs, and prints one line per step for the test script to check.
// usage: node ros2_plan_client.cjs DOMAIN TIMEOUT_S
"use strict";
const { parse } = require("@foxglove/rosmsg");
const { RosNode } = require("@foxglove/ros2");
const { getNetworkInterfaces, UdpSocketNode } = require("@foxglove/ros2/nodejs");
const rtps = require("@foxglove/rtps");
const crypto = require("crypto");
const path = require("path");
const { definitionOf } = require("./message_definitions.cjs");

require("./rtps_patches.cjs"); // before the stack is used
const rosmsg2 = require("@foxglove/rosmsg2-serialization");
const { fromDate, fromMillis } = require("@foxglove/rostime");
// Not exported by the package: loaded by path, as rtps_patches.cjs does.
const rtpsDir = path.dirname(require.resolve("@foxglove/rtps"));
const { DataMsg, DataFlags, Heartbeat, InfoDst, InfoTs } = require(path.join(rtpsDir, "messaging", "submessages", "index.js"));
const { SubMessageGroup } = require(path.join(rtpsDir, "messaging", "SubMessageGroup.js"));

// rmw_fastrtps's related_sample_identity: Fast DDS's own parameter id, and the standard one (DDS-RPC).
const PID_RELATED_SAMPLE_IDENTITY = [0x800f, 0x0083];
const ACTION = "momentum/plan/_action/";

const codecs = new Map();
function codec(rosType) {
  if (!codecs.has(rosType)) {
    const definition = parse(definitionOf(rosType), { ros2: true });
    codecs.set(rosType, { reader: new rosmsg2.MessageReader(definition), writer: new rosmsg2.MessageWriter(definition) });
  }
  return codecs.get(rosType);
}

const hex = (bytes) => Buffer.from(bytes).toString("hex");

class ActionClient {
  constructor(node) {
    this.participant = node._participant;
    this.guidPrefix = this.participant.attributes.guidPrefix;
    this.services = new Map();  // name -> { writerId, readerId, seq, pending: Map(seq -> resolve) }
    this.onFeedback = () => {};
    this.onStatus = () => {};
    this.heartbeats = 0;
    this.inlineQos = new Map();  // "prefix:writer:seq" -> parameters, until its DATA is handled
    // The stack hands user data on without its inline QoS: keep each DATA's until it is handled.
    for (const name of ["handleDataMsg", "handleDataFrag"]) {
      const original = this.participant[name];
      this.participant[name] = (guidPrefix, message) => {
        const qos = message.inlineQos;
        if (qos.size > 0) this.inlineQos.set(`${guidPrefix}:${message.writerEntityId}:${message.writerSeqNumber}`, qos);
        original(guidPrefix, message);
      };
    }
    this.participant.on("userData", (data) => this.handleUserData(data));
  }

  subscribe(topicName, typeName, durability) {
    return this.participant.subscribe({
      topicName,
      typeName,
      durability,
      reliability: { kind: rtps.Reliability.Reliable, maxBlockingTime: fromMillis(100) },
      history: { kind: rtps.HistoryKind.KeepLast, depth: 10 },
    });
  }

  // A request writer: announced on the builtin publications topic, as any DDS writer.
  advertise(topicName, typeName) {
    const p = this.participant;
    const entityId = rtps.makeEntityId(p.nextEndpointId++, rtps.EntityKind.AppdefWriterNoKey);
    const parameters = new rtps.Parameters();
    parameters.topicName(topicName);
    parameters.typeName(typeName);
    parameters.durability(rtps.Durability.Volatile);
    parameters.reliability({ kind: rtps.Reliability.Reliable, maxBlockingTime: fromMillis(100) });
    parameters.history({ kind: rtps.HistoryKind.KeepLast, depth: 10 });
    parameters.protocolVersion(p.attributes.protocolVersion);
    parameters.vendorId(p.attributes.vendorId);
    parameters.endpointGuid(rtps.makeGuid(this.guidPrefix, entityId));
    parameters.finish();
    const announcer = p._writers.get(rtps.EntityIdBuiltin.PublicationsWriter);
    announcer.history.set({
      timestamp: fromDate(new Date()),
      kind: rtps.ChangeKind.Alive,
      writerGuid: rtps.makeGuid(this.guidPrefix, rtps.EntityIdBuiltin.PublicationsWriter),
      sequenceNumber: announcer.history.nextSequenceNum(),
      data: parameters.data,
      instanceHandle: rtps.makeGuid(this.guidPrefix, entityId),
    });
    void p.sendMetatrafficChanges(announcer);
    return entityId;
  }

  // A service client: name within prefix ("momentum/plan/_action/" + "send_goal", "momentum/" + "get_plan").
  service(name, requestType, replyType, prefix = ACTION) {
    const typeOf = (rosType, suffix) => rosType.replace(/\//g, "::").replace(/::(msg|srv|action)::/, "::$1::dds_::") + suffix;
    const requestTopic = `rq/${prefix}${name}Request`, replyTopic = `rr/${prefix}${name}Reply`;
    const s = {
      requestType,
      replyType,
      requestTopic,
      replyTopic,
      readerId: this.subscribe(replyTopic, typeOf(replyType, "_"), rtps.Durability.Volatile),
      writerId: this.advertise(requestTopic, typeOf(requestType, "_")),
      seq: 0n,
      pending: new Map(),
    };
    this.services.set(replyTopic, s);
    this.services.set(name, s);
    return s;
  }

  // The daemon's request reader on `topic` (a ReaderView) and its participant, once discovered.
  remoteReader(topic) {
    for (const participant of this.participant._participants.values()) {
      for (const reader of participant.remoteReaders.values()) {
        if (reader.attributes.topicName === topic) return { participant, reader };
      }
    }
    return undefined;
  }

  // Whether the server is there: its request readers and reply writers discovered.
  available() {
    for (const s of new Set(this.services.values())) {
      if (this.remoteReader(s.requestTopic) == undefined) return false;
      const writers = [...this.participant._participants.values()].flatMap((p) => [...p.remoteWriters.values()]);
      if (!writers.some((w) => w.attributes.topicName === s.replyTopic)) return false;
    }
    return true;
  }

  // Sends a request; resolves with the reply rmw_fastrtps's client would take.
  call(name, request) {
    const s = this.services.get(name);
    const seq = ++s.seq;
    const payload = codec(s.requestType).writer.writeMessage(request);
    // Inline QoS: the related sample identity (the reply reader's GUID, sequence number unknown),
    // then the sentinel; little-endian, as the submessage.
    const identity = Buffer.alloc(24);
    Buffer.from(this.guidPrefix, "hex").copy(identity, 0);
    identity.writeUInt32BE(s.readerId, 12);
    identity.writeInt32LE(-1, 16);
    identity.writeUInt32LE(0, 20);
    const parameters = [];
    for (const pid of PID_RELATED_SAMPLE_IDENTITY) {
      const header = Buffer.alloc(4);
      header.writeUInt16LE(pid, 0);
      header.writeUInt16LE(24, 2);
      parameters.push(header, identity);
    }
    parameters.push(Buffer.from([0x01, 0x00, 0x00, 0x00]));
    const data = new Uint8Array(Buffer.concat([...parameters, Buffer.from(payload)]));
    const reply = new Promise((resolve) => s.pending.set(seq, resolve));
    const send = () => {
      const target = this.remoteReader(s.requestTopic);
      if (target == undefined) return;
      const group = new SubMessageGroup();
      group.writeSubmessage(new InfoDst(target.participant.attributes.guidPrefix));
      group.writeSubmessage(new InfoTs(fromDate(new Date())));
      group.writeSubmessage(
        new DataMsg(target.reader.attributes.entityId, s.writerId, seq, data, DataFlags.InlineQoS | DataFlags.DataPresent),
      );
      group.writeSubmessage(new Heartbeat(target.reader.attributes.entityId, s.writerId, 1n, seq, ++this.heartbeats, 0));
      void this.participant.sendGroupToUdp(group, this.participant.unicastSocket, target.participant.attributes.defaultUnicastLocatorList);
      return target;
    };
    // Reliable: sent again until the reader acknowledges it (its ACKNACK's base passes it).
    const target = send();
    const timer = setInterval(() => {
      const t = this.remoteReader(s.requestTopic);
      if (t != undefined && t.reader.readerSNState.base > seq) return clearInterval(timer);
      send();
    }, 200);
    return reply.finally(() => clearInterval(timer)).then((r) => ({ ...r, target }));
  }

  handleUserData(data) {
    const topic = data.subscription.topicName;
    const key = `${data.publication.guidPrefix}:${data.publication.entityId}:${data.writerSeqNumber}`;
    const qos = this.inlineQos.get(key) ?? new Map();
    this.inlineQos.delete(key);
    if (topic === "rt/momentum/plan/_action/feedback") {
      return this.onFeedback(codec("momentum_msgs/action/Plan_FeedbackMessage").reader.readMessage(data.serializedData));
    }
    if (topic === "rt/momentum/plan/_action/status") {
      return this.onStatus(codec("action_msgs/msg/GoalStatusArray").reader.readMessage(data.serializedData));
    }
    const s = this.services.get(topic);
    if (s == undefined) return;
    const related = PID_RELATED_SAMPLE_IDENTITY.map((pid) => qos.get(pid)).find((v) => v != undefined);
    if (related == undefined || related.length < 24) return console.log(`${topic}: a reply without a related sample identity (dropped)`);
    const view = Buffer.from(related);
    const guid = view.subarray(0, 16).toString("hex");
    const seq = (BigInt(view.readInt32LE(16)) << 32n) | BigInt(view.readUInt32LE(20));
    if (guid !== rtps.makeGuid(this.guidPrefix, s.readerId)) return;  // another client's reply
    const resolve = s.pending.get(seq);
    if (resolve == undefined) return;
    s.pending.delete(seq);
    resolve({ message: codec(s.replyType).reader.readMessage(data.serializedData), related: { guid, seq } });
  }
}

function task(intervals, dt, budget) {
  const v = (x, y, z) => ({ x, y, z });
  return {
    name: "reach_single",
    intervals,
    dt,
    q0: [],
    qd0: [],
    qdd0: [],
    from_robot: false,
    end_effectors: [
      { name: "right", position: v(0.3, 1.0, 1.0), position_weight: v(100, 100, 100), has_orientation: false,
        orientation: { x: 0, y: 0, z: 0, w: 1 }, orientation_weight: v(0, 0, 0) },
    ],
    base_x: 0, base_y: 0, base_weight_x: 0, base_weight_y: 0,
    momentum_rate_linear_weight: v(0.01, 0.01, 0.01),
    momentum_rate_angular_weight: v(0.1, 0.1, 0.1),
    com_over_contact_weight: 0.001,
    joint_acceleration_weight: [1.0],
    friction_coefficient: 0.8,
    terminal_weight: 10.0,
    hessian: 0, time_budget: budget, max_iterations: 0, tolerance: 0, warm_start: false, discretization: 0,
    actuator_limits: 2, self_collision: 2, linear_solver: 0,  // a test of the transport: cheaper solves warm_start_shift: 0, start_time: 0, mass_changes: [],
  };
}

const STATUS = ["UNKNOWN", "ACCEPTED", "EXECUTING", "CANCELING", "SUCCEEDED", "CANCELED", "ABORTED"];
const RESULT = ["", "OK", "TIMEOUT", "INVALID_REQUEST", "INFEASIBLE", "CANCELLED", "INTERNAL_ERROR", "BUSY", "SHUTTING_DOWN"];

async function main() {
  const [domain, timeout] = process.argv.slice(2).map(Number);
  setTimeout(() => {
    console.log(`timed out after ${timeout} s`);
    process.exit(1);
  }, timeout * 1000);
  const node = new RosNode({ name: "momentum_action_client", domainId: domain, udpSocketCreate: UdpSocketNode.Create, getNetworkInterfaces });
  await node.start();
  const client = new ActionClient(node);
  client.service("send_goal", "momentum_msgs/action/Plan_SendGoal_Request", "momentum_msgs/action/Plan_SendGoal_Response");
  client.service("get_result", "momentum_msgs/action/Plan_GetResult_Request", "momentum_msgs/action/Plan_GetResult_Response");
  client.service("cancel_goal", "action_msgs/srv/CancelGoal_Request", "action_msgs/srv/CancelGoal_Response");
  client.service("get_plan", "momentum_msgs/srv/GetPlan_Request", "momentum_msgs/srv/GetPlan_Response", "momentum/");
  client.subscribe("rt/momentum/plan/_action/feedback", "momentum_msgs::action::dds_::Plan_FeedbackMessage_", rtps.Durability.Volatile);
  client.subscribe("rt/momentum/plan/_action/status", "action_msgs::msg::dds_::GoalStatusArray_", rtps.Durability.TransientLocal);
  const statuses = new Map();  // goal hex -> the states seen on the status topic
  client.onStatus = (array) => {
    for (const s of array.status_list) {
      const id = hex(s.goal_info.goal_id.uuid);
      if (!statuses.has(id)) statuses.set(id, []);
      const seen = statuses.get(id);
      if (seen[seen.length - 1] !== STATUS[s.status]) seen.push(STATUS[s.status]);
    }
  };
  const feedback = new Map();  // goal hex -> [progress]
  client.onFeedback = (m) => {
    const id = hex(m.goal_id.uuid);
    if (!feedback.has(id)) feedback.set(id, []);
    feedback.get(id).push(m.feedback.progress);
  };
  while (!client.available()) await new Promise((r) => setTimeout(r, 100));
  console.log("server available");
  await new Promise((r) => setTimeout(r, 1000));  // the server's writers match our readers too

  const newGoal = () => new Uint8Array(crypto.randomBytes(16));
  const sendGoal = async (label, id, goalTask) => {
    const { message, related } = await client.call("send_goal", { goal_id: { uuid: id }, goal: { task: goalTask, target_daemon_id: "" } });
    console.log(`${label}: send_goal accepted=${message.accepted} stamp=${message.stamp.sec > 0 ? "set" : "zero"} ` +
      `reply to our reader (seq ${related.seq})`);
    return message;
  };
  const getResult = async (label, id) => {
    const { message } = await client.call("get_result", { goal_id: { uuid: id } });
    const r = message.result.result;
    console.log(`${label}: get_result status=${STATUS[message.status]} result=${RESULT[r.status]} request_id=${r.request_id === hex(id) ? "the goal id" : r.request_id} ` +
      `client_id=${r.client_id} knots=${r.knots.length} message="${r.message}"`);
    return message;
  };

  // 0. The GetPlan service: one call, the plan in its reply.
  {
    const { message, related } = await client.call("get_plan", { task: task(40, 0.1, 0), target_daemon_id: "" });
    const r = message.result;
    console.log(`get_plan: result=${RESULT[r.status]} client_id=${r.client_id} knots=${r.knots.length} ` +
      `reply to our reader (seq ${related.seq})`);
  }

  // 1. A goal that plans: accepted, then its result.
  const reach = newGoal();
  await sendGoal("reach", reach, task(40, 0.1, 0));
  await getResult("reach", reach);

  // 2. An invalid goal: accepted, and ended ABORTED with the reason in its result.
  const bad = newGoal();
  await sendGoal("invalid", bad, task(1, 0.1, 0));
  await getResult("invalid", bad);

  // 3. A long goal, cancelled once its feedback says it runs.
  const long = newGoal();
  await sendGoal("long", long, task(1000, 0.004, 60));
  const result = getResult("long", long);
  while (!(feedback.get(hex(long)) ?? []).some((p) => p.state === 2)) await new Promise((r) => setTimeout(r, 50));
  const progress = feedback.get(hex(long));
  console.log(`long: feedback ${progress.length >= 1 ? "received" : "none"}, state RUNNING, iteration ${progress[progress.length - 1].iteration >= 0 ? "set" : "unset"}`);
  const { message: cancelled } = await client.call("cancel_goal", { goal_info: { goal_id: { uuid: long }, stamp: { sec: 0, nanosec: 0 } } });
  console.log(`long: cancel_goal return_code=${cancelled.return_code} canceling=${cancelled.goals_canceling.map((g) => (hex(g.goal_id.uuid) === hex(long) ? "the goal" : "another")).join(",")}`);
  await result;

  // 4. Cancelling a goal nobody has: ERROR_UNKNOWN_GOAL_ID (2), from a daemon that is alone.
  const { message: unknown } = await client.call("cancel_goal", { goal_info: { goal_id: { uuid: newGoal() }, stamp: { sec: 0, nanosec: 0 } } });
  console.log(`unknown: cancel_goal return_code=${unknown.return_code}`);

  await new Promise((r) => setTimeout(r, 500));  // the last status array
  for (const [label, id] of [["reach", reach], ["invalid", bad], ["long", long]]) {
    console.log(`${label}: status topic ${(statuses.get(hex(id)) ?? []).join(" -> ")}`);
  }
  await node.shutdown();
  process.exit(0);
}

void main();
