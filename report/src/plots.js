// Small SVG line plots: no plotting library, so that the report stays one self-contained file.
const SVG = 'http://www.w3.org/2000/svg';
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function niceRange(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) {
    if (Number.isFinite(v)) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  }
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}

// series: [{name, t, values, dashed, color}]; the cursor line follows setCursor(t).
export function linePlot(parent, title, yLabel, series) {
  const W = 440, H = 230, L = 56, R = 10, T = 24, B = 34;
  const figure = document.createElement('figure');
  figure.className = 'plot';
  parent.appendChild(figure);
  const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, width: W, height: H, 'data-title': title }, figure);
  el('text', { x: L, y: 16, class: 'title' }, svg).textContent = title;
  const allT = series.flatMap((s) => s.t);
  const [t0, t1] = niceRange(allT);
  const [y0, y1] = niceRange(series.flatMap((s) => s.values));
  const x = (t) => L + ((t - t0) / (t1 - t0)) * (W - L - R);
  const y = (v) => T + (1 - (v - y0) / (y1 - y0)) * (H - T - B);
  el('rect', { x: L, y: T, width: W - L - R, height: H - T - B, class: 'frame' }, svg);
  for (let i = 0; i <= 4; ++i) {
    const v = y0 + ((y1 - y0) * i) / 4;
    el('line', { x1: L, x2: W - R, y1: y(v), y2: y(v), class: 'grid' }, svg);
    el('text', { x: L - 4, y: y(v) + 4, class: 'tick', 'text-anchor': 'end' }, svg).textContent = v.toPrecision(3);
    const tv = t0 + ((t1 - t0) * i) / 4;
    el('text', { x: x(tv), y: H - B + 14, class: 'tick', 'text-anchor': 'middle' }, svg).textContent = tv.toFixed(1);
  }
  el('text', { x: (L + W - R) / 2, y: H - 4, class: 'label', 'text-anchor': 'middle' }, svg).textContent = 't (s)';
  el('text', { x: 12, y: (T + H - B) / 2, class: 'label', transform: `rotate(-90 12 ${(T + H - B) / 2})`, 'text-anchor': 'middle' }, svg).textContent = yLabel;
  series.forEach((s, i) => {
    const color = s.color || COLORS[i % COLORS.length];
    const d = s.t.map((t, k) => `${k ? 'L' : 'M'}${x(t).toFixed(1)},${y(s.values[k]).toFixed(1)}`).join('');
    el('path', { d, class: 'series', stroke: color, 'stroke-dasharray': s.dashed ? '5 3' : 'none' }, svg);
  });
  const legend = document.createElement('div');
  legend.className = 'legend';
  series.forEach((s, i) => {
    const item = document.createElement('span');
    item.innerHTML = `<i style="border-color:${s.color || COLORS[i % COLORS.length]};border-style:${s.dashed ? 'dashed' : 'solid'}"></i>${s.name}`;
    legend.appendChild(item);
  });
  figure.appendChild(legend);
  const cursor = el('line', { x1: x(t0), x2: x(t0), y1: T, y2: H - B, class: 'cursor' }, svg);
  return { setCursor: (t) => { cursor.setAttribute('x1', x(t)); cursor.setAttribute('x2', x(t)); } };
}
