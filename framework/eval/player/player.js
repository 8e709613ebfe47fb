// The episode player of a hanav run folder (docs/simulation.md "Episode player"). Plain
// JavaScript, no libraries, nothing fetched: the run's files are embedded in the page as JSON
// columns (the hanav-data element, written by framework/eval/player.cpp) and decoded here. The page's state is kept in window.hanavPlayer and
// mirrored as JSON in the hanav-state element (the browser test reads it). URL hash options:
// #play[=SPEED] plays at once; #t=SECONDS starts there; #overlay=COSTMAP shows that costmap node; #bench draws every frame once and records
// the draw times (tests/browser/bench_player.sh).
'use strict';

const state = {ready: false, frame: 0, frames: 0, t: 0, playing: false, ended: false, speed: 1,
  errors: [], notes: [], robot_px: null, human_px: null, humans_shown: 0, bands_drawn: 0, load_ms: 0, load_parts_ms: null, drawn: 0, bench: null};
window.hanavPlayer = state;
window.addEventListener('error', (e) => { state.errors.push(String(e.message)); publishState(); });

function publishState() {
  const pre = document.getElementById('hanav-state');
  if (pre) pre.textContent = JSON.stringify(state);
}

// ---- the run's tables: whole numbers of 1/scale per numeric column (framework/eval/player.cpp) ----
function table(name) {
  const t = data.tables[name];
  if (!t) return null;
  const cols = {length: t.rows};
  for (const [key, values] of Object.entries(t.num)) {
    const scale = t.scale[key], out = new Float64Array(values.length);
    for (let i = 0; i < values.length; ++i) out[i] = values[i] / scale;
    cols[key] = out;
  }
  Object.assign(cols, t.text);
  return cols;
}

// Index of the last entry of the sorted array `a` that is <= t + 1e-9 (-1: none).
function lastAtOrBefore(a, t) {
  let lo = 0, hi = a.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (a[mid] <= t + 1e-9) lo = mid + 1; else hi = mid; }
  return lo - 1;
}

// [begin, end) runs of equal values of the sorted array `a`.
function groups(a) {
  const out = [];
  for (let i = 0; i < a.length;) {
    let j = i + 1;
    while (j < a.length && Math.abs(a[j] - a[i]) < 1e-9) ++j;
    out.push({t: a[i], begin: i, end: j});
    i = j;
  }
  return out;
}

// Viridis ramp (matplotlib's, 9 stops), as framework/eval/plots.cpp time_colour.
const VIRIDIS = [[68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141], [39, 173, 129],
  [92, 200, 99], [170, 220, 50], [253, 231, 37]];
function timeColour(f) {
  f = Math.min(1, Math.max(0, f)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(f)), u = f - i;
  const c = VIRIDIS[i].map((v, k) => Math.round(v + (VIRIDIS[i + 1][k] - v) * u));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}
const MODE_COLOUR = {SingleBand: '#1f77b4', DualBand: '#2ca02c', VelObs: '#ff7f0e', Backoff: '#d62728'};
const ROBOT = '#3949ab', ROBOT_FILL = 'rgba(57,73,171,0.25)';  // blue-violet: the robot
const HUMAN = '#e65100', HUMAN_FILL = 'rgba(230,81,0,0.18)', BANDED = '#b71c1c';  // oranges/reds: humans
// Hall's proxemic distances (The Hidden Dimension, 1966), m: intimate, personal, social.
const PROXEMICS = [['intimate', 0.45], ['personal', 1.2], ['social', 3.6]];

function niceStep(span, target) {
  const raw = span / Math.max(1, target);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw) return m * p;
  return 10 * p;
}
function fmt(v, d) { return Number.isFinite(v) ? v.toFixed(d) : '–'; }

// ---- data ----
const loadStart = performance.now();  // the page's HTML is parsed up to here
const data = JSON.parse(document.getElementById('hanav-data').textContent);
const run = data.run || {};
for (const m of data.missing) state.notes.push(m);
const steps = table('steps.csv');
const humans = table('humans.csv');
const timing = table('timing.csv');
const plans = table('plans.csv');
const globalPlan = table('global_plan.csv');
const costmapRows = table('costmaps.csv');
const events = table('events.csv');
const tablesDone = performance.now();
const N = steps ? steps.length : 0;
state.frames = N;
if (N === 0) state.notes.push('the run has no steps: nothing to play (it ended at t = 0 or steps.csv is missing)');

