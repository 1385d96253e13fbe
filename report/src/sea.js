// The sea surface from the run's wave components, as src/sea/wave_field.h sums it:
//   eta(x, y, t) = sum_sets weight_set(t) sum_i a_i cos(kx_i x + ky_i y - w_i t + phase_i)
// with each set's weight (start-up ramp times a change's cross-fade) given per row.
import { decodeFloats } from './data.js';

export class WaveSets {
  constructor(waves, rows) {
    this.sets = waves.epochs.map((e) => decodeFloats(e.components));
    this.weights = decodeFloats(waves.weights);
    this.rows = rows;
    this.componentCount = this.sets.reduce((n, c) => n + c.length / 5, 0);
  }

  weight(row, set) { return this.weights[row * this.sets.length + set]; }

  /** eta at one point at the time of `row` (time_s). */
  elevation(x, y, row, time_s) {
    let eta = 0;
    this.sets.forEach((c, s) => {
      const w = this.weight(row, s);
      if (w === 0) return;
      let sum = 0;
      for (let i = 0; i < c.length; i += 5)
        sum += c[i] * Math.cos(c[i + 2] * x + c[i + 3] * y - c[i + 1] * time_s + c[i + 4]);
      eta += w * sum;
    });
    return eta;
  }
}

/** A grid of points whose heights follow the sea: the per-point phases k.x kept once. */
export class SeaGrid {
  constructor(waveSets, xs, ys) {
    this.waves = waveSets;
    this.n = xs.length;
    this.x = xs; this.y = ys;
    this.base = waveSets.sets.map((c) => {
      const m = c.length / 5, b = new Float32Array(m * this.n);
      for (let i = 0; i < m; i++)
        for (let v = 0; v < this.n; v++) b[i * this.n + v] = c[5 * i + 2] * xs[v] + c[5 * i + 3] * ys[v];
      return b;
    });
    this.height = new Float32Array(this.n);
  }

  /** Fills this.height for `row` at time_s. */
  update(row, time_s) {
    const h = this.height, n = this.n;
    h.fill(0);
    this.waves.sets.forEach((c, s) => {
      const w = this.waves.weight(row, s);
      if (w === 0) return;
      const b = this.base[s];
      for (let i = 0, m = c.length / 5; i < m; i++) {
        const a = w * c[5 * i], shift = c[5 * i + 4] - c[5 * i + 1] * time_s;
        for (let v = 0, o = i * n; v < n; v++) h[v] += a * Math.cos(b[o + v] + shift);
      }
    });
    return h;
  }
}

/** Points per side of a square grid so that points x components stays near `budget`. */
export function gridSide(componentCount, budget = 1.5e6, min = 24, max = 96) {
  return Math.max(min, Math.min(max, Math.floor(Math.sqrt(budget / Math.max(1, componentCount)))));
}
