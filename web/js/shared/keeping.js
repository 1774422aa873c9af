// @ts-check
// Keeping and sharing (web/README.md): the document is saved to localStorage
// and to the URL hash (#s=…) shortly after every edit and when the page is
// hidden; a hash the page did not write itself (Back, Forward, a pasted
// link) loads its scenario; Copy link copies the URL that reproduces it.
//
// The encoding of the hash and of storage is shared/persist.js's (pure
// functions, unit-tested); this is the part that talks to the page: it
// reads the document from the store and writes what it saved last
// (`view.ownHash`) back to it, and stays silent while a lesson shows its
// own scenes (`view.persistSuspended`).

import { hashFor, writeStorage, writePresetMark, hashScenarioParam, base64urlDecode } from './persist.js';
import { needsGeneralEngine } from './controllers.js';
import { showFailure } from './errors.js';

/** How long after an edit the document is saved (a burst of edits saves once). */
const SAVE_DELAY_MS = 150;

export class Keeping {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.timer = 0;
  }

  /** Starts listening: a hash the page did not write loads its scenario,
   *  and a hidden page saves at once. */
  mount() {
    window.addEventListener('hashchange', () => this.onHashChange());
    window.addEventListener('pagehide', () => this.saveNow());
  }

  /** Saves shortly (edits in a burst save once). */
  saveSoon() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.saveNow(), SAVE_DELAY_MS);
  }

  /** Saves now. `push`: the document gets a new browser-history entry
   *  (a replaced scenario), instead of updating the current one (an edit).
   * @param {{push?: boolean}} [options]
   */
  saveNow({ push = false } = {}) {
    clearTimeout(this.timer);
    const { store } = this.app;
    // A lesson shows its own scenes; the user's saved one must survive it.
    if (!store.doc || store.view.persistSuspended) return;
    const json = JSON.stringify(store.doc);
    writeStorage(json);
    // Which preset this is, unedited, lets the next visit boot on the
    // first-frame module (boot/first-frame.js); a preset with a general
    // controller (the whole module's) is not one it can start on.
    writePresetMark(needsGeneralEngine(store.doc) ? null : this.app.documents.presetOf(store.doc));
    const hash = hashFor(json);
    store.setView({ ownHash: hash });
    if (location.hash !== hash) {
      if (push) history.pushState(null, '', hash);
      else history.replaceState(history.state, '', hash); // an entry keeps its state (lesson mode marks its own)
    }
  }

  /** A hash the page did not write itself: load the scenario it names. */
  onHashChange() {
    const app = this.app;
    const own = app.store.view.ownHash;
    if (location.hash === own) return;
    const param = hashScenarioParam();
    if (param === null) return;
    // The scenario the page itself last wrote (only another parameter, such
    // as lesson=N, differs): nothing to load, and the run keeps its time.
    if (param === hashScenarioParam(own)) return;
    let text = null;
    try {
      text = base64urlDecode(decodeURIComponent(param));
      if (!app.whole && needsGeneralEngine(text)) {
        app.useWholeModule().then(() => this.onHashChange(), (err) => showFailure(err, 'The whole module could not load'));
        return;
      }
      const doc = app.wasm.parseScenario(text);
      app.pause();
      app.replaceDoc(doc);
      // This entry's hash is now ours: a later Back/Forward to another
      // entry must be seen as a change.
      app.store.setView({ ownHash: location.hash });
    } catch (err) {
      app.notices.unreadable({ source: 'link', error: err.message || String(err), raw: text ?? location.hash }, 'current');
    }
  }

  /** Copies the link that reproduces the scenario (a lesson's own link
   *  while a lesson names one, App.linkOverride). */
  async copyLink() {
    const app = this.app;
    this.saveNow();
    const custom = app.linkOverride?.() ?? null;
    const url = custom?.url ?? location.href;
    try {
      await navigator.clipboard.writeText(url);
      app.notice('info', 'Link copied', custom?.message ?? 'The link reproduces this scenario, fuzzy parameters included.', { timeout: 3000 });
    } catch {
      app.notice('info', 'Copy this link', url, { raw: url, rawName: 'link.txt' });
    }
  }
}
