// @ts-check
// The lesson card: title, progress, the step's text with live figures, the
// task and its "done" text, notes when the scene or run has changed, and the
// Back / Next / Leave buttons. DOM only; the controller (index.js) decides
// what to show. All text goes in through textContent (lesson files are user
// input).

import { h } from '../shared/dom.js';
import { formatValue, isRunSource } from './placeholders.js';

/** @typedef {import('./validate.js').Lesson} Lesson */
/** @typedef {import('./validate.js').OptionalStep} OptionalStep */
/** @typedef {import('./placeholders.js').TextPart} TextPart */

/**
 * A live figure on the card: a placeholder's span and what it shows.
 * @typedef {object} Figure
 * @property {HTMLElement} el its span
 * @property {string} source
 * @property {string} format
 * @property {string} group where it is: 'text', 'prompt' or 'done'
 * @property {unknown} value the raw value shown (undefined: none yet)
 * @property {string | null} text the text shown
 * @property {boolean} stale read from a run that began before the last edit
 * @property {boolean} frozen kept at its value from before the task's edit
 */

/**
 * What the card's controls ask of the controller (index.js).
 * @typedef {object} PanelHooks
 * @property {() => void} back
 * @property {() => void} next
 * @property {() => void} leave
 * @property {(i: number) => void} go
 * @property {(k: number) => void} goOptional
 * @property {() => void} resetRun
 * @property {() => void} restage
 * @property {(file: File) => void} loadFile
 */

/** The text's and the prompt's figures as they were (LessonPanel.values).
 * @typedef {{f: Figure, value: unknown, stale: boolean}[]} Baseline */

/** Where each highlight name lives on the page: an element id, and the
 *  ancestor to outline (so a canvas's caption is outlined with it). A name
 *  whose element is not on the page (e.g. a panel not built yet) is skipped.
 * @type {Record<string, string[]>} */
const PLACES = {
  scene: ['scene', '.scene-wrap'],
  legend: ['legend'],
  explain: ['explain'],
  transport: ['btn-play', '.transport'],
  timeline: ['timeline'],
  metrics: ['metrics', '.metrics-panel'],
  warnings: ['warnings'],
  'omega-plot': ['plot-omega', 'figure'],
  'x-plot': ['plot-x', 'figure'],
  'y-plot': ['plot-y', 'figure'],
  'e-plot': ['plot-e', 'figure'],
  planner: ['in-mode', '.form-grid'],
  controllers: ['chk-saturation', 'fieldset'],
  fuzzy: ['fuzzy-title', '.panel'],
  memberships: ['mf-canvas', 'figure'],
  consequents: ['cons-canvas', 'figure'],
  eq9: ['eq9'],
  rules: ['rules', '.table-wrap'],
  curve: ['curve-canvas', 'figure'],
  surface: ['surface-canvas', 'figure'],
  batch: ['batch-panel'],
  tune: ['tune-panel'],
};

/** The element outlined for the highlight `name`, or null.
 * @param {string} name
 * @returns {Element | null} */
export function highlightElement(name) {
  const [id, up] = PLACES[name] ?? [];
  const el = id ? document.getElementById(id) : null;
  if (!el) return null;
  return (up && el.closest(up)) || el;
}