const humanGroups = humans ? groups(humans.t) : [];
const humanGroupTimes = humanGroups.map((g) => g.t);
const planGroups = plans ? groups(plans.t) : [];
const planGroupTimes = planGroups.map((g) => g.t);
const globalGroups = globalPlan ? groups(globalPlan.t) : [];
const globalGroupTimes = globalGroups.map((g) => g.t);
const cycleTimes = timing ? timing.t : [];
const costmaps = {};  // name -> [{t, geometry, png, image}]
if (costmapRows) {
  for (let i = 0; i < costmapRows.length; ++i) {
    const name = costmapRows.name[i];
    (costmaps[name] = costmaps[name] || []).push({t: costmapRows.t[i], ox: costmapRows.origin_x[i], oy: costmapRows.origin_y[i],
      res: costmapRows.resolution[i], sx: costmapRows.size_x[i], sy: costmapRows.size_y[i], png: costmapRows.png_base64[i], image: null});
  }
}
const planHorizon = plans && plans.length > 0 ? Math.max(1e-6, ...plans.knot_t.slice(0, 20000)) : 1;

// The minimum centre distance to any human per step, and the smallest human radius seen.
const minDistance = new Float64Array(N).fill(NaN);
let humanRadius = 0.3;
if (humans && N > 0) {
  let r = Infinity;
  for (let k = 0; k < N; ++k) {
    const g = humanGroups[lastAtOrBefore(humanGroupTimes, steps.t[k])];
    if (!g || Math.abs(g.t - steps.t[k]) > 1e-6) continue;
    let d = Infinity;
    for (let i = g.begin; i < g.end; ++i) {
      d = Math.min(d, Math.hypot(humans.x[i] - steps.x[k], humans.y[i] - steps.y[k]));
      r = Math.min(r, humans.radius[i]);
    }
    if (d < Infinity) minDistance[k] = d;
  }
  if (r < Infinity) humanRadius = r;
}
const robotRadius = Number.isFinite(run.robot_radius) ? run.robot_radius : 0.3;

// ---- the map view ----
const view = document.getElementById('view');
const ctx = view.getContext('2d');
const M = {left: 52, right: 12, top: 12, bottom: 40};  // px margins for the axes
let extent;
if (run.map) {
  extent = {x0: run.map.origin_x, y0: run.map.origin_y, x1: run.map.origin_x + run.map.size_x * run.map.resolution,
    y1: run.map.origin_y + run.map.size_y * run.map.resolution};
} else {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const add = (x, y) => { if (Number.isFinite(x) && Number.isFinite(y) && Math.abs(x) < 1e6 && Math.abs(y) < 1e6) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); } };
  for (let k = 0; k < N; ++k) add(steps.x[k], steps.y[k]);
  if (humans) for (let i = 0; i < humans.length; ++i) add(humans.x[i], humans.y[i]);
  if (run.start) add(run.start.x, run.start.y);
  if (run.goal) add(run.goal.x, run.goal.y);
  if (x0 === Infinity) { x0 = -5; y0 = -5; x1 = 5; y1 = 5; }
  extent = {x0: x0 - 1, y0: y0 - 1, x1: x1 + 1, y1: y1 + 1};
}
let zoom = {cx: (extent.x0 + extent.x1) / 2, cy: (extent.y0 + extent.y1) / 2,
  scale: Math.min((view.width - M.left - M.right) / (extent.x1 - extent.x0), (view.height - M.top - M.bottom) / (extent.y1 - extent.y0))};
const home = Object.assign({}, zoom);
const sx = (x) => M.left + (view.width - M.left - M.right) / 2 + (x - zoom.cx) * zoom.scale;
const sy = (y) => M.top + (view.height - M.top - M.bottom) / 2 - (y - zoom.cy) * zoom.scale;
const wx = (px) => zoom.cx + (px - M.left - (view.width - M.left - M.right) / 2) / zoom.scale;
const wy = (py) => zoom.cy - (py - M.top - (view.height - M.top - M.bottom) / 2) / zoom.scale;

