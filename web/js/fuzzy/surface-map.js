// @ts-check
// The control surface of a general fuzzy controller with two inputs
// (spec §16): a heat map of ω over the two inputs' ranges, under the fuzzy
// editor's control curve, with the point the controller's robot read at
// its latest step (the signals that gave the ω it turns at now). The numbers are wasm's (`generalSurface`, computed as
// `fuzzynav eval DOC --controller NAME` computes them, and `Sim.signals`);
// this module only colours pixels and places the marker.

import { isGeneral, ctlName } from '../shared/controllers.js';

/** Grid points per input. */
const N = 61;
const MARGIN = { l: 44, r: 10, t: 10, b: 30 };

/** sRGB of ω/ω_max in [-1, 1]: blue (Okabe–Ito) below 0, vermilion above, white at 0.
 * @param {number} t
 * @returns {[number, number, number]} */
function colour(t) {
  const a = Math.min(1, Math.abs(t));
  const [r, g, b] = t < 0 ? [0, 114, 178] : [213, 94, 0];
  return [255 + (r - 255) * a, 255 + (g - 255) * a, 255 + (b - 255) * a];
}

export class SurfaceMap {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.fig = document.getElementById('fig-surface');
    this.canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('surface-canvas'));
    this.nameEl = document.getElementById('surface-name');
    this.key = '';
    /** @type {any} */
    this.data = null;
    /** @type {HTMLCanvasElement | null} */
    this.image = null;
    /** @type {{x: number, y: number, px: number, py: number} | null} */
    this.point = null;
    if (this.canvas) new ResizeObserver(() => app.invalidate('fuzzy')).observe(this.canvas);
  }

  /** Draws the surface of fuzzy entry `target` if it is a general
   *  controller with two inputs (and hides the figure otherwise).
   * @param {number | null} target the fuzzy entry's index in `controllers` */
  draw(target) {
    if (!this.fig || !this.canvas) return;
    const app = this.app;
    const doc = app.doc;
    const c = target === null ? undefined : doc.controllers[target];
    // Only the whole module has the general engine (app.wholeWasm).
    const whole = app.wholeWasm;
    const sim = app.wholeSim();
    if (!c || !isGeneral(c) || !whole || !sim) {
      this.fig.hidden = true;
      this.data = null;
      return;
    }
    const key = `${target}|${JSON.stringify(c)}|${doc.robot.omega_max}`;
    if (key !== this.key) {
      this.key = key;
      try {
        this.data = whole.generalSurface(doc, target, N);
      } catch {
        this.data = null; // not two inputs: no surface to draw
      }
      this.image = this.data ? this.paint(this.data) : null;
    }
    this.fig.hidden = !this.data;
    if (!this.data) return;
    this.nameEl.textContent = ctlName(c);
    this.render(sim.signals(target));
  }

  /** The heat map at one pixel per grid point, rows from the top (the
   *  second input's maximum) down.
   * @param {import('../types/generated/index.js').GeneralSurface} d */
  paint(d) {
    const n = d.xs.length, m = d.ys.length;
    const img = document.createElement('canvas');
    img.width = n; img.height = m;
    const ctx = img.getContext('2d');
    const px = ctx.createImageData(n, m);
    for (let j = 0; j < m; j += 1) {
      for (let i = 0; i < n; i += 1) {
        const [r, g, b] = colour(d.omega[j * n + i] / d.omega_max);
        const at = 4 * ((m - 1 - j) * n + i);
        px.data[at] = r; px.data[at + 1] = g; px.data[at + 2] = b; px.data[at + 3] = 255;
      }
    }
    ctx.putImageData(px, 0, 0);
    return img;
  }

  /** @param {number[] | Float64Array} signals the robot's [e, de, d, g] of its latest step */
  render(signals) {
    const d = this.data;
    const cv = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = cv.clientWidth, h = cv.clientHeight;
    if (!w || !h) return;
    if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) {
      cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr);
    }
    const ctx = cv.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const L = MARGIN.l, R = w - MARGIN.r, T = MARGIN.t, B = h - MARGIN.b;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.image, L, T, R - L, B - T);
    ctx.strokeStyle = '#444'; ctx.lineWidth = 1; ctx.strokeRect(L, T, R - L, B - T);
    ctx.fillStyle = '#222'; ctx.font = '11px system-ui, sans-serif';
    /** @param {number} v */
    const f = (v) => String(Number(v.toFixed(2)));
    ctx.textBaseline = 'top'; ctx.textAlign = 'left'; ctx.fillText(f(d.x.min), L, B + 3);
    ctx.textAlign = 'right'; ctx.fillText(f(d.x.max), R, B + 3);
    ctx.textAlign = 'center'; ctx.fillText(d.x.name, (L + R) / 2, B + 15);
    ctx.textBaseline = 'middle'; ctx.textAlign = 'right';
    ctx.fillText(f(d.y.max), L - 4, T + 5); ctx.fillText(f(d.y.min), L - 4, B - 5);
    ctx.fillText(d.y.name, L - 4, (T + B) / 2);
    // The point the robot reads now, kept on the map's edge when outside
    // its range (the file's lock-range clips it there too).
    const x = signals[d.x.signal], y = signals[d.y.signal];
    /** @param {number} v @param {number} lo @param {number} hi */
    const clip = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
    const px = L + ((clip(x, d.x.min, d.x.max) - d.x.min) / (d.x.max - d.x.min)) * (R - L);
    const py = B - ((clip(y, d.y.min, d.y.max) - d.y.min) / (d.y.max - d.y.min)) * (B - T);
    this.point = { x, y, px, py };
    if (Number.isFinite(px) && Number.isFinite(py)) {
      ctx.beginPath(); ctx.arc(px, py, 5, 0, 2 * Math.PI);
      ctx.fillStyle = '#000'; ctx.fill();
      ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.5; ctx.stroke();
    }
  }

  /** Test hook: what is drawn (`null` when hidden). */
  hooks() {
    if (!this.data || this.fig.hidden) return null;
    const r = this.canvas.getBoundingClientRect();
    const p = this.point;
    return {
      x: this.data.x, y: this.data.y, xs: this.data.xs, ys: this.data.ys, omega: this.data.omega,
      point: p && { x: p.x, y: p.y, client: { x: r.left + p.px, y: r.top + p.py } },
    };
  }
}
