// The sea surface of the page (src/sea.js) against the sum written out by hand
// (src/sea/wave_field.h): eta = sum_sets w sum_i a cos(kx x + ky y - w t + phase).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { WaveSets, SeaGrid, gridSide } from '../../src/sea.js';

const b64 = (values) => Buffer.from(new Float32Array(values).buffer).toString('base64');
// two sets: one component each; rows: set 0 alone, a half-way cross-fade, set 1 alone
const waves = {
  epochs: [{ count: 1, components: b64([1.5, 0.8, 0.1, 0.0, 0.3]) },
           { count: 1, components: b64([0.5, 1.2, 0.0, 0.2, -1.0]) }],
  weights: b64([1, 0, 0.5, 0.5, 0, 1]),
};
const f = Math.fround;
const eta0 = (x, y, t) => f(1.5) * Math.cos(f(0.1) * x - f(0.8) * t + f(0.3));
const eta1 = (x, y, t) => f(0.5) * Math.cos(f(0.2) * y - f(1.2) * t - 1.0);

test('the elevation is the weighted sum of the sets', () => {
  const sea = new WaveSets(waves, 3);
  assert.equal(sea.componentCount, 2);
  for (const [x, y, t] of [[0, 0, 0], [12, -7, 3.3], [-40, 25, 100]]) {
    assert.ok(Math.abs(sea.elevation(x, y, 0, t) - eta0(x, y, t)) < 1e-12);
    assert.ok(Math.abs(sea.elevation(x, y, 1, t) - 0.5 * (eta0(x, y, t) + eta1(x, y, t))) < 1e-12);
    assert.ok(Math.abs(sea.elevation(x, y, 2, t) - eta1(x, y, t)) < 1e-12);
  }
});

test('a grid of points has the elevation of each point', () => {
  const sea = new WaveSets(waves, 3);
  const xs = new Float32Array([0, 10, -20, 35]), ys = new Float32Array([0, 5, 15, -30]);
  const grid = new SeaGrid(sea, xs, ys);
  for (const [row, t] of [[0, 1.25], [1, 7.5]]) {
    const h = grid.update(row, t);
    for (let v = 0; v < xs.length; v++) assert.ok(Math.abs(h[v] - sea.elevation(xs[v], ys[v], row, t)) < 1e-5, `point ${v}`);
  }
});

test('the grid side keeps points x components near the budget, within bounds', () => {
  assert.equal(gridSide(1), 96);
  assert.equal(gridSide(512), 54);
  assert.equal(gridSide(1e6), 24);
});
