// @ts-check
// The toolbar above the scene: play, step, reset, speed, the overlays, the
// preset menu, add/delete obstacle, fit, undo's neighbours, import, export
// and share.
//
// Its controls show the store's view (shared/store.js): the Play button's
// label, the speed menu and the overlay boxes follow `view.playing`,
// `view.speed` and `view.overlays` whoever changed them (the keyboard, a
// lesson step, the console), and a control the user changes updates the
// store. The preset menu follows the document.

import { h, download, safeFileName } from '../shared/dom.js';
import { freeSpot } from '../scene/placement.js';
import { select } from '../shared/store.js';

/** The preset menu's entry for a scenario that is not (or no longer) a preset. */
export const CUSTOM = '__custom';

export class Toolbar {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
  }

  /** Binds the controls and subscribes them to the store. */
  mount() {
    const app = this.app;
    const { store } = app;
    const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
    $('btn-play').addEventListener('click', () => (app.playing ? app.pause() : app.play()));
    $('btn-step').addEventListener('click', () => app.stepN(1));
    $('btn-reset').addEventListener('click', () => app.reset());
    const speed = /** @type {HTMLSelectElement} */ ($('speed-select'));
    // The menu's initial choice (index.html) is the page's starting speed.
    store.setView({ speed: Number(speed.value) });
    speed.addEventListener('change', () => store.setView({ speed: Number(speed.value) }));
    $('btn-add-obstacle').addEventListener('click', () => {
      // Near the view's centre, where the user will see it, but not on top
      // of another obstacle, the start, the goal or a robot (placement.js).
      const r = app.edits.newObstacleRadius();
      const [x, y] = freeSpot(app, r);
      app.edits.addObstacle(x, y);
    });
    $('btn-delete').addEventListener('click', () => app.edits.deleteSelected());
    $('btn-fit').addEventListener('click', () => app.scene.fit());
    const overlay = /** @type {HTMLInputElement} */ ($('chk-overlay'));
    const inflated = /** @type {HTMLInputElement} */ ($('chk-inflated'));
    overlay.addEventListener('change', () => store.setOverlays({ planner: overlay.checked }));
    inflated.addEventListener('change', () => store.setOverlays({ inflated: inflated.checked }));
    $('chk-eplot').addEventListener('change', (e) => {
      const on = /** @type {HTMLInputElement} */ (e.target).checked;
      app.plots.showE = on;
      $('fig-e').hidden = !on;
      app.invalidate('plots');
    });
    $('btn-reset-preset').addEventListener('click', () => app.documents.loadPreset(app.lastPreset, { reset: true }));
    $('btn-export').addEventListener('click', () => {
      download(safeFileName(app.doc.name, '.json'), app.wasm.scenarioToJson(app.doc) + '\n');
    });
    $('btn-share').addEventListener('click', () => app.keeping.copyLink());
    const file = /** @type {HTMLInputElement} */ ($('file-import'));
    // A real button opens the file picker, so keyboard focus lands on
    // something visible (the input itself is hidden and out of the tab order).
    $('btn-import').addEventListener('click', () => file.click());
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      file.value = '';
      if (!f) return;
      const text = await f.text();
      app.documents.importText(text, f.name);
    });
    document.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
      if (e.key === ' ' && e.target === document.body) { e.preventDefault(); app.playing ? app.pause() : app.play(); }
    });

    // The controls follow the store.
    store.subscribe(select.playing, (playing) => {
      const b = $('btn-play');
      b.textContent = playing ? 'Pause' : 'Play';
      b.setAttribute('aria-pressed', String(playing));
    });
    store.subscribe(select.speed, (v) => {
      // A speed the menu does not list (a lesson step's) leaves it blank
      // rather than showing another speed.
      speed.value = String(v);
    });
    store.subscribe(select.overlays, (o) => {
      overlay.checked = o.planner;
      inflated.checked = o.inflated;
    });

    const menu = /** @type {HTMLSelectElement} */ ($('preset-select'));
    this.fillPresets();
    menu.addEventListener('change', () => { if (menu.value !== CUSTOM) app.documents.loadPreset(menu.value); });
    store.subscribe(select.docVersion, () => this.syncPresetMenu());
    store.subscribe((s) => s.view.preset, () => this.syncPresetMenu());
  }

  /** The preset menu's entries: the module's presets (the whole module's
   *  list adds those with general controllers, e.g. `mamdani`). */
  fillPresets() {
    const menu = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    menu.replaceChildren(
      ...this.app.presetList.map((p) => h('option', { value: p.name, title: p.description, text: p.name })),
      h('option', { value: CUSTOM, text: 'custom', disabled: true, title: 'This scenario is not one of the presets (edited, imported or from a link)' }),
    );
    this.syncPresetMenu();
  }

  /** The preset menu says which preset this is, or "custom": a scenario
   *  from a link or an edit must not look like the preset it started from. */
  syncPresetMenu() {
    const app = this.app;
    if (!app.doc) return;
    const menu = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    const name = app.documents.presetOf(app.doc);
    menu.value = name ?? CUSTOM;
    const reset = document.getElementById('btn-reset-preset');
    reset.title = `Load the preset “${app.lastPreset}” (the browser's Back button brings this scenario back)`;
    menu.title = name ? (app.presetList.find((p) => p.name === name)?.description ?? '')
      : `Custom scenario (edited, imported or from a link); Reset to preset loads “${app.lastPreset}”`;
  }
}