let mapImage = null;
if (data.map_png) { mapImage = new Image(); mapImage.onload = () => draw(); mapImage.src = data.map_png; }

function drawImageAt(image, x0, y0, x1, y1) {
  ctx.drawImage(image, sx(x0), sy(y1), (x1 - x0) * zoom.scale, (y1 - y0) * zoom.scale);
}

function disc(x, y, r, stroke, fill, dashed) {
  ctx.beginPath();
  ctx.arc(sx(x), sy(y), Math.max(2, r * zoom.scale), 0, 2 * Math.PI);
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  ctx.setLineDash(dashed ? [4, 3] : []);
  ctx.strokeStyle = stroke; ctx.stroke(); ctx.setLineDash([]);
}
function heading(x, y, theta, length, colour) {
  ctx.beginPath(); ctx.moveTo(sx(x), sy(y));
  ctx.lineTo(sx(x + length * Math.cos(theta)), sy(y + length * Math.sin(theta)));
  ctx.strokeStyle = colour; ctx.lineWidth = 2; ctx.stroke(); ctx.lineWidth = 1;
}

function drawAxes() {
  ctx.save();
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, M.left, view.height); ctx.fillRect(0, view.height - M.bottom, view.width, M.bottom);
  ctx.fillStyle = '#333'; ctx.strokeStyle = '#999'; ctx.font = '11px sans-serif';
  const step = niceStep((view.width - M.left - M.right) / zoom.scale, 8);
  ctx.textAlign = 'center';
  for (let x = Math.ceil(wx(M.left) / step) * step; x <= wx(view.width - M.right); x += step) {
    ctx.beginPath(); ctx.moveTo(sx(x), view.height - M.bottom); ctx.lineTo(sx(x), view.height - M.bottom + 4); ctx.stroke();
    ctx.fillText(fmt(x, step < 1 ? 1 : 0), sx(x), view.height - M.bottom + 15);
  }
  ctx.fillText('x (m)', M.left + (view.width - M.left - M.right) / 2, view.height - 6);
  ctx.textAlign = 'right';
  for (let y = Math.ceil(wy(view.height - M.bottom) / step) * step; y <= wy(M.top); y += step) {
    ctx.beginPath(); ctx.moveTo(M.left - 4, sy(y)); ctx.lineTo(M.left, sy(y)); ctx.stroke();
    ctx.fillText(fmt(y, step < 1 ? 1 : 0), M.left - 6, sy(y) + 4);
  }
  ctx.save(); ctx.translate(12, M.top + (view.height - M.top - M.bottom) / 2); ctx.rotate(-Math.PI / 2);
  ctx.textAlign = 'center'; ctx.fillText('y (m)', 0, 0); ctx.restore();
  ctx.strokeRect(M.left, M.top, view.width - M.left - M.right, view.height - M.top - M.bottom);
  // scale bar, bottom right inside the map
  const bar = niceStep((view.width - M.left - M.right) / zoom.scale, 5);
  const bx = view.width - M.right - 12 - bar * zoom.scale, by = view.height - M.bottom - 12;
  ctx.fillStyle = 'rgba(255,255,255,0.8)'; ctx.fillRect(bx - 6, by - 16, bar * zoom.scale + 12, 22);
  ctx.strokeStyle = '#000'; ctx.lineWidth = 3;
  ctx.beginPath(); ctx.moveTo(bx, by); ctx.lineTo(bx + bar * zoom.scale, by); ctx.stroke(); ctx.lineWidth = 1;
  ctx.fillStyle = '#000'; ctx.textAlign = 'center'; ctx.fillText(bar + ' m', bx + bar * zoom.scale / 2, by - 5);
  ctx.restore();
}

const ui = {};
for (const id of ['play', 'back', 'forward', 'slider', 'speed', 'overlay', 'bands', 'global', 'trails', 'info', 'home'])
  ui[id] = document.getElementById(id);

function costmapAt(name, t) {
  const list = costmaps[name];
  if (!list) return null;
  const i = lastAtOrBefore(list.map((c) => c.t), t);
  const c = list[Math.max(0, i)];
  if (!c.image) { c.image = new Image(); c.image.onload = () => draw(); c.image.src = 'data:image/png;base64,' + c.png; }
  return c;
}