export class LessonPanel {
  /** `on` = {back, next, leave, go(i), goOptional(k), resetRun, restage, loadFile(file)}
   * @param {PanelHooks} on */
  constructor(on) {
    this.on = on;
    /** @type {Figure[]} */
    this.figures = [];
    /** @type {Element[]} */
    this.highlighted = [];
    /** @param {string} text @param {string} cls @param {() => void} onclick @param {Record<string, string>} [extra] */
    const btn = (text, cls, onclick, extra = {}) => /** @type {HTMLButtonElement} */ (h('button', { type: 'button', class: cls, text, onclick, ...extra }));
    this.titleEl = h('h2', { id: 'lesson-title', class: 'lesson-step-title' });
    this.lessonName = h('span', { class: 'lesson-name' });
    this.counter = h('span', { class: 'lesson-counter', 'aria-live': 'off' });
    this.dots = h('ol', { class: 'lesson-dots', 'aria-label': 'Steps' });
    this.text = h('p', { class: 'lesson-text' });
    this.beforeLabel = h('span', { class: 'lesson-before', text: 'Before your change: ', hidden: true });
    this.prompt = h('p', { class: 'lesson-prompt' });
    this.doneText = h('p', { class: 'lesson-done-text' });
    this.doneBox = h('div', { class: 'lesson-done', role: 'status', 'aria-live': 'polite' });
    // The step's own action on the card (index.js fills it): Play for a play
    // task, so the student need not scroll away from what to watch.
    this.actions = h('div', { class: 'lesson-actions', role: 'group', 'aria-label': 'Do it from here', hidden: true });
    this.taskBox = h('div', { class: 'lesson-task' },
      h('p', { class: 'lesson-task-label', text: 'Your turn' }), this.prompt, this.actions, this.doneBox);
    // Always in sight (outside the scrolling body), on a phone too.
    this.badge = h('span', { class: 'lesson-badge', text: '✓ Done', hidden: true, 'aria-hidden': 'true' });
    this.changedNote = h('p', { class: 'lesson-note', hidden: true },
      h('span', { text: 'You have changed this step\u2019s scene, so the figures above are those of your version. ' }),
      btn('Set this step up again', 'link', () => this.on.restage()));
    // A main step's optional side steps (lesson.optional), offered under its
    // task; Next passes them by.
    this.optionalBox = h('div', { class: 'lesson-optional', hidden: true });
    // While an optional step waits for the whole wasm module.
    this.loading = h('p', { class: 'lesson-loading', role: 'status', hidden: true });
    this.staleNote = h('p', { class: 'lesson-note', hidden: true },
      h('span', { text: 'The run so far began before your last change, so its figures (marked ≈) mix old and new settings. ' }),
      btn('Re-run from t = 0', 'link', () => this.on.resetRun()));
    this.backBtn = btn('← Back', '', () => this.on.back(), { 'aria-keyshortcuts': 'ArrowLeft' });
    this.nextBtn = btn('Next →', 'primary', () => this.on.next(), { 'aria-keyshortcuts': 'ArrowRight' });
    this.leaveBtn = btn('Leave lesson', '', () => this.on.leave(), { 'aria-keyshortcuts': 'Escape', title: 'Back to your own scenario, as you left it (Esc)' });
    this.minBtn = btn('–', 'lesson-min', () => this.toggleMin(), { 'aria-label': 'Minimise the lesson', 'aria-expanded': 'true', title: 'Minimise / expand' });
    const fileInput = /** @type {HTMLInputElement} */ (h('input', { id: 'lesson-file', class: 'visually-hidden', type: 'file', accept: '.json,application/json' }));
    fileInput.addEventListener('change', () => {
      const f = fileInput.files?.[0];
      fileInput.value = '';
      if (f) this.on.loadFile(f);
    });
    // Focusable, so that a keyboard can scroll it when the text is long.
    this.body = h('div', { class: 'lesson-body', tabindex: '0', role: 'group', 'aria-label': 'Step text and task' },
      this.text, this.taskBox, this.optionalBox, this.loading, this.changedNote, this.staleNote);
    this.root = h('section', {
      id: 'lesson', class: 'lesson', tabindex: '-1', role: 'region', 'aria-labelledby': 'lesson-title',
      'aria-roledescription': 'lesson', hidden: true,
    },
    h('div', { class: 'lesson-head' },
      h('div', { class: 'lesson-head-text' }, h('span', { class: 'lesson-kicker' }, 'Lesson · ', this.lessonName), this.titleEl),
      this.minBtn),
    h('div', { class: 'lesson-progress' }, this.counter, this.dots, this.badge),
    this.body,
    h('div', { class: 'lesson-nav' }, this.backBtn, this.nextBtn, h('span', { class: 'lesson-spacer' }), this.leaveBtn),
    h('div', { class: 'lesson-foot' },
      h('label', { class: 'button-like link', for: 'lesson-file', title: 'Load a lesson file you wrote (docs/lesson.md)', text: 'Open a lesson file…' }),
      fileInput,
      h('span', { class: 'lesson-keys muted', text: '←/→ steps · Esc leaves' })));
    this.root.addEventListener('keydown', (/** @type {KeyboardEvent} */ e) => this.onKey(e));
    document.body.append(this.root);
  }

