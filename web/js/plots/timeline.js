// @ts-check
// The timeline (spec §11): the page keeps the step SHOWN (Sim.shownStep,
// Sim.time) apart from the step SIMULATED (Sim.headStep). A scrubber under
// the scene goes from 0 to the furthest simulated time; dragging it, clicking
// or dragging on a time plot, or the time keys on the scene (←/→ one step,
// Shift ten, Home/End, Space play/pause, with nothing selected) show that
// step exactly as the run had it: wasm rebuilds the world there from its
// recording, so robots, obstacles, trails, the planner overlay, the rule
// viewer, Eq. 9 and the metrics are those of that step. Playing on from a
// past step replays the recorded run (the same bits) and then simulates.
// Also here: links that open at a time (#s=…&t=…), and the scene's text
// alternative (a polite, throttled live region).

import { fmtFixed } from '../shared/number-format.js';
import { hashFor } from '../shared/persist.js';
import { describeSelection } from '../scene/keys.js';

/** Least time between two announcements of the live region, ms. */
const ANNOUNCE_MS = 4000;
/** How soon the live region follows an edit or a new selection, ms: soon
 *  enough to answer the key that made it, late enough that a drag or a held
 *  arrow key is announced once it rests, not at every step. */
const EDIT_ANNOUNCE_MS = 400;

