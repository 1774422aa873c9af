// @ts-check
// Previewing a tuned candidate in the fuzzy editor without editing anything:
// the candidate's control curve e → ω is drawn dashed over the editor's
// control-curve plot (the store's `view.overlays.curve`, which the fuzzy
// editor draws and subscribes to), computed by the wasm `curves`
// with the candidate's `fuzzy` in place of the scenario's. The scenario, the
// run and the undo history are untouched; Apply is what makes it an edit.

// Okabe–Ito bluish green: apart from the three controllers' colours.
const PREVIEW = '#009E73';

const HALF_PI = Math.PI / 2;
const SAMPLES = 361;

/** The part of wasm `curves()` drawn here: the headings e and the fuzzy
 *  controller's ω at each.
 *  @typedef {{e: number[], fuzzy: number[]}} Curve */

export class Preview {
  /** @param {PageContext} ctx */
  constructor(ctx) {
    this.ctx = ctx;
    /** The candidate previewed, or null. @type {Scenario['fuzzy'] | null} */
    this.fuzzy = null;
    this.label = '';
    /** The curve and the document version it was computed for.
     * @type {{version: number, data: Curve | null} | null} */
    this.cache = null;
  }

  get active() { return this.fuzzy !== null; }

  /** Shows `fuzzy` (a scenario's `fuzzy` object) as a dashed curve labelled `label`.
   * @param {Scenario['fuzzy']} fuzzy
   * @param {string} label
   */
  show(fuzzy, label) {
    this.fuzzy = structuredClone(fuzzy);
    this.label = label;
    this.cache = null;
    this.setCurve((ctx, frame, rect) => this.draw(ctx, frame, rect));
  }

  clear() {
    if (!this.active) return;
    this.fuzzy = null;
    this.cache = null;
    this.setCurve(null);
  }

  /** What the fuzzy editor draws over its control curve (it redraws when this changes).
   * @param {import('../shared/store.js').CurveOverlay | null} curve */
  setCurve(curve) {
    this.ctx.store.setOverlays({ curve });
  }

  /** The candidate's curve on the current robot (ω_max clamps it), recomputed when the scenario changes.
   * @returns {Curve | null}
   */
  curve() {
    const { store } = this.ctx;
    if (this.cache && this.cache.version === store.version) return this.cache.data;
    /** @type {Curve | null} */
    let data = null;
    try {
      data = this.ctx.wasm.curves({ ...store.doc, fuzzy: this.fuzzy }, -HALF_PI, HALF_PI, SAMPLES);
    } catch {
      data = null; // e.g. the candidate does not fit the scenario any more
    }
    this.cache = { version: store.version, data };
    return data;
  }

  /** Draws the curve over the fuzzy editor's control-curve plot.
   * @param {CanvasRenderingContext2D} ctx
   * @param {import('../fuzzy/plot-frame.js').PlotFrame} f the plot's mapping
   * @param {{l: number, t: number, r: number, b: number}} rect the plot area, canvas CSS pixels
   */
  draw(ctx, f, rect) {
    const data = this.curve();
    if (!data) return;
    ctx.save();
    ctx.beginPath(); ctx.rect(rect.l, rect.t, rect.r - rect.l, rect.b - rect.t); ctx.clip();
    ctx.beginPath();
    for (let k = 0; k < data.e.length; k += 1) {
      const x = f.px(data.e[k]), y = f.py(data.fuzzy[k]);
      if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.strokeStyle = PREVIEW;
    ctx.lineWidth = 2.5;
    ctx.setLineDash([7, 4]);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.font = '600 11px system-ui, sans-serif';
    ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
    ctx.fillStyle = PREVIEW;
    ctx.fillText(`preview: ${this.label}`, rect.r - 6, rect.b - 6);
    ctx.restore();
  }
}
