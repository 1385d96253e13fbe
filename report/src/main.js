// The page: reads the embedded run (or a compare directory's runs), builds the scene, the
// plots and the player, and keeps them on one row; a campaign's page is its maps
// (campaign_page.js). URL hash: #t=SECONDS opens at that time,
// #run=I a compare page's I-th run; #selftest also writes what the browser test
// (test/browser/report.test.mjs) reads into <pre id="heavesim-selftest">.
import { readRun, rowAtTime, parseHash } from './data.js';
import { WaveSets } from './sea.js';
import { Plot, formatValue } from './plots.js';
import { Scene } from './scene.js';
import { campaignPage } from './campaign_page.js';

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

function header(run, prefix = '') {
  const d = run.data, s = d.summary, parts = [`${d.scenario.name}`, `controller ${d.scenario.controller}`, `seed ${d.scenario.seed}`];
  // a run that stopped has no result: its statistics are not shown as one
  if (d.status === 'ok') {
    if (s.ce_percent != null) parts.push(`CE ${s.ce_percent.toFixed(1)} %`);
    if (s.tension_max_N != null) parts.push(`T max ${(s.tension_max_N / 1e3).toFixed(1)} kN`);
    if (s.daf != null) parts.push(`DAF ${s.daf.toFixed(2)}`);
    parts.push(`slack ${s.slack_events ?? 0}, snaps ${s.snap_loads ?? 0}`);
  } else {
    parts.push(d.status);
  }
  document.getElementById('title').textContent = prefix + parts.join(' · ');
  document.title = `HeaveSim report: ${d.scenario.name}`;
  document.getElementById('rate').textContent = Number(d.rate_hz.toPrecision(4)).toString();
  const banner = document.getElementById('failed');
  banner.hidden = d.status === 'ok';
  banner.textContent = d.status === 'ok' ? '' : `This run did not finish (${d.status}): ${d.reason || 'no reason recorded'}. ` +
    'What is shown is its record up to the stop, not a result.';
}

// One run on the page: its scene, plots and events, shown row by row. dispose() frees the
// WebGL context, so a compare page can switch runs without running out of them.
function mountRun(data) {
  const run = readRun(data), time = run.time;
  const box = document.getElementById('scene-box');
  const canvas = document.createElement('canvas');
  canvas.id = 'scene';
  box.replaceChildren(canvas);
  const plotBox = document.getElementById('plots');
  plotBox.replaceChildren();
  const waves = new WaveSets(data.waves, run.rows);
  const scene = new Scene(canvas, run, waves);
  const plots = plotSpecs(run).map((spec) => new Plot(plotBox, time, spec, data.events));
  const view = { run, waves, time, rows: run.rows, row: 0 };
  view.show = (i) => {
    const row = Math.max(0, Math.min(run.rows - 1, i));
    view.row = row;
    scene.show(row);
    let cursor = 0;
    for (const p of plots) cursor = p.cursor(row);
    document.getElementById('clock').textContent = `t = ${time[row].toFixed(2)} s / ${time[run.rows - 1].toFixed(1)} s  ` +
      `T = ${formatValue(run.columns.rope_tension_N[row] / 1e3)} kN`;
    document.body.dataset.timeS = String(time[row]);
    document.body.dataset.row = String(row);
    document.body.dataset.cursorPx = cursor.toFixed(2);
    return row;
  };
  view.layout = () => {
    scene.resize(box.clientWidth, box.clientHeight);
    for (const p of plots) p.resize();
  };
  view.plotAt = (target, clientX) => {
    const p = plots.find((q) => q.box.contains(target));
    if (!p) return null;
    const x = clientX - p.box.getBoundingClientRect().left;
    const t0 = time[0], t1 = time[run.rows - 1];
    return rowAtTime(time, t0 + ((x - 54) / (p.w - 62)) * (t1 - t0));
  };
  view.dispose = () => {
    scene.renderer.dispose();
    scene.renderer.forceContextLoss();
  };
  return view;
}

