// The plan report: reads the plan data that `momentum report` embedded (script#plan-data) and
// builds the warnings, the plots (the paper's Fig. 5-7 and more), the solve statistics, the 3D
// replay and its filmstrip.
import { COLORS, describePlots, linePlot } from './plots.js';
import { addSaveButton } from './mcap.js';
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
const T = data.t;
const duration = data.duration;
const DEG = 180 / Math.PI;
const plot = (parent, title, yLabel, series, limits) => plots.push(linePlot(parent, title, yLabel, series, { duration, limits }));
const curve = (name, values, i, style = 'solid', t = T) => ({ name, t, values, color: COLORS[i % COLORS.length], style });

// Warnings: every figure outside what the robot can do or what the plan promises.
const warnings = document.getElementById('warnings');
if (data.warnings.length) {
  warnings.innerHTML = '<strong>Warnings</strong><ul></ul>';
  for (const w of data.warnings) {
    const li = document.createElement('li');
    li.textContent = w;
    warnings.querySelector('ul').appendChild(li);
  }
} else {
  warnings.className = 'ok';
  warnings.textContent = 'Within the actuator limits, at rest at the end, clear of self-collision, balanced on the tracked trajectory.';
}

// End effectors against their goals (Fig. 5), with the executed motion when tracked and the sequence
// of plans of a re-planned run: x, its goal, its executed and re-planned curves share x's colour.
const ee = section('End-effector positions against their goals ({I}, m)');
data.end_effectors.forEach((name, i) => {
  const goal = data.goals.find((g) => g.name === name);
  const series = [];
  axes.forEach((a, j) => {
    series.push(curve(a, S.end_effectors[i].map((p) => p[j]), j));
    if (goal) series.push(curve(`${a} goal`, [goal.position[j], goal.position[j]], j, 'goal', [0, duration]));
    if (data.tracking) series.push(curve(`${a} executed`, data.tracking.end_effectors[i].map((p) => p[j]), j, 'executed', data.tracking.t));
    // A re-planned run: the plans that took over, each until the next one did (broken at each switch).
    const replans = data.tracking && data.tracking.replans;
    if (replans) series.push(curve(`${a} re-plans`, replans.end_effectors[i].map((p) => (p === null ? null : p[j])), j, 'replan', replans.t));
  });
  plot(ee, `${name} end effector`, 'position (m)', series);
  if (S.orientation_errors[i]) plot(ee, `${name} orientation error`, 'angle to goal (deg)', [curve('error', S.orientation_errors[i], 0)]);
});

// Centroidal momentum (Fig. 6).
const h = section('Centroidal momentum (about the COM)');
plot(h, 'linear momentum', 'kg m/s', axes.map((a, j) => curve(a, S.linear_momentum.map((v) => v[j]), j)));
plot(h, 'angular momentum', 'kg m²/s', axes.map((a, j) => curve(a, S.angular_momentum.map((v) => v[j]), j)));

// Ball and body (Fig. 7); angles in degrees, as the CLI prints them.
const base = section('Ball and body');
plot(base, 'ball position', 'm', [curve('x', S.ball.x, 0), curve('y', S.ball.y, 1)]);
plot(base, 'ball velocity', 'm/s', [curve('ẋ', S.ball.vx, 0), curve('ẏ', S.ball.vy, 1)]);
plot(base, 'body lean and yaw', 'deg', [
  curve('lean x', S.lean_x.map((v) => v * DEG), 0), curve('lean y', S.lean_y.map((v) => v * DEG), 1), curve('yaw', S.yaw.map((v) => v * DEG), 2),
]);

// Arm joints against their limits: each joint as the fraction of its range, the limits drawn at 0 and 1.
const arms = section('Arm joints within their limits (0 = lower limit, 1 = upper)');
for (const arm of data.arms) {
  plot(arms, `${arm.name} arm`, 'fraction of range', arm.joints.map((j, i) => curve(j.name, j.fraction, i)),
    [{ name: 'lower limit', value: 0 }, { name: 'upper limit', value: 1 }]);
}

// Actuator inputs (the full model's inverse dynamics) against their limits, drawn at ±1.
const actuators = section('Actuator inputs against their limits (±1 = the limit)');
for (const group of data.actuators) {
  plot(actuators, `${group.name} inputs`, 'fraction of limit', group.inputs.map((u, i) => curve(u.name, u.fraction, i)),
    [{ name: '−limit', value: -1 }, { name: '+limit', value: 1 }]);
}

// Contact: the horizontal components on their own scale (F_z ≈ the robot's weight would squash them).
const contact = section('Contact force and friction cone');
plot(contact, 'contact force, horizontal (ground on ball)', 'N', [0, 1].map((j) => curve(`F${axes[j]}`, S.contact_force.map((v) => v[j]), j)));
plot(contact, 'contact force, vertical', 'N', [curve('Fz', S.contact_force.map((v) => v[2]), 2), curve('weight m g', [data.weight, data.weight], 2, 'goal', [0, duration])]);
plot(contact, 'friction-cone margin μF_z − |F_xy|', 'N', [curve('margin', S.friction_margin, 0)], [{ name: 'cone', value: 0 }]);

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

// The filmstrip: the robot at six instants, side by side, like the paper's snapshot figures.
const strip = document.getElementById('filmstrip');
for (let i = 0; i < 6; ++i) {
  const t = (duration * i) / 5;
  const figure = document.createElement('figure');
  const img = document.createElement('img');
  img.src = replay.snapshot(t, 300, 240);
  img.alt = `the robot at t = ${t.toFixed(1)} s`;
  figure.appendChild(img);
  const caption = document.createElement('figcaption');
  caption.textContent = `t = ${t.toFixed(1)} s`;
  figure.appendChild(caption);
  strip.appendChild(figure);
}
show(0);
addSaveButton(document.getElementById('save-mcap'), data.mcap, data.task);
window.momentumReport = {
  show, time: () => now, duration, plots: describePlots, scene: replay.describe, visualPosition: replay.visualPosition,
};
