// The plots beside the scene, drawn on canvases: each a set of series against time, with
// the run's limits as dashed lines, the slack and snap events as marks, and a cursor at the
// slider's time on an overlay canvas (so moving it redraws nothing else).

/** A range that holds [lo, hi] and the limits, padded by 5 %; a flat one widened. */
export function plotRange(values, limits = []) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) for (const x of v) if (Number.isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
  for (const l of limits) if (Number.isFinite(l)) { lo = Math.min(lo, l); hi = Math.max(hi, l); }
  if (!Number.isFinite(lo)) return [-1, 1];
  if (hi - lo < 1e-9 * Math.max(1, Math.abs(hi))) { lo -= 1; hi += 1; }
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}

/** Pixel x of time t on a plot spanning [t0, t1] over [left, left + width]. */
export function timeToX(t, t0, t1, left, width) {
  return left + (t1 > t0 ? (t - t0) / (t1 - t0) : 0) * width;
}

/** Tick values: about `count` round numbers within [lo, hi]. */
export function ticks(lo, hi, count = 4) {
  const step0 = (hi - lo) / count, mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= step0) ?? step0;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

const MARGIN = { left: 54, right: 8, top: 20, bottom: 16 };

export class Plot {
  // spec: {title, unit, series: [{label, values, colour}], limits: [{value, label}]}
  constructor(container, time, spec, events) {
    this.spec = spec; this.time = time; this.events = events;
    this.box = document.createElement('div');
    this.box.className = 'plot';
    this.canvas = document.createElement('canvas');
    this.overlay = document.createElement('canvas');
    this.overlay.className = 'overlay';
    this.box.append(this.canvas, this.overlay);
    container.append(this.box);
    this.range = plotRange(spec.series.map((s) => s.values), spec.limits.map((l) => l.value));
  }

  resize() {
    const ratio = window.devicePixelRatio || 1, w = this.box.clientWidth, h = this.box.clientHeight;
    for (const c of [this.canvas, this.overlay]) {
      c.width = Math.max(1, Math.round(w * ratio)); c.height = Math.max(1, Math.round(h * ratio));
      c.style.width = `${w}px`; c.style.height = `${h}px`;
      c.getContext('2d').setTransform(ratio, 0, 0, ratio, 0, 0);
    }
    this.w = w; this.h = h;
    this.draw();
  }

  x(t) { return timeToX(t, this.time[0], this.time[this.time.length - 1], MARGIN.left, this.w - MARGIN.left - MARGIN.right); }
  y(v) {
    const [lo, hi] = this.range, ih = this.h - MARGIN.top - MARGIN.bottom;
    return MARGIN.top + (1 - (v - lo) / (hi - lo)) * ih;
  }

  draw() {
    const g = this.canvas.getContext('2d'), { spec, time } = this;
    g.clearRect(0, 0, this.w, this.h);
    g.font = '11px sans-serif';
    g.fillStyle = '#222';
    g.fillText(`${spec.title} (${spec.unit})`, MARGIN.left, 12);
    // legend at the right of the title line
    let lx = this.w - MARGIN.right;
    for (const s of [...spec.series].reverse()) {
      const tw = g.measureText(s.label).width;
      lx -= tw; g.fillStyle = s.colour; g.fillText(s.label, lx, 12); lx -= 12;
    }
    // axes and ticks
    g.strokeStyle = '#ccc'; g.fillStyle = '#555'; g.lineWidth = 1;
    for (const v of ticks(...this.range)) {
      const y = this.y(v);
      g.beginPath(); g.moveTo(MARGIN.left, y); g.lineTo(this.w - MARGIN.right, y); g.stroke();
      g.fillText(Number(v.toPrecision(4)).toString(), 4, y + 4);
    }
    // events: slack orange, snap red
    for (const e of this.events) {
      g.strokeStyle = e.kind === 'slack' ? 'rgba(230,140,0,0.7)' : 'rgba(210,0,0,0.7)';
      const x = this.x(e.time_s);
      g.beginPath(); g.moveTo(x, MARGIN.top); g.lineTo(x, this.h - MARGIN.bottom); g.stroke();
    }
    // limits
    g.setLineDash([5, 4]); g.strokeStyle = '#b00'; g.fillStyle = '#b00';
    for (const l of spec.limits) {
      if (!Number.isFinite(l.value)) continue;
      const y = this.y(l.value);
      g.beginPath(); g.moveTo(MARGIN.left, y); g.lineTo(this.w - MARGIN.right, y); g.stroke();
      g.fillText(l.label, this.w - MARGIN.right - g.measureText(l.label).width - 4, y + (y < this.h / 2 ? 12 : -3));
    }
    g.setLineDash([]);
    // series: a line through every kept row, broken where a value is missing
    for (const s of spec.series) {
      g.strokeStyle = s.colour; g.lineWidth = 1.2; g.beginPath();
      let first = true;
      for (let i = 0; i < time.length; i++) {
        const v = s.values[i];
        if (!Number.isFinite(v)) { first = true; continue; }
        const x = this.x(time[i]), y = this.y(v);
        if (first) g.moveTo(x, y); else g.lineTo(x, y);
        first = false;
      }
      g.stroke();
    }
    g.strokeStyle = '#888';
    g.strokeRect(MARGIN.left, MARGIN.top, this.w - MARGIN.left - MARGIN.right, this.h - MARGIN.top - MARGIN.bottom);
  }

  /** Moves the cursor to row i; returns its pixel x. */
  cursor(i) {
    const g = this.overlay.getContext('2d'), x = this.x(this.time[i]);
    g.clearRect(0, 0, this.w, this.h);
    // on a pixel's centre: a crisp line two pixels wide
    const px = Math.round(x) + 0.5;
    g.strokeStyle = '#0050d0'; g.lineWidth = 2;
    g.beginPath(); g.moveTo(px, MARGIN.top); g.lineTo(px, this.h - MARGIN.bottom); g.stroke();
    g.font = '11px sans-serif'; g.fillStyle = '#0050d0';
    const text = this.spec.series.map((s) => `${s.label} ${formatValue(s.values[i])}`).join('  ');
    const tw = g.measureText(text).width;
    g.fillText(text, Math.min(Math.max(MARGIN.left + 2, x + 4), this.w - MARGIN.right - tw - 2), this.h - 3);
    return x;
  }
}

export function formatValue(v) {
  if (!Number.isFinite(v)) return '-';
  return Math.abs(v) >= 1000 ? v.toFixed(0) : Number(v.toPrecision(4)).toString();
}