function drawMap(k) {
  const t = N > 0 ? steps.t[k] : 0;
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, view.width, view.height);
  ctx.save();
  ctx.beginPath(); ctx.rect(M.left, M.top, view.width - M.left - M.right, view.height - M.top - M.bottom); ctx.clip();
  if (mapImage && mapImage.complete && mapImage.naturalWidth > 0) drawImageAt(mapImage, extent.x0, extent.y0, extent.x1, extent.y1);
  const overlay = ui.overlay.value;
  if (overlay) {
    const c = costmapAt(overlay, t);
    if (c && c.image.complete && c.image.naturalWidth > 0) {
      ctx.globalAlpha = 0.7; ctx.globalCompositeOperation = 'multiply';
      drawImageAt(c.image, c.ox, c.oy, c.ox + c.sx * c.res, c.oy + c.sy * c.res);
      ctx.globalAlpha = 1; ctx.globalCompositeOperation = 'source-over';
    }
  }
  if (ui.global.checked && globalPlan) {
    const g = globalGroups[lastAtOrBefore(globalGroupTimes, t)];
    if (g) {
      ctx.beginPath();
      for (let i = g.begin; i < g.end; ++i) (i === g.begin ? ctx.moveTo : ctx.lineTo).call(ctx, sx(globalPlan.x[i]), sy(globalPlan.y[i]));
      ctx.strokeStyle = '#7cb342'; ctx.lineWidth = 2; ctx.setLineDash([6, 4]); ctx.stroke(); ctx.setLineDash([]); ctx.lineWidth = 1;
    }
  }
  if (ui.trails.checked && N > 0) {
    ctx.beginPath();
    for (let i = 0; i <= k; ++i) (i === 0 ? ctx.moveTo : ctx.lineTo).call(ctx, sx(steps.x[i]), sy(steps.y[i]));
    ctx.strokeStyle = ROBOT; ctx.globalAlpha = 0.5; ctx.stroke(); ctx.globalAlpha = 1;
  }
  if (run.start) { ctx.fillStyle = ROBOT; ctx.fillRect(sx(run.start.x) - 5, sy(run.start.y) - 5, 10, 10); }
  if (run.goal) {
    const gx = sx(run.goal.x), gy = sy(run.goal.y);
    ctx.strokeStyle = '#000'; ctx.lineWidth = 2.5;
    ctx.beginPath(); ctx.moveTo(gx - 7, gy - 7); ctx.lineTo(gx + 7, gy + 7); ctx.moveTo(gx + 7, gy - 7); ctx.lineTo(gx - 7, gy + 7); ctx.stroke();
    ctx.lineWidth = 1;
    disc(run.goal.x, run.goal.y, run.xy_goal_tolerance || 0.2, '#000', null, true);
  }
  const cycle = lastAtOrBefore(cycleTimes, t);
  const banded = new Set(cycle >= 0 && timing.banded[cycle] ? timing.banded[cycle].split(' ').map(Number) : []);
  // Humans: disc of their radius, heading, id and state; banded ones drawn darker and thicker.
  let shownHumans = 0;
  if (humans && N > 0) {
    const g = humanGroups[lastAtOrBefore(humanGroupTimes, t)];
    if (g && Math.abs(g.t - t) < 1e-6) {
      ctx.font = '11px sans-serif'; ctx.textAlign = 'left';
      for (let i = g.begin; i < g.end; ++i) {
        const id = humans.id[i], isBanded = banded.has(id);
        if (i === g.begin) state.human_px = {x: sx(humans.x[i]), y: sy(humans.y[i]), r: humans.radius[i] * zoom.scale};
        ctx.lineWidth = isBanded ? 2.5 : 1.2;
        disc(humans.x[i], humans.y[i], humans.radius[i], isBanded ? BANDED : HUMAN, HUMAN_FILL, false);
        ctx.lineWidth = 1;
        heading(humans.x[i], humans.y[i], humans.theta[i], humans.radius[i] * 1.6, isBanded ? BANDED : HUMAN);
        const moving = Math.hypot(humans.vx[i], humans.vy[i]) > 0.05;
        ctx.fillStyle = isBanded ? BANDED : '#6d3200';
        ctx.fillText(`${id}${isBanded ? ' banded' : moving ? '' : ' still'}`, sx(humans.x[i] + humans.radius[i]) + 3, sy(humans.y[i] + humans.radius[i]));
        ++shownHumans;
      }
    }
  }
  // The plans of the cycle: the robot's band as dots, human bands as squares, coloured by the time
  // each knot is planned for (as the CoHAN paper's figures).
  let bandCount = 0;
  if (ui.bands.checked && plans && cycle >= 0) {
    const g = planGroups[lastAtOrBefore(planGroupTimes, cycleTimes[cycle])];
    if (g && Math.abs(g.t - cycleTimes[cycle]) < 1e-6) {
      let lastBand = null;
      for (let i = g.begin; i < g.end; ++i) {
        const band = plans.band[i];
        if (band !== lastBand) { ++bandCount; lastBand = band; }
        ctx.fillStyle = timeColour(plans.knot_t[i] / planHorizon);
        const px = sx(plans.x[i]), py = sy(plans.y[i]);
        if (band === 0) { ctx.beginPath(); ctx.arc(px, py, 3, 0, 2 * Math.PI); ctx.fill(); }
        else ctx.fillRect(px - 3, py - 3, 6, 6);
      }
    }
  }
  if (N > 0) {
    state.robot_px = {x: sx(steps.x[k]), y: sy(steps.y[k]), r: robotRadius * zoom.scale};
    ctx.lineWidth = 2;
    disc(steps.x[k], steps.y[k], robotRadius, ROBOT, ROBOT_FILL, false);
    ctx.lineWidth = 1;
    heading(steps.x[k], steps.y[k], steps.theta[k], robotRadius * 1.8, ROBOT);
  }
  ctx.restore();
  drawAxes();
  return {cycle, banded, shownHumans, bandCount};
}

