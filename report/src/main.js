// The page: reads the embedded run, builds the scene, the plots and the player, and keeps
// them on one row. URL hash: #t=SECONDS opens at that time; #selftest also writes what the
// browser test (test/browser.test.mjs) reads into <pre id="heavesim-selftest">.
import { readRun, rowAtTime, parseHash } from './data.js';
import { WaveSets } from './sea.js';
import { Plot, formatValue } from './plots.js';
import { Scene } from './scene.js';

const errors = [];
const originalError = console.error.bind(console);
console.error = (...args) => { errors.push(args.map(String).join(' ')); originalError(...args); showErrors(); };
window.addEventListener('error', (e) => { errors.push(String(e.message)); showErrors(); });
function showErrors() {
  document.body.dataset.errors = String(errors.length);
  const box = document.getElementById('errors');
  if (box) { box.hidden = false; box.textContent = errors.join('\n'); }
}

const DEG = 180 / Math.PI;
const COLOURS = ['#1f4e9c', '#d2691e', '#2e8b57', '#8b008b'];

// the plots of a run: what the run has of each (a passive run has no winch)
function plotSpecs(run) {
  const c = run.columns, L = run.data.limits, specs = [];
  const series = (list) => list.filter(([name]) => run.has(name))
    .map(([name, label, scale], k) => ({ label, colour: COLOURS[k],
      values: scale === 1 ? c[name] : Float32Array.from(c[name], (v) => v * scale) }));
  const limit = (value, label, scale = 1) => (value == null ? [] : [{ value: value * scale, label }]);
  specs.push({ title: 'rope tension', unit: 'kN', series: series([['rope_tension_N', 'T', 1e-3]]),
    limits: [...limit(L.slack_threshold_N, 'slack threshold', 1e-3), ...limit(L.mbl_N, 'MBL', 1e-3)] });
  specs.push({ title: 'heave', unit: 'm', series: series([['load_heave_m', 'load', 1], ['boom_tip_heave_m', 'boom tip', 1],
    ['load_error_m', 'compensation error', 1]]), limits: [] });
  specs.push({ title: 'swing', unit: 'deg', series: series([['alpha_rad', 'alpha', DEG], ['beta_rad', 'beta', DEG]]), limits: [] });
  const speed = L.speed_limit_mps;
  specs.push({ title: 'winch speed command', unit: 'm/s', series: series([['speed_command_mps', 'W', 1]]),
    limits: [...limit(speed, '+limit'), ...limit(speed == null ? null : -speed, '-limit')] });
  const current = L.current_limit_A;
  specs.push({ title: 'motor current', unit: 'A', series: series([['i_q_A', 'i_q', 1], ['i_d_A', 'i_d', 1]]),
    limits: [...limit(current, '+limit'), ...limit(current == null ? null : -current, '-limit')] });
  return specs.filter((s) => s.series.length > 0);
}

function header(run) {
  const d = run.data, s = d.summary, parts = [`${d.scenario.name}`, `controller ${d.scenario.controller}`, `seed ${d.scenario.seed}`];
  if (s.ce_percent != null) parts.push(`CE ${s.ce_percent.toFixed(1)} %`);
  if (s.tension_max_N != null) parts.push(`T max ${(s.tension_max_N / 1e3).toFixed(1)} kN`);
  if (s.daf != null) parts.push(`DAF ${s.daf.toFixed(2)}`);
  parts.push(`slack ${s.slack_events ?? 0}, snaps ${s.snap_loads ?? 0}`);
  document.getElementById('title').textContent = parts.join(' · ');
  document.title = `HeaveSim report: ${d.scenario.name}`;
  document.getElementById('rate').textContent = Number(d.rate_hz.toPrecision(4)).toString();
  if (d.status !== 'ok') {
    const banner = document.getElementById('failed');
    banner.hidden = false;
    banner.textContent = `This run did not finish (${d.status}): ${d.reason || 'no reason recorded'}. ` +
      'What is shown is its record up to the stop, not a result.';
  }
}

