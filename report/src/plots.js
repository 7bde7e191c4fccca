// The report's time plots: uPlot (npm), bundled into the page, so that it stays one file that opens
// offline. Every plot shares one time axis [0, duration]: hovering one shows the values of all at
// that time, dragging across one zooms all of them (double-click: back), and the replay's time is a
// dashed cursor line in each.
import uPlot from 'uplot';
import uPlotCss from 'uplot/dist/uPlot.min.css';  // as text (esbuild --loader:.css=text)

const style = document.createElement('style');
style.textContent = uPlotCss;
document.head.appendChild(style);

// One colour per quantity; its goal, executed and limit curves take the same colour (dashed, dotted).
export const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];
export const LIMIT_COLOR = '#b00020';

const plots = [];
let zooming = false;

// Every plot takes the time range the user zoomed one of them to.
function syncZoom(u) {
  if (zooming) return;
  zooming = true;
  const { min, max } = u.scales.x;
  for (const p of plots) if (p.u !== u) p.u.setScale('x', { min, max });
  zooming = false;
}

// The replay's time as a dashed vertical line.
function timeCursor(plot) {
  return {
    hooks: {
      draw: (u) => {
        if (plot.time === null) return;
        const x = u.valToPos(plot.time, 'x', true);
        const { top, height } = u.bbox;
        u.ctx.save();
        u.ctx.strokeStyle = '#444';
        u.ctx.setLineDash([3, 3]);
        u.ctx.beginPath();
        u.ctx.moveTo(x, top);
        u.ctx.lineTo(x, top + height);
        u.ctx.stroke();
        u.ctx.restore();
      },
    },
  };
}

// The values of every series at the plot's own time grid (uPlot wants one x array): series sampled
// elsewhere (goals, executed motion) are interpolated linearly, and null outside their range.
function resample(times, s) {
  return times.map((t) => {
    if (t < s.t[0] - 1e-9 || t > s.t[s.t.length - 1] + 1e-9) return null;
    let k = 0;
    while (k + 1 < s.t.length - 1 && s.t[k + 1] < t) ++k;
    if (s.t.length === 1) return s.values[0];
    const a = s.t[k], b = s.t[k + 1];
    const w = b > a ? Math.min(Math.max((t - a) / (b - a), 0), 1) : 0;
    const va = s.values[k], vb = s.values[k + 1];
    return va === null || vb === null ? null : va + w * (vb - va);
  });
}

// series: [{name, t, values, color, style: 'solid' | 'goal' | 'executed' | 'limit' | 'replan'}].
// options: {duration, limits: [{name, value}], width, height}.
export function linePlot(parent, title, yLabel, series, options) {
  const figure = document.createElement('figure');
  figure.className = 'plot';
  parent.appendChild(figure);
  const times = Array.from(new Set(series.flatMap((s) => s.t))).sort((a, b) => a - b);
  const all = series.map((s) => ({ ...s, values: s.t === times ? s.values : resample(times, s) }));
  for (const l of options.limits || []) {
    all.push({ name: l.name, values: times.map(() => l.value), color: LIMIT_COLOR, style: 'limit' });
  }
  const dash = { solid: [], goal: [8, 4], executed: [2, 3], limit: [5, 3], replan: [10, 2, 2, 2] };
  const plot = { title, yLabel, xLabel: 't (s)', time: null, series: all.map((s) => s.name), u: null };
  plot.u = new uPlot({
    title,
    width: options.width || 440,
    height: options.height || 250,
    plugins: [timeCursor(plot)],
    cursor: { sync: { key: 'momentum-time', setSeries: false }, drag: { x: true, y: false } },
    scales: { x: { time: false, min: 0, max: options.duration } },
    axes: [
      { label: 't (s)', size: 36, labelSize: 16 },
      { label: yLabel, size: 58, labelSize: 18 },
    ],
    hooks: { setScale: [(u, key) => { if (key === 'x') syncZoom(u); }] },
    series: [
      { label: 't (s)', value: (u, v) => (v === null ? '–' : v.toFixed(2)) },
      ...all.map((s, i) => ({
        label: s.name,
        stroke: s.color || COLORS[i % COLORS.length],
        width: s.style === 'limit' || s.style === 'replan' ? 1 : 1.6,
        dash: dash[s.style || 'solid'],
        spanGaps: false,
        value: (u, v) => (v === null ? '–' : Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3)),
      })),
    ],
  }, [times, ...all.map((s) => s.values)], figure);
  plot.setCursor = (t) => {
    plot.time = t;
    plot.u.redraw(false, false);
  };
  plots.push(plot);
  return plot;
}

// What the page shows, for its test: each plot's title, axis labels, series and point counts.
export function describePlots() {
  return plots.map((p) => ({
    title: p.title,
    xLabel: p.u.axes[0].label,
    yLabel: p.u.axes[1].label,
    series: p.series,
    colors: p.u.series.slice(1).map((x) => x._stroke ?? x.stroke),
    points: p.u.data.slice(1).reduce((n, v) => n + v.filter((x) => x !== null && x !== undefined).length, 0),
    xRange: [p.u.scales.x.min, p.u.scales.x.max],
  }));
}
