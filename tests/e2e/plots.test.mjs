// The time plots while a run plays and while it is scrubbed:
// a playing run redraws only the strip of columns its new rows reach, and
// the cursor lives on its own canvas laid over each plot, so a seek leaves
// the plot's pixels alone; the strips add up to what a whole drawing shows.
//   trunk build --release && node --test tests/e2e/plots.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, nextFrames } from './helpers.mjs';

const web = useBrowser();

/** Every pixel of a canvas, as a string to compare. */
const pixels = (page, sel) => page.$eval(sel, (c) => {
  const d = /** @type {HTMLCanvasElement} */ (c).getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 1) h = (h * 31 + d[i]) | 0;
  return `${c.width}x${c.height}:${h}`;
});

describe('time plots', () => {
  it('a seek moves only the cursor, on its own canvas over the plot, at the time shown', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => { window.playground.step(400); });
    await page.locator('#plot-omega').scrollIntoViewIfNeeded();
    const before = await pixels(page, '#plot-omega');
    await page.evaluate(() => { window.playground.seek(12.5); });
    await nextFrames(page);
    assert.equal(await pixels(page, '#plot-omega'), before, 'the plot canvas is not redrawn by a seek');
    const at = await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('plot-omega'));
      const o = /** @type {HTMLCanvasElement} */ (c.nextElementSibling);
      const cr = c.getBoundingClientRect(), or = o.getBoundingClientRect();
      const w = c.clientWidth;
      const tAxis = window.playground._app.plots.tAxis;
      const x = Math.round(48 + (12.5 / tAxis) * (w - 48 - 10));
      const g = o.getContext('2d');
      const dpr = o.width / w;
      const ink = (px) => g.getImageData(Math.round(px * dpr), Math.round(60 * dpr), 1, 1).data[3];
      return {
        cls: o.className, hidden: o.getAttribute('aria-hidden'), pe: getComputedStyle(o).pointerEvents,
        dx: or.left - (cr.left + c.clientLeft), dy: or.top - (cr.top + c.clientTop), ow: or.width, w,
        onCursor: Math.max(ink(x - 1), ink(x), ink(x + 1)), offCursor: ink(x + 40),
      };
    });
    assert.equal(at.cls, 'plot-cursor');
    assert.equal(at.hidden, 'true');
    assert.equal(at.pe, 'none', 'clicks go through to the plot');
    assert.ok(Math.abs(at.dx) < 0.5 && Math.abs(at.dy) < 0.5 && Math.abs(at.ow - at.w) < 0.5, JSON.stringify(at));
    assert.ok(at.onCursor > 0, `the cursor is drawn at t = 12.5 s (${JSON.stringify(at)})`);
    assert.equal(at.offCursor, 0, 'and nowhere else');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a run played frame by frame draws, strip by strip, the plots a whole drawing draws', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.setScenario(window.playground.wasm.preset('paper-dynamic')));
    for (const id of ['omega', 'x', 'y', 'e']) await page.locator(`#plot-${id}`).scrollIntoViewIfNeeded();
    // Frames of 1 to 7 steps, as a run at ×4 to ×16 gives them.
    await page.evaluate(() => { for (let k = 0; k < 120; k += 1) window.playground.step(1 + (k % 7)); });
    const differ = await page.evaluate(async () => {
      // Redraw each plot whole into a copy and compare with what the strips left.
      const out = {};
      const app = window.playground._app;
      for (const p of app.plots.plots) {
        const c = p.canvas;
        const stripped = c.getContext('2d').getImageData(0, 0, c.width, c.height).data.slice();
        p.update(app, app.plots.tAxis, true);
        const whole = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0, far = 0;
        for (let i = 0; i < whole.length; i += 4) {
          const d = Math.max(Math.abs(whole[i] - stripped[i]), Math.abs(whole[i + 1] - stripped[i + 1]), Math.abs(whole[i + 2] - stripped[i + 2]));
          if (d > 0) n += 1;
          if (d > 96) far += 1;
        }
        out[p.kind] = { n, far, of: whole.length / 4 };
      }
      return out;
    });
    for (const [k, v] of Object.entries(differ)) {
      assert.ok(v.far <= 0.002 * v.of, `${k}: ${v.far} of ${v.of} pixels differ by more than a shade between strips and a whole drawing (${v.n} differ at all)`);
    }
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
