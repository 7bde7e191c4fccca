// The plan report: reads the plan data that `momentum report` embedded (script#plan-data) and
// builds the plots (the paper's Fig. 5-7 and more), the solve statistics and the 3D replay.
import { linePlot } from './plots.js';
import { createScene } from './scene.js';

const data = JSON.parse(document.getElementById('plan-data').textContent);
const section = (title) => {
  const s = document.createElement('section');
  s.innerHTML = `<h2>${title}</h2>`;
  document.getElementById('plots').appendChild(s);
  return s;
};
const plots = [];
const axes = ['x', 'y', 'z'];
const S = data.series;

// End effectors against their goals (Fig. 5), with the executed motion when tracked.
const ee = section('End-effector positions against their goals ({I}, m)');
data.end_effectors.forEach((name, i) => {
  const series = [];
  axes.forEach((a, j) => {
    series.push({ name: `${a}`, t: data.t, values: S.end_effectors[i].map((p) => p[j]) });
    const goal = data.goals.find((g) => g.name === name);
    if (goal) series.push({ name: `${a} goal`, t: [data.t[0], data.t[data.t.length - 1]], values: [goal.position[j], goal.position[j]], dashed: true, color: series[series.length - 1].color });
    if (data.tracking) series.push({ name: `${a} executed`, t: data.tracking.t, values: data.tracking.end_effectors[i].map((p) => p[j]), dashed: true });
  });
  plots.push(linePlot(ee, `${name} end effector`, 'm', series));
});

// Centroidal momentum (Fig. 6).
const h = section('Centroidal momentum (about the COM)');
plots.push(linePlot(h, 'linear momentum', 'kg m/s', axes.map((a, j) => ({ name: a, t: data.t, values: S.linear_momentum.map((v) => v[j]) }))));
plots.push(linePlot(h, 'angular momentum', 'kg m²/s', axes.map((a, j) => ({ name: a, t: data.t, values: S.angular_momentum.map((v) => v[j]) }))));

// Ball and body (Fig. 7).
const base = section('Ball and body');
plots.push(linePlot(base, 'ball position', 'm', [{ name: 'x', t: data.t, values: S.ball.x }, { name: 'y', t: data.t, values: S.ball.y }]));
plots.push(linePlot(base, 'ball velocity', 'm/s', [{ name: 'ẋ', t: data.t, values: S.ball.vx }, { name: 'ẏ', t: data.t, values: S.ball.vy }]));
plots.push(linePlot(base, 'body lean and yaw', 'rad', [
  { name: 'lean x', t: data.t, values: S.lean_x }, { name: 'lean y', t: data.t, values: S.lean_y }, { name: 'yaw', t: data.t, values: S.yaw },
]));

// Arm joints against their limits: each joint as the fraction of its range (0 = lower, 1 = upper).
const arms = section('Arm joints within their limits (0 = lower limit, 1 = upper)');
for (const arm of data.arms) {
  plots.push(linePlot(arms, `${arm.name} arm`, 'fraction of range', arm.joints.map((j) => ({ name: j.name, t: data.t, values: j.fraction }))));
}
// Self-collision: the closest pair of collision shapes on the tracked trajectory (a plan made with
// self_collision: ALLOW_COLLISION may pass an arm through the body).
const closest = data.statistics['min self-collision distance (m)'];
if (closest < 0) {
  const warning = document.createElement('p');
  warning.className = 'warning';
  warning.textContent = `The collision shapes of ${data.statistics['closest collision pair']} overlap by ` +
    `${(-100 * closest).toFixed(1)} cm: the arm passes through them.`;
  arms.appendChild(warning);
}

// Actuator inputs against their limits (the full model's inverse dynamics): −1 and 1 are the limits.
const actuators = section('Actuator inputs against their limits (−1, 1 = the limit)');
const overLimit = data.statistics['max |actuator input| / limit'] > 1 + 1e-6;
if (overLimit) {
  const warning = document.createElement('p');
  warning.className = 'warning';
  warning.textContent = `This plan asks ${data.statistics['max |actuator input| / limit'].toFixed(2)}× the limit of ` +
    `${data.statistics['worst input']}: the robot cannot execute it as planned.`;
  actuators.appendChild(warning);
}
for (const group of data.actuators) {
  plots.push(linePlot(actuators, `${group.name} inputs`, 'fraction of limit', group.inputs.map((u) => ({ name: u.name, t: data.t, values: u.fraction }))));
}

// Contact.
const contact = section('Contact force and friction cone');
plots.push(linePlot(contact, 'contact force (ground on ball)', 'N', axes.map((a, j) => ({ name: `F${a}`, t: data.t, values: S.contact_force.map((v) => v[j]) }))));
plots.push(linePlot(contact, 'friction-cone margin μF_z − |F_xy|', 'N', [{ name: 'margin', t: data.t, values: S.friction_margin }]));

// Statistics.
const stats = section('Solve statistics');
const table = document.createElement('table');
table.id = 'statistics';
for (const [k, v] of Object.entries(data.statistics)) {
  const row = table.insertRow();
  row.insertCell().textContent = k;
  row.insertCell().textContent = typeof v === 'number' ? (Number.isInteger(v) ? v : v.toPrecision(4)) : v;
}
stats.appendChild(table);

// Replay.
const canvas = document.getElementById('replay');
const replay = createScene(canvas, data);
const slider = document.getElementById('time');
const label = document.getElementById('time-label');
const duration = Math.max(data.t[data.t.length - 1], data.tracking ? data.tracking.t[data.tracking.t.length - 1] : 0);
slider.max = duration;
let playing = false, last = 0, now = 0;
const show = (t) => {
  now = Math.min(Math.max(t, 0), duration);
  slider.value = now;
  label.textContent = `t = ${now.toFixed(2)} s`;
  replay.setTime(now);
  plots.forEach((p) => p.setCursor(now));
};
const frame = (stamp) => {
  if (!playing) return;
  if (last) show(now + (stamp - last) / 1000);
  last = stamp;
  if (now >= duration) {
    playing = false;
    document.getElementById('play').textContent = 'play';
    return;
  }
  requestAnimationFrame(frame);
};
document.getElementById('play').addEventListener('click', (e) => {
  playing = !playing;
  e.target.textContent = playing ? 'pause' : 'play';
  if (playing) {
    if (now >= duration) show(0);
    last = 0;
    requestAnimationFrame(frame);
  }
});
slider.addEventListener('input', () => show(parseFloat(slider.value)));
show(0);
window.momentumReport = { show, time: () => now, visualPosition: replay.visualPosition, duration };