  /** @param {KeyboardEvent} e */
  onKey(e) {
    const t = e.target;
    const typing = t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement;
    if (e.key === 'Escape') { e.preventDefault(); this.on.leave(); return; }
    if (typing || e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'ArrowRight') { e.preventDefault(); this.on.next(); }
    if (e.key === 'ArrowLeft') { e.preventDefault(); this.on.back(); }
  }

  /** @param {boolean} [force] minimised or not; else the other way */
  toggleMin(force) {
    const min = force ?? !this.root.classList.contains('minimised');
    this.root.classList.toggle('minimised', min);
    this.minBtn.textContent = min ? '+' : '–';
    this.minBtn.setAttribute('aria-label', min ? 'Expand the lesson' : 'Minimise the lesson');
    this.minBtn.setAttribute('aria-expanded', String(!min));
  }

  /** @param {boolean} open */
  show(open) {
    this.root.hidden = !open;
    document.body.classList.toggle('lesson-open', open);
    if (!open) this.clearHighlights();
  }

  /** Builds the card for step `i` of `lesson`, or, when `opt` is a number,
   *  for its optional step `opt` (which follows step `i`).
   * @param {Lesson} lesson
   * @param {number} i
   * @param {Set<number | string>} doneSet the done steps' keys (index.js doneKey)
   * @param {number | null} [opt] */
  showStep(lesson, i, doneSet, opt = null) {
    const optional = lesson.optional ?? [];
    const step = opt === null ? lesson.steps[i] : optional[opt];
    const n = lesson.steps.length;
    this.lessonName.textContent = lesson.title;
    this.titleEl.textContent = step.title;
    // On a phone the title says "Optional" already: the counter keeps to "after N".
    if (opt === null) this.counter.textContent = `Step ${i + 1} of ${n}`;
    else this.counter.replaceChildren(h('span', { class: 'lesson-opt-word', text: 'Optional · ' }), `after ${i + 1}`);
    this.root.classList.toggle('is-optional', opt !== null);
    // One dot per main step (its number); an optional step's dot, marked
    // "+", sits beside the dot of the step it follows, in the same item, so
    // the dots' items stay one per main step.
    this.dots.replaceChildren(...lesson.steps.map((s, k) => {
      const b = h('button', {
        type: 'button', class: 'lesson-dot', text: String(k + 1),
        'aria-label': `Step ${k + 1}: ${s.title}${doneSet.has(k) ? ' (done)' : ''}`,
        title: s.title, onclick: () => this.on.go(k),
      });
      if (k === i && opt === null) b.setAttribute('aria-current', 'step');
      if (doneSet.has(k)) b.classList.add('done');
      const extra = optional.map((o, j) => /** @type {[OptionalStep, number]} */ ([o, j])).filter(([o]) => o.after === k).map(([o, j]) => {
        const done = doneSet.has(`optional-${j}`);
        const d = h('button', {
          type: 'button', class: 'lesson-opt-dot', text: '+', 'data-optional': o.id,
          'aria-label': `Optional step after step ${k + 1}: ${o.title}${done ? ' (done)' : ''}`,
          title: `Optional: ${o.title}`, onclick: () => this.on.goOptional(j),
        });
        if (j === opt) d.setAttribute('aria-current', 'step');
        if (done) d.classList.add('done');
        return d;
      });
      return h('li', {}, b, ...extra);
    }));
    const offers = opt === null ? optional.map((o, j) => /** @type {[OptionalStep, number]} */ ([o, j])).filter(([o]) => o.after === i) : [];
    this.optionalBox.replaceChildren(...offers.map(([o, j]) => h('p', {},
      h('span', { class: 'lesson-optional-label', text: 'Optional side step: ' }),
      h('button', { type: 'button', class: 'link lesson-optional-go', text: `${o.title} →`, onclick: () => this.on.goOptional(j) }),
      h('span', { class: 'muted', text: ' (or skip it: Next goes on to the next step)' }))));
    this.optionalBox.hidden = offers.length === 0;
    this.figures = [];
    this.text.classList.remove('frozen');
    this.beforeLabel.hidden = true;
    this.text.replaceChildren(this.beforeLabel, ...this.build(step.parts, 'text'));
    this.taskBox.hidden = step.task.kind === 'none' && !step.task.promptParts;
    this.prompt.replaceChildren(...this.build(step.task.promptParts ?? [], 'prompt'));
    this.doneParts = step.task.doneParts ?? null;
    /** The done state shown (null: not yet shown for this step). @type {boolean | null} */
    this.doneShown = null;
    this.setDone(false);
    this.backBtn.disabled = i === 0 && opt === null;
    this.nextBtn.textContent = i === n - 1 ? 'Finish' : 'Next →';
    this.nextBtn.title = i === n - 1 ? 'Leave the lesson and go back to your own scenario' : '';
    this.body.scrollTop = 0;
  }

