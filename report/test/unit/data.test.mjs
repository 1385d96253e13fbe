// The page's decoding of the embedded data (src/data.js); oracle: node's Buffer.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decodeFloats, readRun, rowAtTime, parseHash } from '../../src/data.js';

const b64 = (values) => Buffer.from(new Float32Array(values).buffer).toString('base64');

test('decodeFloats reads little-endian Float32 from base64', () => {
  const values = [1, -2.5, 3.1415927, 1e-30, 6.02e23];
  assert.deepEqual(Array.from(decodeFloats(b64(values))), Array.from(new Float32Array(values)));
  assert.equal(decodeFloats('').length, 0);
});

test('readRun splits the series into its columns', () => {
  const data = { format: 'heavesim-report-1', rows: 3, columns: ['time_s', 'x'], series: b64([0, 1, 2, 10, 11, 12]),
    hull: { vertices_m: b64([0, 0, 0]) } };
  const run = readRun(data);
  assert.deepEqual(Array.from(run.columns.x), [10, 11, 12]);
  assert.deepEqual(Array.from(run.time), [0, 1, 2]);
  assert.ok(run.has('x') && !run.has('y'));
});

test('readRun refuses a series of the wrong length or an unknown format', () => {
  const data = { format: 'heavesim-report-1', rows: 4, columns: ['time_s'], series: b64([0, 1, 2]), hull: { vertices_m: '' } };
  assert.throws(() => readRun(data), /3 floats for 4 rows/);
  assert.throws(() => readRun({ ...data, format: 'other' }), /unknown report format/);
});

test('rowAtTime finds the last row at or before t', () => {
  const time = new Float32Array([0, 0.05, 0.1, 0.15]);
  assert.equal(rowAtTime(time, -1), 0);
  assert.equal(rowAtTime(time, 0.07), 1);
  assert.equal(rowAtTime(time, Math.fround(0.1)), 2);
  assert.equal(rowAtTime(time, 99), 3);
});

test('parseHash reads #t=...&selftest', () => {
  assert.deepEqual(parseHash('#t=12.5&selftest'), { t: '12.5', selftest: true });
  assert.deepEqual(parseHash(''), {});
});
