// The run's data as the page embeds it (src/report/report_data.h writes it): base64 Float32
// arrays, one per column of the decimated time series, the hull's triangles, the wave
// components. Pure functions: test/data.test.mjs runs them in node.

/** The floats of a base64 string of little-endian Float32 values. */
export function decodeFloats(base64) {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return new Float32Array(bytes.buffer, 0, bytes.length >> 2);
}

/** The run: columns by name (Float32Array each, `rows` long) and the rest of the data. */
export function readRun(data) {
  if (data.format !== 'heavesim-report-1') throw new Error(`unknown report format ${data.format}`);
  const series = decodeFloats(data.series);
  const rows = data.rows;
  if (series.length !== rows * data.columns.length)
    throw new Error(`series: ${series.length} floats for ${rows} rows of ${data.columns.length} columns`);
  const columns = {};
  data.columns.forEach((name, i) => { columns[name] = series.subarray(i * rows, (i + 1) * rows); });
  return {
    data, rows, columns,
    time: columns.time_s,
    has: (name) => name in columns,
    hullVertices: decodeFloats(data.hull.vertices_m),
  };
}

/** The last row whose time is <= t (0 before the first). */
export function rowAtTime(time, t) {
  let lo = 0, hi = time.length - 1;
  if (t >= time[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/** The settings a URL's hash gives: #t=12.5&selftest */
export function parseHash(hash) {
  const out = {};
  for (const part of hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const [key, value] = part.split('=');
    out[decodeURIComponent(key)] = value === undefined ? true : decodeURIComponent(value);
  }
  return out;
}
