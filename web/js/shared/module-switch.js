// @ts-check
// Which wasm module runs the page, and the moves between them (web/README.md,
// "Three wasm modules"): a first visit boots on the first-frame module and
// moves onto the lean one right after its first frame (`toLean`); a
// document with a general fuzzy controller moves the page onto the whole
// module for good (`useWhole`). Each move builds a Sim of the new module
// for the same document, so what the page shows goes on; App's fields for
// the module (`wasm`, `wholeWasm`, `limits`, `presetList`) change only here.

import { History } from './robot-history.js';
import { loadFullWasm } from '../wasm-full.js';

export class ModuleSwitch {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** The move to the whole module under way, once asked for. @type {Promise<void> | null} */
    this.switching = null;
  }

  /** The one place the page's module is chosen: from now on the Sim, the
   *  validator, the presets and `playground.wasm` are the whole module's
   *  (loadFullWasm), whose core has the general fuzzy engine (spec §16).
   *  Called when a document with a general controller arrives; the page
   *  boots on the lean module otherwise. The current document is run again
   *  from t = 0 by the new Sim (every caller then replaces or edits it,
   *  which starts a fresh run anyway). Resolves once switched; idempotent.
   *  @returns {Promise<void>} */
  useWhole() {
    const app = this.app;
    if (app.whole) return Promise.resolve();
    this.switching ??= (async () => {
      const full = /** @type {Wasm} */ (await loadFullWasm());
      if (full !== app.wasm) {
        if (app.sim) {
          const sim = new full.Sim(app.doc);
          app.pause();
          app.sim.free();
          app.sim = sim;
        }
        app.wasm = full;
        app.limits = full.limits();
        app.presetList = full.presets();
        app.documents.forgetPresets();
        const pg = /** @type {any} */ (window).playground;
        if (pg && app.sim) pg.wasm = full;
      }
      app.wholeWasm = full;
      if (app.sim) {
        app.toolbar.fillPresets();
        app.histories = app.doc.controllers.map(() => new History());
        app.acc = 0;
        app.plots.resetAxis();
        app.afterDocChange({ persist: false });
      }
    })();
    return this.switching;
  }

  /** Moves the running page from the first-frame module onto the lean one
   *  (web/js/boot/first-frame.js calls it right after the first frame): a
   *  Sim of the lean module runs the same document to the same step and
   *  shows the step shown, so the time, the play state, the selection and
   *  the document stay as they were; nothing goes on the undo stack.
   *  @param {LeanWasm} lean */
  toLean(lean) {
    const app = this.app;
    const old = app.sim;
    const sim = new lean.Sim(app.doc);
    // The first-frame Sim cannot be edited (it has no `update`), so its run
    // is the document's own from t = 0: stepping as far replays it bit for bit.
    const head = old.headStep();
    if (head > 0) sim.step(head);
    if (old.shownStep() !== head) sim.seekStep(old.shownStep());
    app.sim = sim;
    app.wasm = lean;
    app.documents.forgetPresets();
    app.stylesOf = null;
    old.free();
    // The histories view the old module's memory: they start again on the new Sim.
    app.histories = app.doc.controllers.map(() => new History());
    app.plots.resetAxis();
    app.afterSteps();
  }
}
