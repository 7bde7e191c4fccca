// "Save as MCAP": the plan and its execution as an MCAP file that Foxglove opens, written here with
// @mcap/core from the records `momentum report` embedded (data.mcap: our protobuf messages, each
// schema a FileDescriptorSet, report_mcap.hpp).
import { McapWriter, TempBuffer } from '@mcap/core';

const bytes = (base64) => Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));

export async function planMcap(records) {
  const buffer = new TempBuffer();
  const writer = new McapWriter({ writable: buffer });
  await writer.start({ profile: '', library: 'momentum report' });
  const schemaIds = [];
  for (const schema of records.schemas) {
    schemaIds.push(await writer.registerSchema({ name: schema.name, encoding: 'protobuf', data: bytes(schema.data) }));
  }
  const channelIds = [];
  for (const channel of records.channels) {
    channelIds.push(await writer.registerChannel({
      topic: channel.topic, schemaId: schemaIds[channel.schema], messageEncoding: 'protobuf', metadata: new Map(),
    }));
  }
  const start = BigInt(records.start_ns);
  const sequence = channelIds.map(() => 0);
  for (const [channel, t, data] of records.messages) {
    const time = start + BigInt(Math.round(t * 1e9));
    await writer.addMessage({
      channelId: channelIds[channel], sequence: sequence[channel]++, logTime: time, publishTime: time, data: bytes(data),
    });
  }
  await writer.end();
  return buffer.get();
}

// The button: a download named after the task.
export function addSaveButton(button, records, name) {
  button.addEventListener('click', async () => {
    const file = await planMcap(records);
    const link = document.createElement('a');
    link.href = URL.createObjectURL(new Blob([file], { type: 'application/octet-stream' }));
    link.download = `${name}.mcap`;
    document.body.appendChild(link);
    link.click();
    link.remove();
  });
}
