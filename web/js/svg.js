// @ts-check
// A small SVG backend for the page's drawing code: an object with the part of
// the CanvasRenderingContext2D API that scene-draw.js and plots.js use (paths,
// arcs, rects, text, dashes, transforms, save/restore, clip), which records
// vector elements instead of pixels. The figures exporter (figures.js) runs
// the very same drawing functions on it, so an SVG figure is drawn from the
// same data, by the same code, as the canvas on screen.

const FONT_FAMILY = 'Helvetica, Arial, sans-serif';

/** Identity 2-D affine matrix [a, b, c, d, e, f] (canvas order). */
const I = [1, 0, 0, 1, 0, 0];

function mul(m, n) {
  return [
    m[0] * n[0] + m[2] * n[1], m[1] * n[0] + m[3] * n[1],
    m[0] * n[2] + m[2] * n[3], m[1] * n[2] + m[3] * n[3],
    m[0] * n[4] + m[2] * n[5] + m[4], m[1] * n[4] + m[3] * n[5] + m[5],
  ];
}

function apply(m, x, y) {
  return [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
}

const num = (v) => {
  const r = Math.round(v * 100) / 100;
  return Object.is(r, -0) ? '0' : String(r);
};

function esc(s) {
  return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

let scratch = null;
function scratchCtx() {
  if (!scratch) scratch = document.createElement('canvas').getContext('2d');
  return scratch;
}

/** A colour as SVG paint and opacity: the canvas normalises it for us. */
function paint(color) {
  if (color === 'none' || color === 'transparent') return ['none', 1];
  const c = scratchCtx();
  c.fillStyle = '#000';
  c.fillStyle = color;
  const v = c.fillStyle;
  const m = /^rgba\((\d+),\s*(\d+),\s*(\d+),\s*([\d.]+)\)$/.exec(v);
  if (m) return [`rgb(${m[1]},${m[2]},${m[3]})`, Number(m[4])];
  return [v, 1];
}

/** Path commands in device coordinates (the matrix is applied per command, as canvas does). */
class PathData {
  constructor() { this.d = []; this.cur = null; this.start = null; }

  moveTo(m, x, y) {
    const [px, py] = apply(m, x, y);
    this.d.push(`M${num(px)} ${num(py)}`);
    this.cur = [px, py]; this.start = [px, py];
  }

  lineTo(m, x, y) {
    if (!this.cur) { this.moveTo(m, x, y); return; }
    const [px, py] = apply(m, x, y);
    this.d.push(`L${num(px)} ${num(py)}`);
    this.cur = [px, py];
  }

  closePath() {
    if (this.cur) { this.d.push('Z'); this.cur = this.start; }
  }

  arc(m, x, y, r, a0, a1, ccw = false) {
    const TAU = 2 * Math.PI;
    let delta = ccw ? a0 - a1 : a1 - a0;
    if (delta >= TAU) delta = TAU;
    else { delta %= TAU; if (delta < 0) delta += TAU; }
    const at = (a) => [x + r * Math.cos(a), y + r * Math.sin(a)];
    const [sx, sy] = at(a0);
    if (this.cur) this.lineTo(m, sx, sy); else this.moveTo(m, sx, sy);
    const scale = Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2]));
    const rr = num(r * scale);
    // Canvas y points down: increasing angle is clockwise on screen, SVG sweep 1.
    const sweep = (ccw ? 0 : 1) ^ (m[0] * m[3] - m[1] * m[2] < 0 ? 1 : 0);
    const dir = ccw ? -1 : 1;
    // Arcs of 180° or more in two halves (SVG cannot draw a full circle in one).
    const pieces = delta > Math.PI - 1e-9 ? 2 : 1;
    for (let p = 1; p <= pieces; p += 1) {
      const [ex, ey] = at(a0 + dir * delta * (p / pieces));
      const [px, py] = apply(m, ex, ey);
      this.d.push(`A${rr} ${rr} 0 0 ${sweep} ${num(px)} ${num(py)}`);
      this.cur = [px, py];
    }
  }

  rect(m, x, y, w, h) {
    this.moveTo(m, x, y); this.lineTo(m, x + w, y); this.lineTo(m, x + w, y + h); this.lineTo(m, x, y + h); this.closePath();
  }

  roundRect(m, x, y, w, h, r = 0) {
    const rad = Math.min(Math.abs(Array.isArray(r) ? r[0] : r), w / 2, h / 2);
    if (!rad) { this.rect(m, x, y, w, h); return; }
    this.moveTo(m, x + rad, y);
    this.lineTo(m, x + w - rad, y); this.arc(m, x + w - rad, y + rad, rad, -Math.PI / 2, 0);
    this.lineTo(m, x + w, y + h - rad); this.arc(m, x + w - rad, y + h - rad, rad, 0, Math.PI / 2);
    this.lineTo(m, x + rad, y + h); this.arc(m, x + rad, y + h - rad, rad, Math.PI / 2, Math.PI);
    this.lineTo(m, x, y + rad); this.arc(m, x + rad, y + rad, rad, Math.PI, 1.5 * Math.PI);
    this.closePath();
  }

  toString() { return this.d.join(''); }
}