// The player: the slider, play and pause, the events' buttons, clicks on the plots; all on
// the view in `current`.
function player(current, onEvent) {
  const slider = document.getElementById('slider');
  const play = document.getElementById('play'), speed = document.getElementById('speed');
  let playing = false, playTime = 0, last = 0;
  const state = {
    show(i) { const row = current.view.show(i); slider.value = String(row); playTime = current.view.time[row]; },
    stop() { playing = false; play.textContent = 'play'; },
    reset() {
      const v = current.view;
      slider.max = String(v.rows - 1);
      const list = document.getElementById('events');
      list.replaceChildren();
      const events = v.run.data.events;
      if (events.length === 0) list.textContent = 'no slack or snap events';
      for (const e of events) {
        const b = document.createElement('button');
        b.className = `event ${e.kind}`;
        b.textContent = e.kind === 'slack' ? `slack ${e.time_s.toFixed(2)} s (${e.duration_s.toFixed(2)} s)`
          : `snap ${e.time_s.toFixed(2)} s, peak ${(e.tension_N / 1e3).toFixed(1)} kN`;
        b.addEventListener('click', () => { state.stop(); state.show(rowAtTime(v.time, e.time_s)); onEvent?.(e); });
        list.append(b);
      }
    },
  };
  slider.addEventListener('input', () => state.show(Number(slider.value)));
  function tick(now) {
    if (!playing) return;
    const v = current.view, end = v.time[v.rows - 1];
    const t = playTime + ((now - last) / 1000) * Number(speed.value);
    last = now;
    state.show(rowAtTime(v.time, Math.min(t, end)));
    playTime = Math.min(t, end);
    if (t >= end) state.stop();
    if (playing) requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (!playing) return;
    const v = current.view;
    if (current.view.row === v.rows - 1) playTime = v.time[0];
    last = performance.now();
    requestAnimationFrame(tick);
  });
  document.getElementById('plots').addEventListener('click', (ev) => {
    const row = current.view.plotAt(ev.target, ev.clientX);
    if (row !== null) state.show(row);
  });
  return state;
}

// A compare directory's page: the CE table (scenario x controller; a cell selects its run)
// and a selector over the runs.
function compareTable(data, select) {
  const table = document.getElementById('compare');
  table.hidden = false;
  const controllers = [...new Set(data.table.map((r) => r.controller))];
  const scenarios = [...new Set(data.table.map((r) => r.scenario))];
  const head = document.createElement('tr');
  head.append(...['scenario', ...controllers].map((c) => Object.assign(document.createElement('th'), { textContent: c })));
  const rows = [head];
  for (const s of scenarios) {
    const tr = document.createElement('tr');
    tr.append(Object.assign(document.createElement('th'), { textContent: s }));
    for (const c of controllers) {
      const row = data.table.find((r) => r.scenario === s && r.controller === c);
      const td = document.createElement('td');
      const index = data.runs.findIndex((r) => r.scenario === s && r.controller === c);
      // a failed run has no CE: its status stands in the cell, never a number
      td.textContent = !row ? '' : row.status !== 'ok' ? row.status : row.ce_percent != null ? `${row.ce_percent.toFixed(1)} %` : 'ok';
      if (row && row.status !== 'ok') td.className = 'failed';
      if (index >= 0) { td.classList.add('run'); td.dataset.run = String(index); td.addEventListener('click', () => select(index)); }
      tr.append(td);
    }
    rows.push(tr);
  }
  table.querySelector('table').replaceChildren(...rows);
  const picker = document.getElementById('run');
  picker.hidden = false;
  picker.replaceChildren(...data.runs.map((r, i) => Object.assign(document.createElement('option'),
    { value: String(i), textContent: `${r.scenario} / ${r.controller}` })));
  picker.addEventListener('change', () => select(Number(picker.value)));
}

function main() {
  const data = JSON.parse(document.getElementById('heavesim-data').textContent);
  if (data.kind === 'campaign') {
    if (data.format !== 'heavesim-campaign-1') throw new Error(`unknown campaign format ${data.format}`);
    campaignPage(data);
    return;
  }
  const hash = parseHash(location.hash);
  const current = { view: null };
  const controls = player(current);
  const open = (runData, prefix) => {
    const t = current.view ? current.view.time[current.view.row] : hash.t !== undefined ? Number(hash.t) : 0;
    current.view?.dispose();
    current.view = mountRun(runData);
    header(current.view.run, prefix);
    controls.stop();
    controls.reset();
    current.view.layout();
    controls.show(rowAtTime(current.view.time, t));
  };
  if (data.kind === 'compare') {
    if (data.runs.length === 0) throw new Error('a compare report with no run');
    const select = (i) => {
      document.getElementById('run').value = String(i);
      document.body.dataset.run = String(i);
      for (const td of document.querySelectorAll('#compare td.run')) td.classList.toggle('selected', td.dataset.run === String(i));
      open(data.runs[i].data, 'compare: ');
    };
    compareTable(data, select);
    select(Number(hash.run ?? 0));
  } else {
    open(data, '');
  }
  window.addEventListener('resize', () => { current.view.layout(); controls.show(current.view.row); });
  if (hash.selftest) selftest(current.view.run, current.view.waves);
  document.body.dataset.ready = '1';
  console.log(`heavesim-report: ready, ${current.view.rows} rows, ${current.view.run.data.events.length} events`);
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
