// What @foxglove/rtps 1.6 (the RTPS stack under @foxglove/ros2) lacks for our tests, added from
// outside its package. Loaded by absolute path: the package's "exports" hide these modules, and
// Participant.js looks the classes up on them at each use.
"use strict";
const path = require("path");

const rtps = path.dirname(require.resolve("@foxglove/rtps"));

// 1. It fills a reply to an ACKNACK with DATA up to 1,400 bytes, then appends a HEARTBEAT without
// checking its room: with the 1,400-byte buffer of a SubMessageGroup that throws a RangeError and
// the node dies (seen in CI, answering the many resends our participant asked for under ASan). Its
// groups get the room a datagram has on a 1,500-byte MTU, 1,472 bytes, which the 32-byte HEARTBEAT
// fits in after any 1,400 bytes of DATA.
{
  const groups = require(path.join(rtps, "messaging", "SubMessageGroup.js"));
  const Base = groups.SubMessageGroup;
  groups.SubMessageGroup = class extends Base {
    constructor(options = {}) {
      super({ maxSize: 1472, ...options });
    }
  };
}

// 2. It ignores the inline QoS flag of DATA and DATA_FRAG and takes the parameter list for the
// payload. A reply of a ROS 2 service (rmw_fastrtps) carries its request's identity there
// (related_sample_identity), so every reply would be garbage. The payload now starts after the
// list, and the list is readable (inlineQos: parameter id -> bytes).
const INLINE_QOS = 0x02;
const PID_SENTINEL = 0x0001;

function parameterList(view, start, littleEndian) {
  const parameters = new Map();
  let at = start;
  for (;;) {
    const id = view.getUint16(at, littleEndian);
    const length = view.getUint16(at + 2, littleEndian);
    at += 4;
    if (id === PID_SENTINEL) break;
    parameters.set(id, new Uint8Array(view.buffer, view.byteOffset + at, length));
    at += length;
  }
  return { parameters, length: at - start };
}

function inlineQosOf(submessage, headerLength) {
  if ((submessage.view.getUint8(submessage.offset + 1) & INLINE_QOS) === 0) return { parameters: new Map(), length: 0 };
  return parameterList(submessage.view, submessage.offset + headerLength, submessage.littleEndian);
}

{
  const data = require(path.join(rtps, "messaging", "submessages", "Data.js"));
  Object.defineProperty(data.DataMsgView.prototype, "inlineQos", {
    get() {
      return inlineQosOf(this, 24).parameters;
    },
  });
  Object.defineProperty(data.DataMsgView.prototype, "serializedData", {
    get() {
      const start = this.offset + 24 + inlineQosOf(this, 24).length;
      const end = this.offset + 4 + this.octetsToNextHeader;
      return new Uint8Array(this.view.buffer, this.view.byteOffset + start, end - start);
    },
  });
}
{
  const frag = require(path.join(rtps, "messaging", "submessages", "DataFrag.js"));
  Object.defineProperty(frag.DataFragView.prototype, "inlineQos", {
    get() {
      return inlineQosOf(this, 36).parameters;
    },
  });
  Object.defineProperty(frag.DataFragView.prototype, "fragments", {
    get() {
      const first = this.fragmentStartingNum;
      const size = this.fragmentSize;
      const total = this.sampleSize;
      const start = this.offset + 36 + inlineQosOf(this, 36).length;
      const fragments = [];
      for (let i = 0; i < this.fragmentsInSubmessage; i++) {
        const begin = (first - 1 + i) * size;
        const length = Math.min(size, total - begin);
        fragments.push(new Uint8Array(this.data.buffer, this.data.byteOffset + start + i * size, length));
      }
      return fragments;
    },
  });
}

module.exports = { parameterList };