/** The `t` parameter of a hash, or null. */
export function hashTimeParam(hash = location.hash) {
  for (const part of hash.replace(/^#/, '').split('&')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq) === 't') return decodeURIComponent(part.slice(eq + 1));
  }
  return null;
}

/** Parses a time in seconds; throws an Error naming `what` on bad input.
 * @param {unknown} value what the caller gave (the console API takes anything)
 * @param {string} [what]
 * @returns {number} */
export function parseTime(value, what = 't') {
  const t = typeof value === 'string' && value.trim() !== '' ? Number(value) : value;
  if (typeof t !== 'number' || !Number.isFinite(t) || t < 0) {
    throw new Error(`${what} must be a finite number of seconds ≥ 0, got ${typeof value === 'string' ? JSON.stringify(value) : String(value)}`);
  }
  return t;
}

export class Timeline {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** @param {string} id */
    const $ = (id) => document.getElementById(id);
    this.range = /** @type {HTMLInputElement} */ ($('time-scrub'));
    this.readout = $('time-shown');
    this.live = $('scene-summary');
    this.lastAnnounce = 0;
    this.announceTimer = 0;
    this.lastSummary = '';
    this.shownKey = '';

    this.range.addEventListener('pointerdown', () => app.pause());
    this.range.addEventListener('input', () => {
      app.pause();
      this.seekStep(Number(this.range.value));
    });
    $('btn-latest').addEventListener('click', () => this.seekStep(app.sim.headStep()));
    $('btn-copy-link-t').addEventListener('click', () => this.copyLinkAtTime());
    // The scene's text alternative: its canvas is described by the live summary.
    $('scene').setAttribute('aria-describedby', 'scene-summary');

    // Clicking or dragging on a time plot seeks there.
    for (const id of ['plot-omega', 'plot-x', 'plot-y', 'plot-e']) {
      const c = /** @type {HTMLCanvasElement} */ ($(id));
      let down = false;
      /** @param {MouseEvent} e */
      const at = (e) => {
        const t = app.plots.timeAt(c, e.clientX);
        this.seekTime(Math.min(Math.max(0, t), app.sim.headTime()));
      };
      c.addEventListener('pointerdown', (e) => {
        down = true;
        app.pause();
        try { c.setPointerCapture(e.pointerId); } catch { /* synthetic events */ }
        at(e);
      });
      c.addEventListener('pointermove', (e) => { if (down) at(e); });
      for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) c.addEventListener(type, () => { down = false; });
      c.style.cursor = 'col-resize';
      c.title = 'Click or drag to show that time';
    }
  }

  /** Shows the run at time t (simulating up to it if needed); returns the time shown.
   * @param {unknown} t seconds, as the console API was given it
   * @returns {number} */
  seek(t) {
    const time = parseTime(t, 'seek: t');
    const app = this.app;
    const shown = app.sim.seek(time);
    this.afterSeek();
    return shown;
  }

  /** Like seek, for the page's own controls (already valid, clamped to what is simulated).
   * @param {number} t s */
  seekTime(t) {
    this.app.sim.seek(t);
    this.afterSeek();
  }

  /** @param {number} k the step to show */
  seekStep(k) {
    this.app.sim.seekStep(k);
    this.afterSeek();
  }

  afterSeek() {
    const app = this.app;
    app.acc = 0;
    app.afterSteps();
    app.render();
    this.announceSoon();
  }

  /** The scene's time keys (called by the scene's keydown when nothing is selected).
   * @param {KeyboardEvent} e
   * @returns {boolean} whether the key was taken */
  onKey(e) {
    const app = this.app;
    if (e.ctrlKey || e.metaKey || e.altKey) return false;
    const sim = app.sim;
    const k = sim.shownStep();
    let to = null;
    if (e.key === 'ArrowLeft') to = k - (e.shiftKey ? 10 : 1);
    else if (e.key === 'ArrowRight') to = k + (e.shiftKey ? 10 : 1);
    else if (e.key === 'Home') to = 0;
    else if (e.key === 'End') to = sim.headStep();
    else if (e.key === ' ') {
      e.preventDefault();
      if (app.playing) app.pause(); else app.play();
      return true;
    } else return false;
    e.preventDefault();
    app.pause();
    // → past the furthest step simulates one more step, as the Step button.
    this.seekStep(Math.max(0, to));
    return true;
  }

  /** Called by the app after an edit made while a past step was shown.
   * @param {number} t s */
  editedInPast(t) {
    this.app.notice('info', `Edited at t = ${fmtFixed(t, 1)} s`,
      'The steps after it were made without this change, so they were dropped: the run continues from here with it.',
      { timeout: 5000, id: 'edited-in-past' });
  }

  /** Opens at the link's time (#s=…&t=…), once at start and on every hash change. */
  openAtLinkTime() {
    const apply = () => {
      const raw = hashTimeParam();
      if (raw === null) return;
      try {
        const t = parseTime(raw, 'the link\'s time t');
        this.app.pause();
        const shown = this.seek(t);
        if (Math.abs(shown - t) > this.app.doc.dt / 2) {
          this.app.notice('info', 'Opened at the end of the run', `The link asks for t = ${raw} s; the run ends at t = ${fmtFixed(shown, 2)} s.`, { timeout: 5000 });
        }
      } catch (err) {
        this.app.notice('warn', 'Could not open the link at its time', `${err.message}; the run is shown from t = 0.`, { timeout: 8000 });
      }
    };
    apply();
    window.addEventListener('hashchange', apply);
  }

  /** The URL of the scenario at the time shown. */
  linkAtTime() {
    const app = this.app;
    app.persistNow();
    const t = app.sim.time();
    // Shortest decimal that rounds back to the same step.
    const text = String(Number(t.toFixed(6)));
    return location.href.split('#')[0] + hashFor(JSON.stringify(app.doc)) + '&t=' + text;
  }

  async copyLinkAtTime() {
    const url = this.linkAtTime();
    const t = fmtFixed(this.app.sim.time(), 1);
    try {
      await navigator.clipboard.writeText(url);
      this.app.notice('info', 'Link copied', `The link opens this scenario at t = ${t} s.`, { timeout: 3000 });
    } catch {
      this.app.notice('info', 'Copy this link', url, { raw: url, rawName: 'link.txt' });
    }
  }

  /** Every frame (from App.render): scrubber, readout, live region. */
  sync() {
    const sim = this.app.sim;
    const head = sim.headStep();
    const k = sim.shownStep();
    const key = `${head}|${k}|${this.app.docVersion}`;
    if (key === this.shownKey) return;
    this.shownKey = key;
    // An edit (a nudge, a deletion) is announced soon, not up to 4 s later
    // with the scene as it was before it.
    const edited = this.app.docVersion !== this.shownVersion;
    this.shownVersion = this.app.docVersion;
    const r = this.range;
    if (Number(r.max) !== head) r.max = String(head);
    if (Number(r.value) !== k) r.value = String(k);
    const t = sim.time();
    const tHead = sim.headTime();
    const past = k < head;
    const text = past
      ? `${fmtFixed(t, 2)} s · step ${k} of ${head}`
      : `${fmtFixed(t, 2)} s · step ${k} (latest)`;
    this.readout.title = past ? `Showing a past step; simulated up to ${fmtFixed(tHead, 2)} s` : 'Showing the furthest simulated step';
    this.readout.textContent = text;
    r.setAttribute('aria-valuetext', `t = ${fmtFixed(t, 2)} seconds, step ${k} of ${head}`);
    this.readout.dataset.past = past ? 'true' : 'false';
    this.announceSoon(edited);
  }

  /** The live region, at most every ANNOUNCE_MS, with the latest summary;
   *  after an edit or a new selection (`edited`), EDIT_ANNOUNCE_MS after the
   *  last of them.
   * @param {boolean} [edited]
   */
  announceSoon(edited = false) {
    if (edited) {
      clearTimeout(this.announceTimer);
      this.announceTimer = 0;
    } else if (this.announceTimer) {
      return;
    }
    const wait = edited ? EDIT_ANNOUNCE_MS : Math.max(250, ANNOUNCE_MS - (performance.now() - this.lastAnnounce));
    this.announceTimer = setTimeout(() => {
      this.announceTimer = 0;
      this.lastAnnounce = performance.now();
      const text = this.summary();
      if (text !== this.lastSummary) {
        this.lastSummary = text;
        this.live.textContent = text;
      }
    }, wait);
  }

  /** The time shown, the selection (where it is now), how many obstacles
   *  there are, and one sentence per robot: case, e and ω at the step shown. */
  summary() {
    const app = this.app;
    const st = app.sim.state();
    const parts = [`t = ${fmtFixed(st.t, 1)} s.`];
    if (app.selection) parts.push(describeSelection(app, app.selection));
    const n = app.doc.obstacles.length;
    parts.push(`${n} ${n === 1 ? 'obstacle' : 'obstacles'}.`);
    for (const r of st.robots) {
      if (r.omega === null) {
        parts.push(`${r.controller}: ${r.status === 'arrived' ? 'arrived' : r.status === 'timedout' ? 'timed out' : 'stopped'}.`);
      } else {
        parts.push(`${r.controller}: case ${r.case}, e = ${fmtFixed(r.e, 2)} rad, ω = ${fmtFixed(r.omega, 2)} rad/s.`);
      }
    }
    return parts.join(' ');
  }
}