  /** Marks the dot of main step `i` (or of optional step `opt`) done.
   * @param {number} i @param {number | null} opt @param {string} title */
  markDone(i, opt, title) {
    const item = this.dots.children[i];
    const dot = opt === null ? item?.firstElementChild : item?.querySelector('.lesson-opt-dot[aria-current]');
    if (!dot) return;
    dot.classList.add('done');
    dot.setAttribute('aria-label', opt === null ? `Step ${i + 1}: ${title} (done)` : `Optional step after step ${i + 1}: ${title} (done)`);
  }

  /** Says that an optional step is being set up (the whole module loading), or clears it.
   * @param {string | null} title */
  setLoading(title) {
    this.loading.hidden = title === null;
    this.loading.textContent = title === null ? '' : `Loading the general fuzzy engine for “${title}”…`;
  }

  /** Text parts → nodes; each placeholder becomes a live figure span.
   * @param {TextPart[]} parts @param {string} group */
  build(parts, group) {
    return parts.map((p) => {
      if (typeof p === 'string') return document.createTextNode(p);
      const el = h('span', { class: 'lesson-fig', 'data-source': p.source, 'data-format': p.format, 'data-group': group, text: '…' });
      this.figures.push({ el, source: p.source, format: p.format, group, value: undefined, text: null, stale: false, frozen: false });
      return el;
    });
  }

  /** The text's and the prompt's figures as they are now (for `freeze`).
   * @returns {Baseline} */
  values() {
    return this.figures.filter((f) => f.group !== 'done').map((f) => ({ f, value: f.value, stale: f.stale }));
  }

  /**
   * Once a task that changes the scene is done, the step's text describes
   * the scene *before* the change: its figures keep the live values they had
   * then (`baseline`, from values()) and the text says so; the done text
   * carries the live figures of the scene now.
   * @param {Baseline} baseline
   */
  freeze(baseline) {
    for (const { f, value, stale } of baseline) {
      if (!this.figures.includes(f)) continue;
      f.frozen = true;
      f.value = value;
      f.text = formatValue(value, f.format);
      f.stale = stale;
      f.el.textContent = stale ? `≈${f.text}` : f.text;
      f.el.dataset.frozen = 'true';
      if (value === undefined) f.el.removeAttribute('data-value'); else f.el.dataset.value = JSON.stringify(value);
    }
    this.text.classList.add('frozen');
    this.beforeLabel.hidden = false;
  }

  /** The step's own action buttons on the card (none: hidden). @param {HTMLElement[]} nodes */
  setActions(nodes) {
    this.actions.replaceChildren(...nodes);
    this.actions.hidden = nodes.length === 0;
  }

  /** @param {boolean} done */
  setDone(done) {
    if (done === this.doneShown) return;
    this.doneShown = done;
    this.taskBox.classList.toggle('is-done', done);
    this.badge.hidden = !done;
    if (done && this.doneParts) {
      this.doneText.replaceChildren(...this.build(this.doneParts, 'done'));
      this.doneBox.replaceChildren(h('strong', { class: 'lesson-check', text: '✓ Done. ' }), this.doneText);
      // The payoff of the step: its ✓ at the top of the card's text, in
      // sight without scrolling inside the card (the text above it has
      // been read).
      requestAnimationFrame(() => {
        const body = this.body;
        const box = this.doneBox.getBoundingClientRect();
        const view = body.getBoundingClientRect();
        if (box.bottom > view.bottom || box.top < view.top) body.scrollTop += box.top - view.top - 4;
      });
    } else {
      // Drop the done text's figures, which are no longer shown.
      if (this.doneParts) this.figures = this.figures.filter((f) => !this.doneText.contains(f.el));
      this.doneBox.replaceChildren();
    }
  }