// ---- time series: signed speeds (actual solid, command dashed) and the minimum human distance ----
const series = document.getElementById('series');
const sctx = series.getContext('2d');
const SP = {left: 52, right: 12, top: 8, gap: 26, bottom: 26};
const tEnd = N > 0 ? Math.max(steps.t[N - 1], 1e-6) : 1;
const seriesPanels = [
  {title: 'forward speed vx (m/s)', lines: [['vx', ROBOT, []], ['cmd_vx', ROBOT, [4, 3]]]},
  {title: 'angular speed ω (rad/s)', lines: [['omega', '#6a1b9a', []], ['cmd_omega', '#6a1b9a', [4, 3]]]},
  {title: 'min distance to a human (m)', lines: [['dist', HUMAN, []]], range: [0, 5],
    marks: [['contact', robotRadius + humanRadius]].concat(PROXEMICS)}];
for (const p of seriesPanels) {
  if (p.range) continue;
  if (N === 0) { p.range = [-1, 1]; continue; }
  let lo = 0, hi = 0;
  for (const [key] of p.lines) for (let k = 0; k < N; ++k) { lo = Math.min(lo, steps[key][k]); hi = Math.max(hi, steps[key][k]); }
  const pad = Math.max(0.05, 0.1 * (hi - lo));
  p.range = [lo - pad, hi + pad];
}
const panelHeight = (series.height - SP.top - SP.bottom - SP.gap * (seriesPanels.length - 1)) / seriesPanels.length;
const tx = (t) => SP.left + (series.width - SP.left - SP.right) * t / tEnd;
let seriesBackground = null;

