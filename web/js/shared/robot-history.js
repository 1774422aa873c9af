// @ts-check
// A robot's history, kept once: in the core's recording (wasm memory). This
// class holds views of its columns (Sim.historyView: no copy), refreshed by
// `sync` after every call that may move them (step, edit, reset, seek) and
// re-fetched on use if wasm memory grew meanwhile (which detaches views).
// `len` is every recorded row (the time plots draw the whole run); `shown` is
// the rows before the step shown (the scene's trail up to then).

export const COLUMNS = 7;
const NAMES = ['t', 'x', 'y', 'heading', 'omega', 'e'];
const EMPTY = new Float64Array(0);

export class History {
  constructor() {
    this.len = 0;
    this.shown = 0;
    this.version = 0;
    /** @type {Sim | null} */
    this.sim = null;
    this.i = 0;
    /** @type {Record<string, Float64Array> | null} */
    this.views = null;
    /** @type {Uint8Array} */
    this.caseView = new Uint8Array(0);
  }

  clear() {
    this.len = 0;
    this.shown = 0;
    this.version += 1;
    this.views = null;
  }

  /** Re-reads the lengths and views of robot `i` of `sim`. Returns whether rows were added.
   * @param {Sim} sim
   * @param {number} i
   * @returns {boolean}
   */
  sync(sim, i) {
    const n = sim.historyLen(i);
    const before = this.len;
    // Fewer rows than before (a reset, or an edit that dropped the steps
    // after the one shown): everything drawn from them is stale.
    if (n < before || sim !== this.sim) this.version += 1;
    this.sim = sim;
    this.i = i;
    this.len = n;
    this.shown = sim.rowsShown(i);
    this.views = null;
    return n > before;
  }

  fetch() {
    /** @type {Record<string, Float64Array>} */
    const v = {};
    if (this.sim && this.len > 0) {
      for (const name of NAMES) v[name] = this.sim.historyView(this.i, name);
      this.caseView = this.sim.historyCases(this.i);
    } else {
      for (const name of NAMES) v[name] = EMPTY;
      this.caseView = new Uint8Array(0);
    }
    this.views = v;
  }

  /**
   * @param {'t' | 'x' | 'y' | 'heading' | 'omega' | 'e'} name
   * @returns {Float64Array}
   */
  col(name) {
    // A detached view (wasm memory grew) has length 0.
    if (!this.views || (this.len > 0 && this.views.t.length === 0)) this.fetch();
    return this.views[name];
  }

  get t() { return this.col('t'); }
  get x() { return this.col('x'); }
  get y() { return this.col('y'); }
  get heading() { return this.col('heading'); }
  get omega() { return this.col('omega'); }
  get e() { return this.col('e'); }
  get cases() { this.col('t'); return this.caseView; }
}
