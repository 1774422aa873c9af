// @ts-check
// The page's notices: dismissible banners above the playground that say what
// happened (an import, a refused edit, an unreadable link), in text only.
// One host element (#notices); the same notice again is counted rather than
// stacked, and at most MAX_NOTICES are shown, so they never push the page
// off the screen.

import { h, download } from './dom.js';
import { withSubject } from './messages.js';
import { CORRUPT_KEY } from './persist.js';

/** At most this many notices are shown at once; the oldest go first. */
const MAX_NOTICES = 3;

/**
 * @typedef {object} NoticeOptions
 * @property {string | null} [raw] text kept in a copy/download box (an unreadable file or link)
 * @property {string} [rawName] the file name that box downloads as
 * @property {number} [timeout] milliseconds until the notice goes by itself (0: it stays)
 * @property {string | null} [id] a notice with the same id replaces this one
 * @property {{text: string, onclick: () => void} | null} [action] one button that acts and dismisses
 */

/**
 * Where an unreadable start-up document came from, and why it was refused.
 * @typedef {{source: string, error: string, raw: string}} Unreadable
 */

export class Notices {
  /** @param {string} defaultPreset what loads when nothing saved can be read */
  constructor(defaultPreset) {
    this.defaultPreset = defaultPreset;
  }

  /** The host element (looked up each time: tests and the lesson may re-render the page around it). */
  host() {
    return /** @type {HTMLElement} */ (document.getElementById('notices'));
  }

  /** A dismissible notice. Text only (textContent); `raw` adds a copy/download box.
   * @param {'info' | 'warn' | 'error'} kind
   * @param {string} title
   * @param {string} message
   * @param {NoticeOptions} [options]
   * @returns {HTMLElement}
   */
  show(kind, title, message, { raw = null, rawName = 'unreadable.txt', timeout = 0, id = null, action = null } = {}) {
    const host = this.host();
    if (id) host.querySelector(`[data-notice-id="${id}"]`)?.remove();
    // The same notice again (eight failed imports of one file) is counted,
    // not stacked.
    const same = /** @type {HTMLElement[]} */ ([...host.children]).find((b) => b.dataset.title === title && b.dataset.message === message);
    if (same) {
      const n = Number(same.dataset.count || 1) + 1;
      same.dataset.count = String(n);
      same.querySelector('.notice-count').textContent = ` (×${n})`;
      host.append(same);
      return same;
    }
    const box = h('div', { class: `banner banner-${kind}`, role: kind === 'error' || kind === 'warn' ? 'alert' : 'status', 'data-notice-id': id ?? undefined });
    box.dataset.title = title;
    box.dataset.message = message;
    const close = h('button', { type: 'button', class: 'close', 'aria-label': 'Dismiss', text: '×', onclick: () => box.remove() });
    box.append(close, h('strong', { text: title + ': ' }), h('span', { class: 'notice-message', text: message }), h('span', { class: 'notice-count' }));
    if (action) {
      box.append(h('div', { class: 'banner-actions' }, h('button', { type: 'button', text: action.text, onclick: () => { box.remove(); action.onclick(); } })));
    }
    if (raw !== null) {
      const area = /** @type {HTMLTextAreaElement} */ (h('textarea', { class: 'raw-text', readonly: true, rows: '3', spellcheck: 'false', 'aria-label': 'Unreadable text' }));
      area.value = raw;
      box.append(
        h('div', { class: 'banner-actions' },
          h('button', { type: 'button', text: 'Copy text', onclick: () => { area.select(); navigator.clipboard?.writeText(raw).catch(() => {}); } }),
          h('button', { type: 'button', text: 'Download text', onclick: () => download(rawName, raw, 'text/plain') }),
        ),
        area,
      );
    }
    host.append(box);
    while (host.children.length > MAX_NOTICES) host.firstElementChild.remove();
    if (timeout) setTimeout(() => box.remove(), timeout);
    return box;
  }

  /** Says that a saved or linked document could not be read, what was
   *  loaded instead, and keeps the unreadable text for the user.
   * @param {Unreadable} p
   * @param {'storage' | 'current' | string} loaded what the page shows instead: the saved scenario, the current one, or the default preset
   */
  unreadable(p, loaded) {
    const link = p.source === 'link';
    const where = link ? 'The scenario in the link (URL #s=…)' : 'The scenario saved in this browser (localStorage)';
    const fallback = loaded === 'storage' ? 'the scenario saved in this browser was loaded instead'
      : loaded === 'current' ? 'the current scenario was kept'
        : `the default scenario “${this.defaultPreset}” was loaded instead`;
    const kept = p.source === 'storage' ? ` The unreadable text is kept below (and in localStorage as “${CORRUPT_KEY}”).` : ' The unreadable text is kept below.';
    const why = withSubject(p.error, 'it');
    this.show('warn', link ? 'Could not read the link' : 'Could not read the saved scenario', `${where} is unreadable: ${why}. So ${fallback}.${kept}`, {
      raw: p.raw, rawName: p.source === 'link' ? 'unreadable-link.txt' : 'unreadable-saved-scenario.json', id: `unreadable-${p.source}`,
    });
  }
}