function drawSeriesBackground() {
  sctx.fillStyle = '#fff'; sctx.fillRect(0, 0, series.width, series.height);
  sctx.font = '11px sans-serif';
  seriesPanels.forEach((p, n) => {
    const top = SP.top + n * (panelHeight + SP.gap) + 12, h = panelHeight - 12;
    const py = (v) => top + h * (1 - (Math.min(p.range[1], Math.max(p.range[0], v)) - p.range[0]) / (p.range[1] - p.range[0]));
    sctx.fillStyle = '#333'; sctx.textAlign = 'left'; sctx.fillText(p.title, SP.left, top - 3);
    // mode bands behind the curves
    for (let k = 0; k + 1 < N; ++k) {
      sctx.fillStyle = MODE_COLOUR[steps.mode[k]] || '#999'; sctx.globalAlpha = 0.08;
      sctx.fillRect(tx(steps.t[k]), top, tx(steps.t[k + 1]) - tx(steps.t[k]) + 0.5, h);
    }
    sctx.globalAlpha = 1;
    sctx.strokeStyle = '#bbb'; sctx.strokeRect(SP.left, top, series.width - SP.left - SP.right, h);
    sctx.textAlign = 'right'; sctx.fillStyle = '#555';
    const step = niceStep(p.range[1] - p.range[0], 4);
    for (let v = Math.ceil(p.range[0] / step) * step; v <= p.range[1] + 1e-9; v += step) {
      sctx.fillText(fmt(v, step < 1 ? 1 : 0), SP.left - 4, py(v) + 4);
      if (Math.abs(v) < 1e-9) { sctx.strokeStyle = '#999'; sctx.beginPath(); sctx.moveTo(SP.left, py(0)); sctx.lineTo(series.width - SP.right, py(0)); sctx.stroke(); }
    }
    for (const [label, value] of p.marks || []) {
      sctx.strokeStyle = '#999'; sctx.setLineDash([2, 3]);
      sctx.beginPath(); sctx.moveTo(SP.left, py(value)); sctx.lineTo(series.width - SP.right, py(value)); sctx.stroke();
      sctx.setLineDash([]); sctx.textAlign = 'left'; sctx.fillStyle = '#777';
      sctx.fillText(label, series.width - SP.right - 52, py(value) - 2);
    }
    for (const [key, colour, dash] of p.lines) {
      const values = key === 'dist' ? minDistance : steps[key];
      sctx.strokeStyle = colour; sctx.setLineDash(dash); sctx.beginPath();
      let pen = false;
      for (let k = 0; k < N; ++k) {
        if (!Number.isFinite(values[k])) { pen = false; continue; }
        if (pen) sctx.lineTo(tx(steps.t[k]), py(values[k])); else sctx.moveTo(tx(steps.t[k]), py(values[k]));
        pen = true;
      }
      sctx.stroke(); sctx.setLineDash([]);
    }
  });
  // events as lines across the panels: contacts red, the end black, planner events brown
  if (events) {
    for (let i = 0; i < events.length; ++i) {
      const e = events.event[i];
      if (e === 'mode' || e === 'human_goal') continue;  // modes are the shading; crowds reach goals often
      sctx.strokeStyle = e === 'contact' ? '#c62828' : e === 'end' ? '#000' : '#8a5a00';
      sctx.beginPath(); sctx.moveTo(tx(events.t[i]), SP.top); sctx.lineTo(tx(events.t[i]), series.height - SP.bottom); sctx.stroke();
    }
  }
  sctx.fillStyle = '#333'; sctx.textAlign = 'center';
  const step = niceStep(tEnd, 10);
  for (let t = 0; t <= tEnd + 1e-9; t += step) sctx.fillText(fmt(t, step < 1 ? 1 : 0), tx(t), series.height - SP.bottom + 13);
  sctx.fillText('t (s)', SP.left + (series.width - SP.left - SP.right) / 2, series.height - 2);
  seriesBackground = sctx.getImageData(0, 0, series.width, series.height);
}

function drawSeries(k) {
  if (!seriesBackground) drawSeriesBackground();
  sctx.putImageData(seriesBackground, 0, 0);
  if (N === 0) return;
  sctx.strokeStyle = '#000'; sctx.lineWidth = 1.5;
  sctx.beginPath(); sctx.moveTo(tx(steps.t[k]), SP.top); sctx.lineTo(tx(steps.t[k]), series.height - SP.bottom); sctx.stroke();
  sctx.lineWidth = 1;
}