function main() {
  const data = JSON.parse(document.getElementById('heavesim-data').textContent);
  const run = readRun(data), time = run.time;
  header(run);
  const waves = new WaveSets(data.waves, run.rows);
  const scene = new Scene(document.getElementById('scene'), run, waves);
  const plots = plotSpecs(run).map((spec) => new Plot(document.getElementById('plots'), time, spec, data.events));

  const slider = document.getElementById('slider'), clock = document.getElementById('clock');
  slider.max = String(run.rows - 1);
  let row = 0, playing = false, playTime = 0, last = 0;
  function show(i) {
    row = Math.max(0, Math.min(run.rows - 1, i));
    slider.value = String(row);
    scene.show(row);
    let cursor = 0;
    for (const p of plots) cursor = p.cursor(row);
    clock.textContent = `t = ${time[row].toFixed(2)} s / ${time[run.rows - 1].toFixed(1)} s  ` +
      `T = ${formatValue(run.columns.rope_tension_N[row] / 1e3)} kN`;
    document.body.dataset.timeS = String(time[row]);
    document.body.dataset.row = String(row);
    document.body.dataset.cursorPx = cursor.toFixed(2);
  }
  slider.addEventListener('input', () => { show(Number(slider.value)); playTime = time[row]; });

  const play = document.getElementById('play'), speed = document.getElementById('speed');
  function tick(now) {
    if (!playing) return;
    playTime += ((now - last) / 1000) * Number(speed.value);
    last = now;
    if (playTime >= time[run.rows - 1]) { playTime = time[run.rows - 1]; playing = false; play.textContent = 'play'; }
    show(rowAtTime(time, playTime));
    if (playing) requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (playing) {
      if (row === run.rows - 1) playTime = time[0];
      last = performance.now();
      requestAnimationFrame(tick);
    }
  });

  // the events: a list of buttons that move the slider to each
  const list = document.getElementById('events');
  if (data.events.length === 0) list.textContent = 'no slack or snap events';
  for (const e of data.events) {
    const b = document.createElement('button');
    b.className = `event ${e.kind}`;
    b.textContent = e.kind === 'slack' ? `slack ${e.time_s.toFixed(2)} s (${e.duration_s.toFixed(2)} s)`
      : `snap ${e.time_s.toFixed(2)} s, peak ${(e.tension_N / 1e3).toFixed(1)} kN`;
    b.addEventListener('click', () => { playing = false; play.textContent = 'play'; show(rowAtTime(time, e.time_s)); playTime = time[row]; });
    list.append(b);
  }
  document.getElementById('plots').addEventListener('click', (ev) => {
    const p = plots.find((q) => q.box.contains(ev.target));
    if (!p) return;
    const x = ev.clientX - p.box.getBoundingClientRect().left;
    const t0 = time[0], t1 = time[run.rows - 1];
    show(rowAtTime(time, t0 + ((x - 54) / (p.w - 62)) * (t1 - t0)));
  });

  function layout() {
    const box = document.getElementById('scene-box');
    scene.resize(box.clientWidth, box.clientHeight);
    for (const p of plots) p.resize();
    show(row);
  }
  window.addEventListener('resize', layout);
  const hash = parseHash(location.hash);
  layout();
  show(hash.t !== undefined ? rowAtTime(time, Number(hash.t)) : 0);
  if (hash.selftest) selftest(run, waves);
  document.body.dataset.ready = '1';
  console.log(`heavesim-report: ready, ${run.rows} rows, ${data.events.length} events`);
}

// what the browser test compares with the run's CSV: decoded values at sampled rows, and
// the sea rebuilt at the hull against the run's wave_elevation_m
function selftest(run, waves) {
  const n = run.rows, picks = [0, Math.floor(n / 3), Math.floor((2 * n) / 3), n - 1];
  const rows = picks.map((i) => ({ row: i, csv_row: run.data.row_index[i],
    values: Object.fromEntries(Object.entries(run.columns).map(([k, v]) => [k, v[i]])) }));
  const sea = picks.map((i) => ({ row: i, js: waves.elevation(run.columns.hull_x_m[i], run.columns.hull_y_m[i], i, run.time[i]),
    csv: run.columns.wave_elevation_m[i] }));
  const out = document.createElement('pre');
  out.id = 'heavesim-selftest'; out.hidden = true;
  out.textContent = JSON.stringify({ rows, sea, events: run.data.events.length });
  document.body.append(out);
}

try { main(); } catch (e) { console.error(`heavesim-report: ${e.stack || e}`); }
