// @ts-check
// Controller files (spec §10): import a MATLAB .fis or fuzzylite .fll file by
// button or by dropping it on the page (a dropped scenario or lesson .json
// opens too), export the fuzzy controller as
// FIS or FLL, and the console API playground.importController /
// playground.exportController. Parsing and printing happen in wasm, in the
// code `fuzzynav import` / `fuzzynav export` run, so the page's bytes are the
// CLI's; this module only moves files and shows messages. The formats are in
// the whole wasm module, not the lean first-frame one, so the first import or
// export loads it (loadFullWasm) and the console API's two functions return
// promises.

import { download, safeFileName } from '../shared/dom.js';
import { loadFullWasm } from '../wasm-full.js';
import { fieldNote, clearFieldNote } from '../shared/field-note.js';
import { withFuzzyOf, writableFuzzy, isGeneral } from '../shared/controllers.js';

const EXTENSIONS = /\.(fis|fll)$/i;
const JSON_FILE = /\.json$/i;

/** What wasm importController gives back (crates/fuzzynav-web/src/files.rs):
 *  the scenario with the file's controller in it, and the reader's warnings.
 *  @typedef {{scenario: Scenario, warnings: string[]}} Imported */
/** What wasm importGeneral gives back: the scenario with the file's engine
 *  added as a general controller, and that controller's name.
 *  @typedef {{scenario: Scenario, name: string}} ImportedGeneral */

/** Whether a JSON text is a lesson file (docs/lesson.md) rather than a scenario.
 * @param {string} text
 * @returns {boolean}
 */
function isLessonText(text) {
  try {
    const obj = JSON.parse(text);
    return obj !== null && typeof obj === 'object' && obj.format === 'fuzzynav-lesson';
  } catch {
    return false;
  }
}

