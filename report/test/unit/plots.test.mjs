// The plots' scales (src/plots.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { plotRange, timeToX, ticks, formatValue } from '../../src/plots.js';

test('the range holds the values and the limits, padded', () => {
  const [lo, hi] = plotRange([[1, 2, 3], [NaN, 4]], [10]);
  assert.ok(lo < 1 && hi > 10);
  assert.ok(Math.abs(hi - 10 - 0.05 * 9) < 1e-12);
  const [flo, fhi] = plotRange([[5, 5]]);
  assert.ok(flo < 5 && fhi > 5);
  assert.deepEqual(plotRange([[NaN]]), [-1, 1]);
});

test('time maps linearly onto the plot width', () => {
  assert.equal(timeToX(0, 0, 60, 50, 600), 50);
  assert.equal(timeToX(30, 0, 60, 50, 600), 350);
  assert.equal(timeToX(60, 0, 60, 50, 600), 650);
});

test('ticks are round numbers inside the range', () => {
  assert.deepEqual(ticks(0, 10, 5), [0, 2, 4, 6, 8, 10]);
  const t = ticks(-0.37, 1.21, 4);
  assert.ok(t.every((v) => v >= -0.37 && v <= 1.21));
  assert.deepEqual(t, [0, 0.5, 1]);
});

test('values print short', () => {
  assert.equal(formatValue(12345.678), '12346');
  assert.equal(formatValue(0.123456), '0.1235');
  assert.equal(formatValue(NaN), '-');
});
