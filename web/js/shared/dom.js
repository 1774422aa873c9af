// @ts-check
// Small DOM helpers. Text always goes in through textContent, never innerHTML:
// scenario names and set labels come from imported files and links.

/** What `h` puts in an element: a node, or text (a string or a number);
 *  null, undefined and false are left out, and arrays are flattened.
 *  @typedef {Node | string | number | boolean | null | undefined | Child[]} Child */

/**
 * Creates an element with attributes and children (strings become text nodes).
 * `attrs` are of any kind: 'class' and 'text' set className and
 * textContent, 'on…' functions become listeners, a non-string value whose
 * name is a property of the element sets that property, and anything else
 * becomes an attribute (true: present and empty; null, undefined, false: absent).
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Record<string, unknown>} [attrs]
 * @param {...Child} children
 * @returns {HTMLElementTagNameMap[K]}
 */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = String(v);
    else if (k === 'text') el.textContent = String(v);
    else if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), /** @type {EventListener} */ (v));
    else if (k in el && typeof v !== 'string') /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (el))[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

/**
 * The first element under `root` that matches `sel`, or null. Typed as an
 * HTMLElement rather than an Element: the page's selectors name its own
 * HTML elements (index.html), whose kind each caller knows.
 * @param {string} sel
 * @param {ParentNode} [root]
 * @returns {HTMLElement | null}
 */
export const $ = (sel, root = document) => root.querySelector(sel);

// Canvas sizes come from one ResizeObserver instead of getBoundingClientRect
// on every frame: reading layout right after the frame's DOM writes (time
// readout, tables) would force a synchronous layout each time.
/** @type {WeakMap<Element, {w: number, h: number}>} */
const sizes = new WeakMap();
const observer = new ResizeObserver((entries) => {
  for (const e of entries) {
    const box = e.contentBoxSize?.[0];
    const w = box ? box.inlineSize : e.contentRect.width;
    const h = box ? box.blockSize : e.contentRect.height;
    sizes.set(e.target, { w, h });
  }
});

/** Sets a canvas's backing store to its CSS size × devicePixelRatio; returns
 *  {w, h, dpr, changed} in CSS pixels.
 * @param {HTMLCanvasElement} canvas
 * @returns {{w: number, h: number, dpr: number, changed: boolean}}
 */
export function fitCanvas(canvas) {
  const dpr = Math.min(window.devicePixelRatio || 1, 3);
  let size = sizes.get(canvas);
  if (!size) {
    observer.observe(canvas);
    const r = canvas.getBoundingClientRect();
    const cs = getComputedStyle(canvas);
    const bx = parseFloat(cs.borderLeftWidth) + parseFloat(cs.borderRightWidth);
    const by = parseFloat(cs.borderTopWidth) + parseFloat(cs.borderBottomWidth);
    size = { w: r.width - bx, h: r.height - by };
    sizes.set(canvas, size);
  }
  const w = Math.max(1, Math.round(size.w));
  const hgt = Math.max(1, Math.round(size.h));
  const bw = Math.round(w * dpr), bh = Math.round(hgt * dpr);
  let changed = false;
  if (canvas.width !== bw || canvas.height !== bh) {
    canvas.width = bw;
    canvas.height = bh;
    changed = true;
  }
  return { w, h: hgt, dpr, changed };
}

// Chromium drops, without a word, any download past the tenth a page starts
// within one second. Saving every figure in turn can get there, so downloads
// past that rate wait for the window to clear instead of being lost.
const DOWNLOADS_PER_WINDOW = 10;
const DOWNLOAD_WINDOW_MS = 1000;
/** When each recent download left (or is booked to), performance.now() ms.
 * @type {number[]} */
const recentDownloads = [];

/**
 * @param {string} filename
 * @param {Blob} blob
 */
function startDownload(filename, blob) {
  const url = URL.createObjectURL(blob);
  const a = h('a', { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * Triggers a download of `text` (a string or Blob) as a file. The Blob is made
 * now, so a download that has to wait for Chromium's rate still saves what
 * was asked for at the click.
 * @param {string} filename
 * @param {string | Blob} text
 * @param {string} [type] the MIME type of a string's Blob
 */
export function download(filename, text, type = 'application/json') {
  const blob = text instanceof Blob ? text : new Blob([text], { type });
  const now = performance.now();
  while (recentDownloads.length && now - recentDownloads[0] >= DOWNLOAD_WINDOW_MS) recentDownloads.shift();
  // Slots are booked ahead, so several waiting downloads leave in order.
  const at = recentDownloads.length < DOWNLOADS_PER_WINDOW
    ? now
    : recentDownloads[recentDownloads.length - DOWNLOADS_PER_WINDOW] + DOWNLOAD_WINDOW_MS + 50;
  recentDownloads.push(at);
  if (at <= now) startDownload(filename, blob);
  else setTimeout(() => startDownload(filename, blob), at - now);
}

/** A file name made of safe characters only: letters and digits of any
 *  script ("Übung 1" → "Übung-1"), '.', '_' and '-'. Leading and trailing
 *  dots and dashes go, so a name such as ".." cannot make a hidden file or a
 *  path step (the browser would replace it with a name of its own); what
 *  is left empty becomes "scenario". At most 60 characters, never cut inside
 *  one.
 * @param {string | null | undefined} name
 * @param {string} ext appended as it is (with its dot, or '' for none)
 * @returns {string}
 */
export function safeFileName(name, ext) {
  const cleaned = String(name || 'scenario').normalize('NFC')
    .replace(/[^\p{L}\p{M}\p{N}._-]+/gu, '-')
    .replace(/^[-.]+|[-.]+$/g, '');
  const base = Array.from(cleaned).slice(0, 60).join('').replace(/[-.]+$/, '');
  return (base || 'scenario') + ext;
}

// Tables in a `.table-wrap` scroll sideways when they are wider than their
// panel (a phone, a long number). A wrap that does gets data-overflow="true",
// and the CSS then shows a caption that says so (it stays in view as the
// table scrolls) and a shadow at the edge that hides columns.
let hinting = false;

/** Marks every `.table-wrap`, now and later (the Tune panel builds its
 *  tables after the first frame), with whether its table overflows it. */
export function installScrollHints() {
  if (hinting) return;
  hinting = true;
  /** @param {HTMLElement} wrap */
  const check = (wrap) => {
    const over = wrap.scrollWidth > wrap.clientWidth + 1;
    const value = over ? 'true' : 'false';
    if (wrap.dataset.overflow !== value) wrap.dataset.overflow = value;
  };
  // A wrap is resized by the layout; its table by what is put in it. The
  // mark is set on the next frame: set inside the callback, its caption
  // would resize the wrap again within the same frame (a ResizeObserver loop).
  const resize = new ResizeObserver((entries) => {
    /** @type {Set<HTMLElement>} */
    const wraps = new Set();
    for (const e of entries) {
      const wrap = e.target.classList.contains('table-wrap') ? e.target : e.target.closest('.table-wrap');
      if (wrap) wraps.add(/** @type {HTMLElement} */ (wrap));
    }
    requestAnimationFrame(() => wraps.forEach(check));
  });
  /** @type {WeakSet<HTMLElement>} */
  const watched = new WeakSet();
  /** @param {HTMLElement} root */
  const watch = (root) => {
    // The wraps are the page's own <div class="table-wrap">s.
    const wraps = root.classList?.contains('table-wrap') ? [root]
      : /** @type {HTMLElement[]} */ ([...(root.querySelectorAll?.('.table-wrap') ?? [])]);
    for (const wrap of wraps) {
      if (watched.has(wrap)) continue;
      watched.add(wrap);
      resize.observe(wrap);
      for (const child of wrap.children) resize.observe(child);
      check(wrap);
    }
  };
  watch(document.body);
  new MutationObserver((records) => {
    for (const r of records) {
      for (const node of r.addedNodes) {
        // Rows and cells come and go every frame; only panels can bring a wrap.
        if (node instanceof HTMLElement && node.tagName !== 'TR' && node.tagName !== 'TD' && node.tagName !== 'TH') watch(node);
      }
    }
  }).observe(document.body, { childList: true, subtree: true });
}