/** Stands in for Path2D while drawing to SVG: records the calls, replays them with the context's matrix. */
export class SvgPath2D {
  constructor() { this.ops = []; }
  moveTo(...a) { this.ops.push(['moveTo', a]); }
  lineTo(...a) { this.ops.push(['lineTo', a]); }
  arc(...a) { this.ops.push(['arc', a]); }
  rect(...a) { this.ops.push(['rect', a]); }
  roundRect(...a) { this.ops.push(['roundRect', a]); }
  closePath() { this.ops.push(['closePath', []]); }
  addPath(p) { if (p instanceof SvgPath2D) this.ops.push(...p.ops); }

  build(m) {
    const d = new PathData();
    for (const [op, a] of this.ops) {
      if (op === 'closePath') d.closePath(); else d[op](m, ...a);
    }
    return d;
  }
}

/** The recording context. `toString()` gives the SVG document. */
export class SvgContext {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.canvas = { width, height };
    this.out = [];
    this.defs = [];
    this.ids = 0;
    this.path = new PathData();
    this.stack = [];
    this.s = {
      m: I.slice(), fillStyle: '#000', strokeStyle: '#000', lineWidth: 1, font: '10px sans-serif',
      textAlign: 'start', textBaseline: 'alphabetic', globalAlpha: 1, dash: [], lineDashOffset: 0,
      lineJoin: 'miter', lineCap: 'butt', groups: 0,
    };
  }

  // ---- state ----
  get fillStyle() { return this.s.fillStyle; } set fillStyle(v) { this.s.fillStyle = v; }
  get strokeStyle() { return this.s.strokeStyle; } set strokeStyle(v) { this.s.strokeStyle = v; }
  get lineWidth() { return this.s.lineWidth; } set lineWidth(v) { this.s.lineWidth = v; }
  get font() { return this.s.font; } set font(v) { this.s.font = v; }
  get textAlign() { return this.s.textAlign; } set textAlign(v) { this.s.textAlign = v; }
  get textBaseline() { return this.s.textBaseline; } set textBaseline(v) { this.s.textBaseline = v; }
  get globalAlpha() { return this.s.globalAlpha; } set globalAlpha(v) { this.s.globalAlpha = v; }
  get lineDashOffset() { return this.s.lineDashOffset; } set lineDashOffset(v) { this.s.lineDashOffset = v; }
  get lineJoin() { return this.s.lineJoin; } set lineJoin(v) { this.s.lineJoin = v; }
  get lineCap() { return this.s.lineCap; } set lineCap(v) { this.s.lineCap = v; }
  setLineDash(d) { this.s.dash = d.slice(); }
  getLineDash() { return this.s.dash.slice(); }

  save() {
    this.stack.push({ ...this.s, m: this.s.m.slice(), dash: this.s.dash.slice() });
    this.s.groups = 0; // clip groups opened after this save close at its restore
  }
  restore() {
    const prev = this.stack.pop();
    if (!prev) return;
    for (let i = 0; i < this.s.groups; i += 1) this.out.push('</g>');
    this.s = prev;
  }

  setTransform(a, b, c, d, e, f) { this.s.m = typeof a === 'object' ? [a.a, a.b, a.c, a.d, a.e, a.f] : [a, b, c, d, e, f]; }
  resetTransform() { this.s.m = I.slice(); }
  transform(a, b, c, d, e, f) { this.s.m = mul(this.s.m, [a, b, c, d, e, f]); }
  translate(x, y) { this.transform(1, 0, 0, 1, x, y); }
  scale(x, y) { this.transform(x, 0, 0, y, 0, 0); }
  rotate(a) { const c = Math.cos(a), s = Math.sin(a); this.transform(c, s, -s, c, 0, 0); }

  // ---- paths ----
  beginPath() { this.path = new PathData(); }
  moveTo(x, y) { this.path.moveTo(this.s.m, x, y); }
  lineTo(x, y) { this.path.lineTo(this.s.m, x, y); }
  closePath() { this.path.closePath(); }
  arc(x, y, r, a0, a1, ccw) { this.path.arc(this.s.m, x, y, r, a0, a1, ccw); }
  rect(x, y, w, h) { this.path.rect(this.s.m, x, y, w, h); }
  roundRect(x, y, w, h, r) { this.path.roundRect(this.s.m, x, y, w, h, r); }

  pathOf(p) { return p instanceof SvgPath2D ? p.build(this.s.m) : this.path; }

  fillAttrs() {
    const [c, a] = paint(this.s.fillStyle);
    const o = a * this.s.globalAlpha;
    return `fill="${c}"${o < 1 ? ` fill-opacity="${num(o)}"` : ''}`;
  }

  strokeAttrs() {
    const [c, a] = paint(this.s.strokeStyle);
    const o = a * this.s.globalAlpha;
    const k = Math.sqrt(Math.abs(this.s.m[0] * this.s.m[3] - this.s.m[1] * this.s.m[2]));
    let attrs = `fill="none" stroke="${c}" stroke-width="${num(this.s.lineWidth * k)}"`;
    if (o < 1) attrs += ` stroke-opacity="${num(o)}"`;
    if (this.s.dash.length) {
      attrs += ` stroke-dasharray="${this.s.dash.map((v) => num(v * k)).join(' ')}"`;
      if (this.s.lineDashOffset) attrs += ` stroke-dashoffset="${num(this.s.lineDashOffset * k)}"`;
    }
    if (this.s.lineJoin !== 'miter') attrs += ` stroke-linejoin="${this.s.lineJoin}"`;
    if (this.s.lineCap !== 'butt') attrs += ` stroke-linecap="${this.s.lineCap}"`;
    return attrs;
  }

  fill(p) {
    const d = String(this.pathOf(p));
    if (d) this.out.push(`<path d="${d}" ${this.fillAttrs()}/>`);
  }

  stroke(p) {
    const d = String(this.pathOf(p));
    if (d) this.out.push(`<path d="${d}" ${this.strokeAttrs()}/>`);
  }

  clip(p) {
    const id = `clip${(this.ids += 1)}`;
    this.defs.push(`<clipPath id="${id}"><path d="${this.pathOf(p)}"/></clipPath>`);
    this.out.push(`<g clip-path="url(#${id})">`);
    this.s.groups += 1;
  }

  fillRect(x, y, w, h) { const d = new PathData(); d.rect(this.s.m, x, y, w, h); this.out.push(`<path d="${d}" ${this.fillAttrs()}/>`); }
  strokeRect(x, y, w, h) { const d = new PathData(); d.rect(this.s.m, x, y, w, h); this.out.push(`<path d="${d}" ${this.strokeAttrs()}/>`); }
  clearRect(x, y, w, h) { const keep = this.s.fillStyle; this.s.fillStyle = '#fff'; this.fillRect(x, y, w, h); this.s.fillStyle = keep; }

  // ---- text ----
  measureText(text) {
    const c = scratchCtx();
    c.font = this.s.font;
    return c.measureText(text);
  }

  textAttrs() {
    const m = /^\s*(?:(normal|bold|[1-9]00)\s+)?([\d.]+)px\s+(.*)$/.exec(this.s.font) || [];
    const weight = m[1] && m[1] !== 'normal' ? ` font-weight="${m[1]}"` : '';
    const size = m[2] ?? '10';
    const anchor = { left: 'start', start: 'start', center: 'middle', right: 'end', end: 'end' }[this.s.textAlign] ?? 'start';
    const base = { top: 'text-before-edge', hanging: 'hanging', middle: 'central', bottom: 'text-after-edge', ideographic: 'ideographic' }[this.s.textBaseline];
    return `font-family="${FONT_FAMILY}" font-size="${size}"${weight} text-anchor="${anchor}"${base ? ` dominant-baseline="${base}"` : ''}`;
  }

  text(text, x, y, paintAttrs) {
    const m = this.s.m;
    const [px, py] = apply(m, x, y);
    const k = Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2])) || 1;
    // Position in device space; rotation/scale of the matrix as a transform around it.
    const a = m[0] / k, b = m[1] / k;
    const rot = Math.abs(b) > 1e-9 || a < 0 ? ` transform="rotate(${num((Math.atan2(b, a) * 180) / Math.PI)} ${num(px)} ${num(py)})"` : '';
    const sizeFix = k !== 1 ? ` style="font-size:${num(parseFloat(/([\d.]+)px/.exec(this.s.font)?.[1] ?? '10') * k)}px"` : '';
    this.out.push(`<text x="${num(px)}" y="${num(py)}" ${this.textAttrs()}${sizeFix}${rot} ${paintAttrs}>${esc(text)}</text>`);
  }

  fillText(text, x, y) { this.text(text, x, y, this.fillAttrs()); }
  strokeText(text, x, y) { this.text(text, x, y, this.strokeAttrs()); }

  drawImage() { /* layers are not used when drawing to SVG */ }

  toString() {
    return `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="${this.width}" height="${this.height}" viewBox="0 0 ${this.width} ${this.height}">\n`
      + (this.defs.length ? `<defs>${this.defs.join('')}</defs>\n` : '')
      + this.out.join('\n') + '\n' + '</g>'.repeat(this.s.groups + this.stack.reduce((n, s) => n + s.groups, 0)) + '</svg>\n';
  }
}