export class ControllerFiles {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** @param {string} id */
    const $ = (id) => document.getElementById(id);
    $('btn-export-fis')?.addEventListener('click', () => this.download('fis'));
    $('btn-export-fll')?.addEventListener('click', () => this.download('fll'));
    const input = /** @type {HTMLInputElement} */ ($('file-import-controller'));
    // A real button opens the picker (as Import JSON does), so Tab lands on
    // something visible with a focus ring, not on the hidden file input.
    $('btn-import-controller')?.addEventListener('click', () => input?.click());
    input?.addEventListener('change', async () => {
      const f = input.files?.[0];
      input.value = '';
      // A refusal is said next to the Import button, where the user is.
      if (f) this.importFile(f, /** @type {HTMLElement | null} */ (input.closest('.controller-files')));
    });
    // Dropping a .fis/.fll anywhere on the page imports it; other files are
    // left to the browser's default only if they are not files at all.
    document.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types?.includes('Files')) {
        e.preventDefault();
        e.dataTransfer.dropEffect = 'copy';
        document.body.classList.add('dropping');
      }
    });
    document.addEventListener('dragleave', (e) => {
      if (e.target === document.documentElement || e.relatedTarget === null) document.body.classList.remove('dropping');
    });
    document.addEventListener('drop', (e) => {
      const files = [...(e.dataTransfer?.files ?? [])];
      if (!files.length) return;
      e.preventDefault();
      document.body.classList.remove('dropping');
      this.dropped(files);
    });
  }

  /** Files dropped on the page: a controller file is imported, a JSON file
   *  opens as Import JSON would (or as a lesson, if it is one). One file is
   *  opened per drop; the others are named, not silently ignored.
   * @param {File[]} files at least one
   */
  async dropped(files) {
    const app = this.app;
    const [f, ...rest] = files;
    if (rest.length) {
      const names = rest.map((r) => r.name).join(', ');
      app.notice('warn', `${files.length} files dropped`, `Only the first, ${f.name}, was opened; drop one file at a time (not opened: ${names}).`, { id: 'drop-several', timeout: 12000 });
    }
    if (EXTENSIONS.test(f.name)) {
      await this.importFile(f);
    } else if (JSON_FILE.test(f.name) || f.type === 'application/json') {
      let text;
      try {
        text = await f.text();
      } catch (err) {
        app.notice('error', `Could not read ${f.name}`, err.message || String(err));
        return;
      }
      if (isLessonText(text) && window.playground?.lessonLoad) {
        try {
          await window.playground.lessonLoad(text);
        } catch (err) {
          app.notice('error', `Could not open the lesson ${f.name}`, err.message || String(err));
        }
        return;
      }
      app.documents.importText(text, f.name);
    } else {
      app.notice('error', `Could not open ${f.name}`, 'Drop a scenario .json, or a MATLAB .fis or fuzzylite .fll controller file.');
    }
  }

  /** A file from the button or a drop: its bytes go to wasm as they are, so
   *  a file that is not UTF-8 is refused with the CLI's message. */
  /** @param {File} file @param {HTMLElement | null} [anchor] the control it came from: a refusal is said next to it */
  async importFile(file, anchor = null) {
    let bytes;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
    } catch (err) {
      this.app.notice('error', `Could not read ${file.name}`, err.message || String(err));
      return;
    }
    try {
      const warnings = await this.apply(bytes, file.name);
      const extra = warnings.length ? ` Warnings: ${warnings.join(' · ')}` : '';
      this.app.notice(warnings.length ? 'warn' : 'info', 'Imported', `Fuzzy controller from ${file.name}.${extra}`, { timeout: warnings.length ? 0 : 4000 });
    } catch (err) {
      const why = err.message || String(err);
      if (anchor?.isConnected) fieldNote(anchor, `Could not import ${file.name}: ${why}`, { kind: 'error' });
      else this.app.notice('error', `Could not import ${file.name}`, why);
      return;
    }
    if (anchor) clearFieldNote(anchor);
  }

  /** Imports into the current scenario as one edit; throws the CLI's message
   *  (`LINE: what is wrong`) and changes nothing on failure.
   * @param {Uint8Array} bytes the file as it is
   * @param {string} [fileName] its extension says the format
   * @returns {Promise<string[]>} the reader's warnings
   */
  async apply(bytes, fileName) {
    const w = await loadFullWasm();
    /** @type {Imported} */
    let result;
    try {
      result = w.importController(this.app.doc, bytes, String(fileName ?? ''));
    } catch (err) {
      // Not the paper's shape: any engine the general one reads comes in as
      // a general fuzzy controller of its own (spec §16), else the reader's
      // refusal stands.
      const general = this.general(w, bytes, String(fileName ?? ''));
      if (general.error === null) return this.applyGeneral(general.result);
      throw new Error(general.bound ? general.error : (err.message || String(err)));
    }
    // The imported controller goes where the fuzzy editor's edits go: the
    // picked named controller's own `fuzzy`, or the top-level one (spec §12).
    const fuzzy = result.scenario.fuzzy;
    const target = this.app.fuzzy.target;
    const ok = this.app.edit((d) => {
      const f = writableFuzzy(d, target);
      for (const k of /** @type {(keyof typeof f)[]} */ (Object.keys(f))) delete f[k];
      Object.assign(f, structuredClone(fuzzy));
      // Set shapes may need version 2 (the import raised it if so).
      d.version = Math.max(d.version ?? 1, result.scenario.version ?? 1);
    });
    if (!ok) throw new Error('the imported controller was refused by the scenario');
    this.app.persistNow();
    this.app.render();
    return result.warnings;
  }

  /** The file as the page's equivalent of `fuzzynav import FILE --as NAME
   *  --into <this scenario>` reads it (wasm importGeneral, the CLI's
   *  function; NAME: the engine's name, else the file's stem, made a valid
   *  and unused controller name). `bound`: the engine was read, and the
   *  scenario's validator refused it (its one line is the answer then, e.g.
   *  an input bound to no signal).
   * @param {Wasm} w @param {Uint8Array} bytes @param {string} fileName
   * @returns {{result: ImportedGeneral | null, error: string | null, bound: boolean}} */
  general(w, bytes, fileName) {
    if (typeof w.importGeneral !== 'function') return { result: null, error: 'no general engine in this build', bound: false };
    try {
      return { result: w.importGeneral(this.app.doc, bytes, fileName), error: null, bound: true };
    } catch (err) {
      const why = err.message || String(err);
      return { result: null, error: why, bound: /^controllers\[\d+\]/.test(why) };
    }
  }

  /** Puts the scenario importGeneral made on screen as one edit (the page
   *  switches to the whole module first, which runs it) and has the fuzzy
   *  editor pick the new controller, so Export writes it back.
   * @param {ImportedGeneral} result
   * @returns {Promise<string[]>} no warnings (the general reader gives none)
   */
  async applyGeneral(result) {
    await this.app.useWholeModule();
    const ok = this.app.edit((d) => {
      for (const k of /** @type {(keyof Scenario)[]} */ (Object.keys(d))) delete d[k];
      Object.assign(d, structuredClone(result.scenario));
    });
    if (!ok) throw new Error('the imported controller was refused by the scenario');
    const at = this.app.doc.controllers.findIndex((c) => typeof c !== 'string' && c.name === result.name);
    if (at >= 0) this.app.fuzzy.pick(at);
    this.app.persistNow();
    this.app.render();
    return [];
  }

  /** The file the CLI's `fuzzynav export SCENARIO --format F` prints (for a
   *  general controller, `… --controller NAME`).
   * @param {string} format 'fis' or 'fll' (wasm refuses any other)
   * @returns {Promise<string>}
   */
  async text(format) {
    const w = await loadFullWasm();
    try {
      const doc = this.app.doc;
      const target = this.app.fuzzy.target;
      const c = target === null ? null : doc.controllers[target];
      if (c && isGeneral(c) && typeof c !== 'string') return w.exportNamedController(doc, c.name, String(format));
      // The controller the fuzzy editor shows (a named one's own sets, too).
      return w.exportController(withFuzzyOf(doc, target), String(format));
    } catch (err) {
      throw new Error(err.message || String(err));
    }
  }

  /** Saves the controller as a .fis or .fll file; a failure is a notice.
   * @param {string} format 'fis' or 'fll'
   */
  async download(format) {
    try {
      download(safeFileName(this.app.doc.name, `.${format}`), await this.text(format), 'text/plain');
    } catch (err) {
      this.app.notice('error', `Could not export ${format.toUpperCase()}`, err.message || String(err));
    }
  }

  /** The console API's part (window.playground). */
  api() {
    return {
      /** Applies a .fis/.fll file's text as one edit; resolves to its
       *  warnings. Rejects with the CLI's message and changes nothing on failure.
       * @param {unknown} text checked here: the console can pass anything
       * @param {string} [fileName]
       * @returns {Promise<string[]>}
       */
      importController: async (text, fileName) => {
        if (typeof text !== 'string') throw new Error('importController: text must be a string');
        return this.apply(new TextEncoder().encode(text), fileName);
      },
      /** Resolves to the current controller as 'fis' or 'fll' text (the CLI's bytes).
       * @param {string} format
       */
      exportController: (format) => this.text(format),
    };
  }
}
