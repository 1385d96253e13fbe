// Reads the 8-bit RGB or RGBA, non-interlaced PNGs that Chromium's screenshots are into
// {width, height, rgba}, and measures regions of them.
import { inflateSync } from 'node:zlib';

export function decodePng(buffer) {
  if (buffer.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let pos = 8, width = 0, height = 0, colourType = 0;
  const idat = [];
  while (pos < buffer.length) {
    const length = buffer.readUInt32BE(pos), type = buffer.toString('ascii', pos + 4, pos + 8);
    const body = buffer.subarray(pos + 8, pos + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4); colourType = body[9];
      if (body[8] !== 8 || body[12] !== 0 || (colourType !== 2 && colourType !== 6))
        throw new Error(`PNG: only 8-bit RGB(A) non-interlaced, got depth ${body[8]} type ${colourType}`);
    } else if (type === 'IDAT') idat.push(body);
    pos += 12 + length;
  }
  const bpp = colourType === 6 ? 4 : 3, stride = width * bpp, raw = inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(width * height * 4), line = new Uint8Array(stride), prev = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let p = 0;
      if (filter === 1) p = a; else if (filter === 2) p = b; else if (filter === 3) p = (a + b) >> 1;
      else if (filter === 4) { const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c); p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      line[i] = (src[i] + p) & 255;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 3; k++) out[(y * width + x) * 4 + k] = line[x * bpp + k];
      out[(y * width + x) * 4 + 3] = bpp === 4 ? line[x * bpp + 3] : 255;
    }
    prev.set(line);
  }
  return { width, height, rgba: out };
}

/** Mean and standard deviation of the luminance over a rectangle. */
export function regionStats(img, x0, y0, x1, y1) {
  let n = 0, sum = 0, sum2 = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const i = (y * img.width + x) * 4, l = 0.299 * img.rgba[i] + 0.587 * img.rgba[i + 1] + 0.114 * img.rgba[i + 2];
    n++; sum += l; sum2 += l * l;
  }
  const mean = sum / n;
  return { mean, std: Math.sqrt(Math.max(0, sum2 / n - mean * mean)) };
}


/** How many pixels of column x between y0 and y1 are close to the colour rgb. */
export function columnMatches(img, x, y0, y1, rgb, tolerance = 40) {
  let count = 0;
  for (let y = y0; y < y1; y++) {
    const i = (y * img.width + x) * 4;
    if (Math.abs(img.rgba[i] - rgb[0]) + Math.abs(img.rgba[i + 1] - rgb[1]) + Math.abs(img.rgba[i + 2] - rgb[2]) < tolerance) count++;
  }
  return count;
}

/** The fraction of pixels of a rectangle whose RGB differs by more than `threshold` in sum. */
export function changedFraction(a, b, x0, y0, x1, y1, threshold = 24) {
  let n = 0, changed = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const i = (y * a.width + x) * 4;
    let d = 0;
    for (let k = 0; k < 3; k++) d += Math.abs(a.rgba[i + k] - b.rgba[i + k]);
    n++; if (d > threshold) changed++;
  }
  return changed / n;
}
