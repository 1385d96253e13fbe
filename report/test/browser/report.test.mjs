// `heavesim report` in a real browser: a short lift through the splash zone (slack and snap
// events in its first 20 s) is run, its report opened from the file system in headless
// Chromium, and the page checked: no console error or exception, nothing fetched but the
// file itself, the scene drawn and moved between two slider positions (pixel statistics of
// the screenshots), the plots' cursor at the slider's time, an event's button moving the
// slider to it, and the embedded numbers equal to timeseries.csv at sampled rows.
// Needs HEAVESIM_BINARY (ctest sets it, label `browser`); HEAVESIM_REPORT_SCREENSHOT=FILE
// also keeps the second screenshot (docs/report.png is made so: docs/report.md).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, statSync, copyFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch } from './cdp.mjs';
import { decodePng, regionStats, changedFraction, columnMatches } from './png.mjs';

const binary = process.env.HEAVESIM_BINARY;
// scenarios/splash_zone/lower_through_splash_zone.yaml's lift, written out, 20 s
const scenario = `
name: report_browser_test
duration_s: 20
seed: 1
sea: {model: jonswap, hs_m: 2, tp_s: 8, gamma: 3.3, components: 32, spreading_s: 0, directions: 1, heading_deg: 45}
payload: {mass_kg: 5000, shape: box, size_m: [1.5, 1.5, 1.2], hydrodynamics: true}
rope: {length_m: 29.5, speed_mps: 0.25, axial_stiffness_N: 1.2e7, mbl_N: 1.786e5}
drive:
  winch: {gear_ratio: 160}
  speed_loop: {design_payload_kg: 5000}
control: {controller: mptp, speed_cap_mps: 0.4}
predict: {mode: oracle}
`;

let dir, browser, html, csv;
const shots = {};

function readCsv(path) {
  const [head, ...lines] = readFileSync(path, 'utf8').trim().split('\n');
  const names = head.split(',');
  return { names, rows: lines.map((l) => l.split(',').map(Number)) };
}

before(async () => {
  assert.ok(binary, 'HEAVESIM_BINARY: the heavesim program to test');
  dir = mkdtempSync(join(tmpdir(), 'heavesim-report-'));
  writeFileSync(join(dir, 'lift.yaml'), scenario);
  execFileSync(binary, ['run', join(dir, 'lift.yaml'), '--out', join(dir, 'run')], { stdio: 'ignore' });
  html = join(dir, 'lift.html');
  execFileSync(binary, ['report', join(dir, 'run'), '--out', html], { stdio: 'ignore' });
  csv = readCsv(join(dir, 'run', 'timeseries.csv'));
  browser = await launch({ width: 1280, height: 800 });
  await browser.navigate(`${pathToFileURL(html).href}#t=2&selftest`);
  await browser.waitFor("document.body.dataset.ready === '1'");
  shots.first = decodePng(await browser.screenshot());
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});