  /** Fills every figure from `read(source)`; `stale` marks run figures.
   * @param {(source: string) => unknown} read @param {boolean} stale */
  updateFigures(read, stale) {
    for (const f of this.figures) {
      if (f.frozen) continue;
      const v = read(f.source);
      const text = formatValue(v, f.format);
      const isStale = stale && isRunSource(f.source);
      if (text !== f.text || isStale !== f.stale) {
        f.el.textContent = isStale ? `≈${text}` : text;
        f.text = text;
        f.stale = isStale;
        f.el.classList.toggle('stale', isStale);
      }
      f.value = v;
      if (v === undefined) {
        f.el.removeAttribute('data-value');
        f.el.dataset.missing = 'true';
      } else {
        const json = JSON.stringify(v);
        if (f.el.dataset.value !== json) f.el.dataset.value = json;
        delete f.el.dataset.missing;
      }
    }
  }

  /** @param {boolean} changed @param {boolean} stale */
  setNotes(changed, stale) {
    this.changedNote.hidden = !changed;
    this.staleNote.hidden = !stale;
  }

  /** Outlines the step's panels, brings the first (what the step is about)
   *  into view with as many of the others as fit, and docks the card where
   *  it hides least of them, the first above all.
   * @param {string[]} names */
  highlight(names) {
    this.clearHighlights();
    const els = names.map(highlightElement).filter(Boolean);
    for (const el of els) el.classList.add('lesson-highlight');
    this.highlighted = els;
    const first = els[0];
    if (first) {
      const H = window.innerHeight;
      // Below 640 px the card is a bottom sheet: only the space above it counts.
      const sheet = this.sheet() ? this.root.getBoundingClientRect().height : 0;
      const room = H - sheet - 24;
      const rects = els.map((el) => el.getBoundingClientRect());
      let top = rects[0].top, bottom = rects[0].bottom;
      for (const r of rects.slice(1)) {
        const t = Math.min(top, r.top), b = Math.max(bottom, r.bottom);
        if (b - t <= room) { top = t; bottom = b; }
      }
      if (bottom - top > room) window.scrollBy({ top: rects[0].top - 12, behavior: 'instant' });
      else if (top < 12 || bottom > H - sheet - 12) {
        // The group in the middle of the room left by the card.
        window.scrollBy({ top: top - 12 - Math.max(0, (room - (bottom - top)) / 2), behavior: 'instant' });
      }
    }
    this.dock(els);
  }

  /** Whether the card is a bottom sheet (a phone). */
  sheet() {
    return window.matchMedia('(max-width: 640px)').matches;
  }

  /** Docks the card in the corner where it hides least of `els`, counting
   *  the first (what the step is about) four times.
   * @param {Element[]} els */
  dock(els) {
    if (this.sheet()) { this.root.dataset.dock = 'right'; this.root.dataset.dockV = 'bottom'; return; }
    const card = this.root.getBoundingClientRect();
    const W = document.documentElement.clientWidth, H = window.innerHeight;
    const rects = els.map((el) => el.getBoundingClientRect());
    /** @param {number} x0 @param {number} y0 */
    const cover = (x0, y0) => {
      const x1 = x0 + card.width, y1 = y0 + card.height;
      let sum = 0;
      rects.forEach((r, k) => {
        const w = Math.min(x1, r.right) - Math.max(x0, r.left);
        const hh = Math.min(y1, r.bottom) - Math.max(y0, r.top);
        if (w > 0 && hh > 0) sum += w * hh * (k === 0 ? 4 : 1);
      });
      return sum;
    };
    /** @type {[string, string, number, number][]} */
    const corners = [
      ['right', 'bottom', W - 14 - card.width, H - 14 - card.height],
      ['left', 'bottom', 14, H - 14 - card.height],
      ['right', 'top', W - 14 - card.width, 14],
      ['left', 'top', 14, 14],
    ];
    let best = corners[0], least = Infinity;
    for (const c of corners) {
      const a = cover(c[2], c[3]);
      if (a < least - 1) { least = a; best = c; }
    }
    this.root.dataset.dock = best[0];
    this.root.dataset.dockV = best[1];
  }

  clearHighlights() {
    for (const el of this.highlighted) el.classList.remove('lesson-highlight');
    this.highlighted = [];
  }
}
