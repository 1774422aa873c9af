// @ts-check
// Documents from outside the page's own edits: the presets (the preset
// menu, Reset to preset) and imported scenario files. Each replaces the
// scenario so that nothing is lost: the current document stays in the
// browser history (its URL hash), the new one gets a history entry of its
// own, and Back brings the old one back (web/README.md, "Keeping and
// sharing"). A file that cannot be read is refused in one notice that
// keeps its text.

import { needsGeneralEngine } from './controllers.js';
import { withSubject } from './messages.js';

export class Documents {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** Each preset's JSON, to tell whether a document is one unedited. @type {Map<string, string> | null} */
    this.presetJson = null;
  }

  /** The module changed (its presets may differ): ask again. */
  forgetPresets() {
    this.presetJson = null;
  }

  /** The preset the document is, unedited (its normalised form), or null.
   * @param {Scenario} doc
   * @returns {string | null}
   */
  presetOf(doc) {
    const app = this.app;
    if (!this.presetJson) {
      // A preset is already in its normalised form (the core's
      // presets_validate_and_round_trip test), so it is not validated again.
      this.presetJson = new Map(app.presetList.map((p) => [p.name, JSON.stringify(app.wasm.preset(p.name))]));
    }
    const json = JSON.stringify(doc);
    return app.presetList.find((p) => this.presetJson.get(p.name) === json)?.name ?? null;
  }

  /** Replaces the scenario by a user's choice (preset, reset, import, a
   *  batch episode opened) keeping the old one in the browser history;
   *  whether the scenario changed.
   * @param {Scenario} doc
   * @returns {boolean}
   */
  replaceKeepingHistory(doc) {
    const app = this.app;
    const before = app.doc;
    app.persistNow(); // the current entry's URL holds the current document
    app.pause();
    app.replaceDoc(doc);
    const changed = JSON.stringify(before) !== JSON.stringify(app.doc);
    if (changed) app.persistNow({ push: true });
    return changed;
  }

  /** Loads preset `name`. `reset` (the Reset to preset button) offers to
   *  bring back a custom scenario it replaced.
   * @param {string} name
   * @param {{reset?: boolean}} [options]
   */
  loadPreset(name, { reset = false } = {}) {
    const app = this.app;
    app.store.setView({ preset: name });
    const custom = this.presetOf(app.doc) === null;
    const changed = this.replaceKeepingHistory(app.wasm.preset(name));
    if (reset && changed && custom) {
      app.notice('info', `Loaded the preset “${name}”`, 'The previous scenario is one step back in the browser history.', {
        id: 'reset-preset', timeout: 8000, action: { text: 'Bring it back', onclick: () => history.back() },
      });
    }
  }

  /** Loads a scenario file's text (Import JSON, or a file dropped on the page).
   * @param {string} text
   * @param {string} fileName
   * @returns {void | Promise<void>} a promise when the file waits for the whole module
   */
  importText(text, fileName) {
    const app = this.app;
    if (!app.whole && needsGeneralEngine(text)) {
      return app.useWholeModule().then(() => this.importText(text, fileName), (err) => {
        app.notice('error', `Could not import ${fileName}`, err.message || String(err));
      });
    }
    try {
      const doc = app.wasm.parseScenario(text);
      this.replaceKeepingHistory(doc);
      app.notice('info', 'Imported', `Loaded “${doc.name}” from ${fileName}.`, { timeout: 4000, id: 'imported' });
    } catch (err) {
      app.notice('error', `Could not import ${fileName}`, withSubject(err.message || String(err), 'the file'), { raw: text, rawName: 'unreadable-import.json' });
    }
  }
}