test('the page opens with no console error, no exception, nothing fetched', async () => {
  const errors = browser.console.filter((m) => m.type === 'error' || m.type === 'assert');
  assert.deepEqual(errors, []);
  assert.deepEqual(browser.exceptions.map((e) => e.exception?.description ?? e.text), []);
  assert.ok(browser.console.some((m) => /heavesim-report: ready/.test(m.text)), 'the ready line is read from the console');
  assert.ok(browser.requests.length >= 1);
  assert.deepEqual(browser.requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:')), []);
  assert.equal(await browser.evaluate("document.body.dataset.errors ?? '0'"), '0');
});

test('the report is one file, well under the 10 MB budget of a 600 s run', () => {
  const bytes = statSync(html).size;
  assert.ok(bytes > 300e3 && bytes < 2e6, `${bytes} bytes`);
});

test('the scene is drawn, and moves with the slider; the cursor follows', async () => {
  const box = await browser.evaluate("(() => { const r = document.getElementById('scene-box').getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom].map(Math.round); })()");
  const [x0, y0, x1, y1] = box;
  const drawn = regionStats(shots.first, x0, y0, x1, y1);
  assert.ok(drawn.std > 10, `the scene is not one flat colour: luminance std ${drawn.std}`);
  const firstCursor = Number(await browser.evaluate('document.body.dataset.cursorPx'));

  // the slider moved as a user moves it: its value set, then an input event
  const row = await browser.evaluate(`(() => { const s = document.getElementById('slider');
    s.value = String(Math.round(0.75 * Number(s.max))); s.dispatchEvent(new Event('input')); return Number(s.value); })()`);
  const t = Number(await browser.evaluate('document.body.dataset.timeS'));
  shots.second = decodePng(await browser.screenshot());
  if (process.env.HEAVESIM_REPORT_SCREENSHOT) writeFileSync(process.env.HEAVESIM_REPORT_SCREENSHOT, await browser.screenshot());
  // the sea's waves, the hull's motion and the crane's change a part of the view (some
  // 3.6 % of its pixels by more than 24 in the sum of RGB here), and nothing changes in
  // the page's header, which shows no time
  const moved = changedFraction(shots.first, shots.second, x0, y0, x1, y1);
  assert.ok(moved > 0.01, `the scene differs between t = 2 s and t = ${t} s: ${moved} of its pixels changed`);
  assert.equal(changedFraction(shots.first, shots.second, x0, 0, x1, y0), 0);
  assert.equal(Number(await browser.evaluate('document.body.dataset.row')), row);

  // the cursor: where the slider's time falls on the plot's axis, and drawn there in its blue
  const plot = await browser.evaluate("(() => { const r = document.querySelector('.plot').getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()");
  const cursor = Number(await browser.evaluate('document.body.dataset.cursorPx'));
  const [left, top, width, height] = plot;
  const tEnd = csv.rows[csv.rows.length - 1][0];
  const expected = 54 + (t / tEnd) * (width - 62);  // src/plots.js MARGIN: left 54, right 8
  assert.ok(Math.abs(cursor - expected) < 1, `cursor at ${cursor} px, expected ${expected}`);
  assert.ok(cursor - firstCursor > 0.5 * (width - 62), 'the cursor moved right with the slider');
  const blue = [0, 80, 208];
  // the best of the three columns about the cursor's x (the line is two pixels wide)
  const hits = (img, c) => Math.max(...[-1, 0, 1].map((d) =>
    columnMatches(img, Math.round(left + c) + d, Math.round(top + 22), Math.round(top + height - 18), blue, 90)));
  assert.ok(hits(shots.second, cursor) > 0.5 * (height - 40), 'the cursor line is drawn at its x in the second screenshot');
  assert.ok(hits(shots.first, cursor) < 0.2 * (height - 40), 'and not there in the first');
});

test('an event button moves the slider to its time', async () => {
  const events = await browser.evaluate("[...document.querySelectorAll('button.event')].map((b) => b.textContent)");
  assert.ok(events.length >= 2, `slack and snap events listed: ${events}`);
  await browser.evaluate("document.querySelector('button.event.snap').click()");
  const t = Number(await browser.evaluate('document.body.dataset.timeS'));
  const snapTime = Number(/snap ([\d.]+) s/.exec(events.find((e) => e.startsWith('snap')))[1]);
  assert.ok(Math.abs(t - snapTime) <= 0.051, `slider at ${t} s for the snap at ${snapTime} s`);
});

test('the embedded numbers equal timeseries.csv at sampled rows', async () => {
  const self = JSON.parse(await browser.evaluate("document.getElementById('heavesim-selftest').textContent"));
  assert.equal(self.rows.length, 4);
  for (const { csv_row: r, values } of self.rows) {
    for (const [name, v] of Object.entries(values)) {
      const c = csv.names.indexOf(name);
      assert.ok(c >= 0, name);
      // === (not Object.is): JSON has no -0, the CSV does
      assert.ok(v === Math.fround(csv.rows[r][c]), `${name} at CSV row ${r}: ${v} vs ${csv.rows[r][c]}`);
    }
  }
  // the sea rebuilt from the components at the hull, against the run's own elevation there
  for (const { js, csv: recorded } of self.sea) assert.ok(Math.abs(js - recorded) < 2e-3, `eta ${js} vs ${recorded}`);
});

test('a compare report: the CE table and the selector switch between the controllers', async () => {
  execFileSync(binary, ['compare', join(dir, 'lift.yaml'), '--controllers', 'pi,mptp', '--set', 'duration_s=4',
    '--jobs', '2', '--out', join(dir, 'compare')], { stdio: 'ignore' });
  const page = join(dir, 'compare.html');
  execFileSync(binary, ['report', join(dir, 'compare'), '--out', page], { stdio: 'ignore' });
  const table = JSON.parse(readFileSync(join(dir, 'compare', 'table.json'), 'utf8'));
  const before = browser.console.length;
  await browser.navigate(`${pathToFileURL(page).href}#run=1`);
  await browser.waitFor("document.body.dataset.ready === '1' && document.body.dataset.run === '1'");
  const cells = await browser.evaluate("[...document.querySelectorAll('#compare td.run')].map((td) => td.textContent)");
  // the table's CE, as table.json has it, one decimal
  assert.deepEqual(cells, table.map((r) => `${r.ce_percent.toFixed(1)} %`));
  assert.match(await browser.evaluate("document.getElementById('title').textContent"), new RegExp(`controller ${table[1].controller}`));
  await browser.evaluate("document.querySelector('#compare td.run[data-run=\"0\"]').click()");
  assert.equal(await browser.evaluate('document.body.dataset.run'), '0');
  assert.equal(await browser.evaluate("document.getElementById('run').value"), '0');
  assert.match(await browser.evaluate("document.getElementById('title').textContent"), new RegExp(`controller ${table[0].controller}`));
  const shot = decodePng(await browser.screenshot());
  const [x0, y0, x1, y1] = await browser.evaluate("(() => { const r = document.getElementById('scene-box').getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom].map(Math.round); })()");
  assert.ok(regionStats(shot, x0, y0, x1, y1).std > 10, 'the switched run\'s scene is drawn');
  assert.deepEqual(browser.console.slice(before).filter((m) => m.type === 'error'), []);
  assert.equal(await browser.evaluate("document.body.dataset.errors ?? '0'"), '0');
});
