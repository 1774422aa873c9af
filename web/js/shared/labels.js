// @ts-check
// Text labels that do not overlap, on the scene and the tuner's scatter
// ("not seen by the planner", "drag to set velocity" and the case badge
// would pile up when a big obstacle contains the sensing disc). Each frame
// starts an empty list of placed boxes; a label goes where it was asked if
// that is free, else to the nearest free slot above or below, else where it
// was asked.

const SLOTS = [0, 16, -16, 32, -32, 48, -48];

/** A box in canvas CSS pixels: x0 ≤ x1, y0 ≤ y1.
 *  @typedef {{x0: number, y0: number, x1: number, y1: number}} Box */
/** A placed or reserved box and the text it holds ('' for a reserved one).
 *  @typedef {Box & {text: string}} LabelBox */

export class LabelPlacer {
  constructor() {
    /** Boxes placed this frame: {text, x0, y0, x1, y1} in canvas CSS pixels.
     * @type {LabelBox[]} */
    this.boxes = [];
  }

  /** Starts a frame on a canvas of w × h CSS pixels (labels are kept inside it). */
  clear(w = Infinity, h = Infinity) {
    this.boxes = [];
    this.w = w;
    this.h = h;
  }

  /** Reserves a box without moving it (things drawn that labels must avoid).
   * @param {number} x0
   * @param {number} y0
   * @param {number} x1
   * @param {number} y1
   * @param {string} [text]
   */
  reserve(x0, y0, x1, y1, text = '') {
    this.boxes.push({ text, x0, y0, x1, y1 });
  }

  /**
   * Where to put a text of `width` × `height` whose anchor is (x, y) with
   * `align` ('left' | 'center' | 'right') and a middle baseline: returns
   * the anchor {x, y} to draw at, and records the box. A label that would
   * stick out of the canvas is moved inside it.
   * @param {string} text
   * @param {number} x
   * @param {number} y
   * @param {number} width
   * @param {number} height
   * @param {'left' | 'center' | 'right'} align
   * @returns {{x: number, y: number}}
   */
  place(text, x, y, width, height, align) {
    let x0 = align === 'left' ? x : align === 'right' ? x - width : x - width / 2;
    const shift = Math.max(0, 3 - x0) - Math.max(0, x0 + width - (this.w - 3));
    x0 += shift;
    x += shift;
    y = Math.min(Math.max(y, height / 2 + 2), (this.h ?? Infinity) - height / 2 - 20);
    const x1 = x0 + width;
    let best = y;
    for (const dy of SLOTS) {
      const yy = y + dy;
      const box = { x0: x0 - 1, y0: yy - height / 2 - 1, x1: x1 + 1, y1: yy + height / 2 + 1 };
      if (!this.boxes.some((b) => overlaps(b, box))) { best = yy; break; }
    }
    this.boxes.push({ text, x0, y0: best - height / 2, x1, y1: best + height / 2 });
    return { x, y: best };
  }
}

/** Whether two boxes share some area (touching edges do not count).
 * @param {Box} a
 * @param {Box} b
 * @returns {boolean}
 */
export function overlaps(a, b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
