// Opens a generated plan report in Debian's headless Chromium (playwright-core) with the network
// cut off and checks what a reader sees: the warnings box; the plots, with labelled axes, one time
// range, paired colours, values on hover and a zoom that all plots follow; the 3D replay drawing
// the robot's links, moving them with the slider and when playing, orbiting with the mouse, with
// the task's goal markers only; the filmstrip of snapshots; "Save as MCAP" downloading a file that
// an MCAP reader opens and whose protobuf messages decode as Foxglove decodes them (from the schema's
// FileDescriptorSet); no console errors. Keeps screenshots.
// With --replans (the report of a re-planned run), also that the sequence of plans is drawn.
// usage: node report_test.mjs REPORT.html SCREENSHOT.png [--replans]
import { McapIndexedReader, TempBuffer } from '@mcap/core';
import { chromium } from 'playwright-core';
import protobuf from 'protobufjs';
import descriptor from 'protobufjs/ext/descriptor/index.js';
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [report, screenshot] = process.argv.slice(2);
const replanned = process.argv.includes('--replans');
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
};

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file://') || url.startsWith('data:')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  await page.goto(pathToFileURL(report).href);
  await page.waitForFunction(() => window.momentumReport !== undefined, null, { timeout: 20000 });
  const duration = await page.evaluate(() => window.momentumReport.duration);

  // The warnings box says something either way.
  const warnings = await page.$eval('#warnings', (w) => ({ text: w.textContent, ok: w.classList.contains('ok') }));
  check(warnings.text.length > 20, `warnings box: ${warnings.ok ? 'all within bounds' : warnings.text.slice(0, 80)}`);

  // Plots: present, labelled, on one time range, with their curves.
  const plots = await page.evaluate(() => window.momentumReport.plots());
  check(plots.length >= 14, `${plots.length} plots drawn`);
  check(await page.$$eval('.uplot canvas', (c) => c.length) === plots.length, 'each plot is drawn on its canvas');
  check(plots.every((p) => p.xLabel === 't (s)' && p.yLabel.length > 0), 'every plot has labelled axes');
  check(plots.every((p) => p.xRange[0] === 0 && Math.abs(p.xRange[1] - duration) < 1e-9), `every plot spans 0 to ${duration} s`);
  for (const title of ['linear momentum', 'angular momentum', 'ball position', 'ball velocity', 'body lean and yaw',
    'left arm', 'contact force, horizontal (ground on ball)', 'contact force, vertical', 'friction-cone margin μF_z − |F_xy|',
    'base inputs', 'right arm inputs', 'right end effector']) {
    const p = plots.find((x) => x.title === title);
    check(p !== undefined && p.points >= 40, `plot '${title}' has its curves`);
  }
  const lean = plots.find((p) => p.title === 'body lean and yaw');
  check(lean && lean.yLabel === 'deg', 'lean and yaw in degrees');
  const joints = plots.find((p) => p.title === 'left arm');
  check(joints && joints.series.includes('lower limit') && joints.series.includes('upper limit'), 'joint plots draw their limits');
  const inputs = plots.find((p) => p.title === 'right arm inputs');
  check(inputs && inputs.series.includes('+limit'), 'the torque-against-limit plot draws the limit');
  const hand = plots.find((p) => p.title === 'right end effector');
  const colorOf = (p, name) => p.colors[p.series.indexOf(name)];
  check(hand && hand.series.includes('x executed') && colorOf(hand, 'x executed') === colorOf(hand, 'x') &&
    colorOf(hand, 'y executed') === colorOf(hand, 'y') && colorOf(hand, 'x') !== colorOf(hand, 'y'),
  'an executed curve has its quantity\'s colour');
  if (replanned) {
    check(hand && hand.series.includes('x re-plans') && colorOf(hand, 'x re-plans') === colorOf(hand, 'x') &&
      colorOf(hand, 'z re-plans') === colorOf(hand, 'z'), 'the sequence of re-plans is drawn in its quantity\'s colour');
  }

  // Hover: the legend shows the values under the cursor.
  const over = await page.$('.uplot .u-over');
  await over.scrollIntoViewIfNeeded();
  const box = await over.boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 3 });
  await page.waitForTimeout(100);
  const hovered = await page.$eval('.uplot .u-legend', (l) => Array.from(l.querySelectorAll('.u-value')).map((v) => v.textContent));
  check(hovered.length > 1 && hovered.every((v) => v !== '' && v !== '–' && v !== '--'), `hover shows values (${hovered.slice(0, 3).join(', ')})`);
  // Zoom: a drag across one plot zooms them all; a double-click goes back.
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 5 });
  await page.mouse.up();
  await page.waitForTimeout(100);
  const zoomed = await page.evaluate(() => window.momentumReport.plots().map((p) => p.xRange));
  const z = zoomed[0];
  check(z[1] - z[0] < 0.5 * duration && zoomed.every((r) => Math.abs(r[0] - z[0]) < 1e-9 && Math.abs(r[1] - z[1]) < 1e-9),
    `a drag zooms every plot to [${z.map((v) => v.toFixed(2)).join(', ')}] s`);
  await page.mouse.dblclick(box.x + box.width * 0.5, box.y + box.height * 0.5);
  const reset = await page.evaluate(() => window.momentumReport.plots()[3].xRange);
  check(Math.abs(reset[1] - reset[0] - duration) < 1e-9, 'a double-click zooms back out');
  check(await page.$eval('#statistics', (t) => t.rows.length) >= 8, 'solve statistics listed');

  // The scene: the robot's links, the executed ghost, the task's goal markers only.
  const scene = await page.evaluate(() => window.momentumReport.scene());
  check(scene.links >= 14, `${scene.links} arm links drawn between their joints`);
  check(scene.visuals >= 15, `${scene.visuals} URDF visual shapes`);
  check(scene.ghost, 'the executed motion is drawn');
  check(scene.markers.baseGoal === 1 && scene.markers.endEffectorGoals === 0, 'goal markers: the base goal only, as in the task');

  // Non-blank 3D canvas: many pixels differ from the background.
  const drawn = (selector) => page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = c.width || c.naturalWidth;
    copy.height = c.height || c.naturalHeight;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, copy.width, copy.height).data;
    let differ = 0;
    for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - 244) + Math.abs(px[i + 1] - 244) + Math.abs(px[i + 2] - 244) > 30) ++differ;
    return differ / (px.length / 4);
  }, selector);
  const start = await page.evaluate(() => window.momentumReport.visualPosition(~0));
  await page.click('#play');
  await page.waitForTimeout(1500);
  const playedTo = await page.evaluate(() => window.momentumReport.time());
  check(playedTo > 0.5, `playing advances time (t = ${playedTo.toFixed(2)} s)`);
  const fraction = await drawn('#replay');
  check(fraction > 0.01, `3D canvas drawn after playing (${(100 * fraction).toFixed(1)} % non-background pixels)`);
  await page.click('#play');  // pause

  // The slider moves the robot's links: the ball travels in every one of the paper's experiments.
  await page.$eval('#time', (s) => { s.value = s.max; s.dispatchEvent(new Event('input')); });
  const end = await page.evaluate(() => window.momentumReport.visualPosition(~0));
  const moved = Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
  check(moved > 0.05, `the slider moves the robot's first arm link (${moved.toFixed(3)} m)`);
  await page.$eval('#time', (s) => { s.value = 0; s.dispatchEvent(new Event('input')); });
  const back = await page.evaluate(() => window.momentumReport.visualPosition(~0));
  check(Math.hypot(back[0] - start[0], back[1] - start[1], back[2] - start[2]) < 1e-9, 'and back to the start');

  // Orbit: a drag on the scene turns the camera.
  await (await page.$('#replay')).scrollIntoViewIfNeeded();
  const canvas = await (await page.$('#replay')).boundingBox();
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  await page.mouse.down();
  await page.mouse.move(canvas.x + canvas.width / 2 + 120, canvas.y + canvas.height / 2 + 20, { steps: 8 });
  await page.mouse.up();
  const orbited = await page.evaluate(() => window.momentumReport.scene().camera);
  const turned = Math.hypot(...orbited.map((v, i) => v - scene.camera[i]));
  check(turned > 0.2, `a drag orbits the camera (${turned.toFixed(2)} m)`);
  await page.$eval('#time', (s) => { s.value = s.max / 2; s.dispatchEvent(new Event('input')); });

  // The filmstrip: six snapshots, each showing the robot.
  const stills = await page.$$eval('#filmstrip img', (imgs) => imgs.map((i) => i.naturalWidth));
  check(stills.length === 6 && stills.every((w) => w === 300), `${stills.length} snapshots in the filmstrip`);
  const still = await drawn('#filmstrip figure:nth-child(4) img');
  check(still > 0.02, `a snapshot shows the robot (${(100 * still).toFixed(1)} % non-background pixels)`);

  // Save as MCAP: the plan and its execution, read back as Foxglove would.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-mcap')]);
  check(download.suggestedFilename().endsWith('.mcap'), `the download is ${download.suggestedFilename()}`);
  const mcap = await McapIndexedReader.Initialize({ readable: new TempBuffer(readFileSync(await download.path())) });
  const topics = [...mcap.channelsById.values()].map((c) => `${c.topic} (${c.messageEncoding}, ${mcap.schemasById.get(c.schemaId).name})`);
  check(topics.join(', ') === '/momentum/plan (protobuf, momentum.plan.Plan), /momentum/plan/knots (protobuf, momentum.plan.Knot), ' +
    '/momentum/execution (protobuf, momentum.controller.TrackingLogSample), /momentum/replans (protobuf, momentum.controller.ReplanRecord)',
  `MCAP channels: ${topics.join(', ')}`);
  const types = new Map();
  for (const schema of mcap.schemasById.values()) {
    check(schema.encoding === 'protobuf', `schema ${schema.name} is protobuf`);
    types.set(schema.id, protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data)).lookupType(schema.name));
  }
  const byTopic = new Map();
  for await (const m of mcap.readMessages()) {
    const channel = mcap.channelsById.get(m.channelId);
    if (!byTopic.has(channel.topic)) byTopic.set(channel.topic, []);
    byTopic.get(channel.topic).push({ time: m.logTime, message: types.get(channel.schemaId).decode(m.data) });
  }
  const planned = (byTopic.get('/momentum/plan') ?? []).map((x) => x.message);
  const knots = byTopic.get('/momentum/plan/knots') ?? [];
  const executed = byTopic.get('/momentum/execution') ?? [];
  check(planned.length === 1 && (planned[0].task_name ?? planned[0].taskName) === 'base_goal' && planned[0].knots.length === knots.length,
    `the MCAP's plan: ${planned.length} message, task ${planned[0]?.task_name ?? planned[0]?.taskName}, ${planned[0]?.knots.length} knots`);
  const t0 = knots.length > 0 ? knots[0].time : 0n;
  check(knots.length >= 21 && knots.every((k) => k.message.q.length === 19) &&
    knots.every((k) => Math.abs(Number(k.time - t0) / 1e9 - k.message.t) < 1e-6),
  `${knots.length} knots, each at its time with its 19 coordinates`);
  check(executed.length > 10 && executed.every((e, i) => i === 0 || e.time >= executed[i - 1].time) &&
    Math.abs(Number(executed[executed.length - 1].time - t0) / 1e9 - duration) < 0.1,
  `${executed.length} executed samples, in time order, to the end of the run`);
  const replans = byTopic.get('/momentum/replans') ?? [];
  if (replanned) {
    check(replans.length > 1 && replans.every((r, i) => r.message.knots.length > 1 &&
      Math.abs(Number(r.time - t0) / 1e9 - r.message.start) < 1e-6 && (i === 0 || r.time >= replans[i - 1].time)),
    `${replans.length} re-plans in the MCAP, each at the time it took over, with its knots`);
  } else {
    check(replans.length === 0, 'no re-plans in the MCAP of a run that was not re-planned');
  }

  check(requests.length === 0, `no network requests (${requests.join(', ') || 'none'})`);
  check(errors.length === 0, `no console errors (${errors.join(' | ') || 'none'})`);
  await page.screenshot({ path: screenshot, fullPage: true });
  await page.screenshot({ path: screenshot.replace(/\.png$/, '_top.png'), clip: { x: 0, y: 0, width: 1400, height: 1000 } });
  console.log(`screenshot: ${screenshot}`);
} finally {
  await browser.close();
}
process.exit(failures.length === 0 ? 0 : 1);