// ---- the side panel ----
function row(name, value) { return `<tr><td>${name}</td><td>${value}</td></tr>`; }
function esc(s) { return String(s).replace(/[&<>"']/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'}[c])); }

function drawInfo(k, seen) {
  if (N === 0) { ui.info.innerHTML = row('t', '–'); return; }
  const c = seen.cycle;
  let html = row('t', `${fmt(steps.t[k], 2)} s of ${fmt(tEnd, 2)} s (step ${k + 1}/${N})`);
  html += row('mode', `<span style="color:${MODE_COLOUR[steps.mode[k]] || '#000'}">■</span> ${esc(steps.mode[k])}`);
  html += row('command', `vx ${fmt(steps.cmd_vx[k], 2)} m/s, vy ${fmt(steps.cmd_vy[k], 2)} m/s, ω ${fmt(steps.cmd_omega[k], 2)} rad/s`);
  html += row('actual', `vx ${fmt(steps.vx[k], 2)} m/s, vy ${fmt(steps.vy[k], 2)} m/s, ω ${fmt(steps.omega[k], 2)} rad/s`);
  html += row('robot', `x ${fmt(steps.x[k], 2)}, y ${fmt(steps.y[k], 2)}, θ ${fmt(steps.theta[k], 2)}`);
  html += row('nearest human', Number.isFinite(minDistance[k]) ? `${fmt(minDistance[k], 2)} m (centres)` : '–');
  html += row('humans shown', String(seen.shownHumans));
  if (c >= 0) {
    html += row('cycle', `at ${fmt(timing.t[c], 2)} s: ${esc(timing.status[c])}, ${timing.solver_iterations[c]} iterations, ${fmt(timing.cycle_ms[c], 1)} ms`);
    html += row('banded humans', seen.banded.size > 0 ? esc(timing.banded[c]) : 'none');
    html += row('bands drawn', String(seen.bandCount));
    if (timing.reason[c]) html += row('policy', esc(timing.reason[c]));
  }
  ui.info.innerHTML = html;
}

// ---- playback ----
function draw() {
  const k = Math.min(Math.max(0, state.frame), Math.max(0, N - 1));
  const seen = drawMap(k);
  drawSeries(k);
  drawInfo(k, seen);
  ui.slider.value = String(k);
  state.t = N > 0 ? steps.t[k] : 0;
  state.ended = N === 0 || k === N - 1;
  state.humans_shown = seen.shownHumans;
  state.bands_drawn = seen.bandCount;
  ++state.drawn;
  publishState();
}

function seek(k) { state.frame = Math.min(Math.max(0, k), Math.max(0, N - 1)); draw(); }
function seekTime(t) { if (N > 0) seek(Math.max(0, lastAtOrBefore(steps.t, t))); }

let timer = null, clock = 0, lastTick = 0;
function tick() {
  const now = performance.now();
  clock += (now - lastTick) / 1000 * state.speed;
  lastTick = now;
  seekTime(clock);
  if (state.ended) pause(); else timer = setTimeout(tick, 1000 / 30);
}
function play() {
  if (N === 0) return;
  if (state.ended) state.frame = 0;
  clock = steps.t[state.frame];
  lastTick = performance.now();
  state.playing = true; ui.play.textContent = '⏸';
  timer = setTimeout(tick, 1000 / 30);
  publishState();
}
function pause() {
  if (timer) clearTimeout(timer);
  timer = null; state.playing = false; ui.play.textContent = '▶';
  publishState();
}

ui.slider.max = String(Math.max(0, N - 1));
ui.play.onclick = () => (state.playing ? pause() : play());
ui.back.onclick = () => { pause(); seek(state.frame - 1); };
ui.forward.onclick = () => { pause(); seek(state.frame + 1); };
ui.slider.oninput = () => { pause(); seek(Number(ui.slider.value)); };
ui.speed.onchange = () => { state.speed = Number(ui.speed.value); if (state.playing) { clock = state.t; lastTick = performance.now(); } };
for (const id of ['overlay', 'bands', 'global', 'trails']) ui[id].onchange = () => draw();
ui.home.onclick = () => { zoom = Object.assign({}, home); draw(); };
for (const name of Object.keys(costmaps)) {
  const o = document.createElement('option'); o.value = name; o.textContent = 'costmap: ' + name; ui.overlay.appendChild(o);
}
document.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;  // their own keys
  if (e.key === ' ') { e.preventDefault(); ui.play.onclick(); }
  else if (e.key === 'ArrowLeft') ui.back.onclick();
  else if (e.key === 'ArrowRight') ui.forward.onclick();
});
series.onclick = (e) => {
  const r = series.getBoundingClientRect();
  seekTime((e.clientX - r.left - SP.left) / (series.width - SP.left - SP.right) * tEnd);
};
// Zoom with the wheel around the pointer, pan by dragging.
view.onwheel = (e) => {
  e.preventDefault();
  const r = view.getBoundingClientRect(), px = e.clientX - r.left, py = e.clientY - r.top;
  const x = wx(px), y = wy(py);
  // Between 1/50 and 1000 times the whole-map scale (beyond, axis steps vanish in rounding).
  const f = Math.min(Math.max(zoom.scale * (e.deltaY < 0 ? 1.25 : 0.8), home.scale / 50), home.scale * 1000) / zoom.scale;
  zoom.scale *= f; zoom.cx = x - (x - zoom.cx) / f; zoom.cy = y - (y - zoom.cy) / f;
  draw();
};
let drag = null;
view.onmousedown = (e) => { drag = {x: e.clientX, y: e.clientY, cx: zoom.cx, cy: zoom.cy}; };
window.onmouseup = () => { drag = null; };
view.onmousemove = (e) => {
  if (!drag) return;
  zoom.cx = drag.cx - (e.clientX - drag.x) / zoom.scale; zoom.cy = drag.cy + (e.clientY - drag.y) / zoom.scale;
  draw();
};

// The header: what ran and how it ended, and what the page could not show.
document.getElementById('outcome').innerHTML = data.outcome_html;
document.getElementById('notes').innerHTML = state.notes.map((n) => `<p class="note">⚠ ${esc(n)}</p>`).join('');
const legend = [['robot', ROBOT], ['human', HUMAN], ['banded human', BANDED], ['global path', '#7cb342']];
const modesPresent = N > 0 ? [...new Set(steps.mode)] : [];
document.getElementById('legend').innerHTML = legend.map(([n, c]) => `<span><span class="swatch" style="background:${c}"></span>${n}</span>`).join('') +
  modesPresent.map((m) => `<span><span class="swatch" style="background:${MODE_COLOUR[m] || '#999'};opacity:0.5"></span>${esc(m)}</span>`).join('') +
  `<span>plans: time ahead 0 s <span class="swatch" style="background:${timeColour(0)}"></span>→<span class="swatch" style="background:${timeColour(1)}"></span> ${fmt(planHorizon, 1)} s (robot ●, humans ■)</span>`;

const options = new URLSearchParams(location.hash.slice(1).replace(/[;&]/g, '&'));
if (options.has('overlay') && costmaps[options.get('overlay')]) ui.overlay.value = options.get('overlay');
const firstDraw = performance.now();
if (options.has('t')) seekTime(Number(options.get('t'))); else seek(0);
state.load_ms = performance.now();
const rect = (el) => { const r = el.getBoundingClientRect(); return {left: r.left, top: r.top, right: r.right, bottom: r.bottom}; };
state.view_rect = rect(view);
state.series_rect = rect(series);
state.load_parts_ms = {html: loadStart, parse: tablesDone - loadStart, prepare: firstDraw - tablesDone,
  first_draw: state.load_ms - firstDraw};
state.ready = true;
if (options.has('bench')) {
  // Every frame drawn once, in order: the time each draw takes (what bounds the frame rate).
  const times = [];
  for (let k = 0; k < N; ++k) { const t0 = performance.now(); seek(k); times.push(performance.now() - t0); }
  times.sort((a, b) => a - b);
  const mean = times.reduce((a, b) => a + b, 0) / Math.max(1, times.length);
  state.bench = {frames: times.length, mean_ms: mean, p95_ms: times[Math.floor(0.95 * (times.length - 1))] || 0,
    max_ms: times[times.length - 1] || 0, fps_bound: mean > 0 ? 1000 / mean : 0};
  seek(0);
}
publishState();
if (options.has('play')) {
  const speed = Number(options.get('play'));
  if (Number.isFinite(speed) && speed > 0) { state.speed = speed; ui.speed.value = String(speed); }
  play();
}
