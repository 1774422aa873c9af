// Regression tests of what a new user first tripped over on the page
// (t_max applied per keystroke, lost ω traces, the preset menu, a robot's
// explanation inside an obstacle, the import's focus, the scene's keyboard,
// messages without a subject, touch on the canvases, clipped tick labels,
// then smaller friction), with real mouse, keyboard and touch input
// in headless Chromium. Each of these failed on the page before its fix.
// Run from the repo root after `trunk build --release`:
//   node --test tests/e2e/defects.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, base64url, nextFrames, focusedLook, retype } from './helpers.mjs';

const web = useBrowser();

/** Waits for two animation frames (the page draws in requestAnimationFrame). */
const statuses = (page) => page.evaluate(() => window.playground.state().robots.map((r) => r.status));
const playing = async (page) => (await page.getAttribute('#btn-play', 'aria-pressed')) === 'true';

/** Ink columns of a canvas's pixel rows [y0, y1): for each x whether any pixel is darker than the background. */
async function inkColumns(page, id, y0, y1) {
  return page.evaluate(([id, y0, y1]) => {
    const c = document.getElementById(id);
    const dpr = c.width / c.getBoundingClientRect().width;
    const ctx = c.getContext('2d');
    const W = c.width;
    const img = ctx.getImageData(0, Math.round(y0 * dpr), W, Math.max(1, Math.round((y1 - y0) * dpr))).data;
    const cols = new Array(Math.ceil(W / dpr)).fill(false);
    for (let y = 0; y < img.length / (4 * W); y += 1) {
      for (let x = 0; x < W; x += 1) {
        const o = 4 * (y * W + x);
        if (img[o] + img[o + 1] + img[o + 2] < 3 * 150) cols[Math.floor(x / dpr)] = true;
      }
    }
    return cols;
  }, [id, y0, y1]);
}

/** Runs of true in a boolean array, merging gaps shorter than `gap`: [[x0, x1], …]. */
function runs(cols, gap) {
  const out = [];
  for (let x = 0; x < cols.length; x += 1) {
    if (!cols[x]) continue;
    const last = out.at(-1);
    if (last && x - last[1] <= gap) last[1] = x;
    else out.push([x, x]);
  }
  return out;
}

describe('first-use regressions', () => {
  it('t_max applies when committed, not per keystroke; below "now" it is refused with a note', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.selectOption('#speed-select', '0.25');
    await page.evaluate(() => window.playground.step(300)); // t = 30 s of paper-static (t_max 300 s)
    await page.click('#btn-play');
    assert.equal(await playing(page), true);
    const field = page.locator('#in-tmax');
    await retype(page, field, '1');
    // After the "1": nothing applied yet, the run goes on.
    assert.deepEqual((await statuses(page)).filter((s) => s === 'timedout'), []);
    assert.equal(await playing(page), true, 'typing a digit must not stop the run');
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 300);
    await page.keyboard.type('20');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 120);
    assert.equal(await playing(page), true);
    // A t_max below the current time is refused, with a note naming the field.
    await page.keyboard.press('Control+A');
    await page.keyboard.type('5');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 120);
    assert.equal(await playing(page), true);
    assert.equal(await field.inputValue(), '120');
    // Said next to the field, where the user is looking, not in the notices at the top of the page.
    const note = page.locator('.field-note', { hasText: 'below the current time' });
    assert.equal(await note.count(), 1);
    assert.match(await note.textContent(), /t\s*max/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // The incremental drawing stroked each frame's new sliver robot by robot;
  // the sign robot's next sliver (it starts at its previous point) then
  // covered the smooth lines drawn in the frame before, so beyond the last
  // full redraw they vanished under the band.
  it('the ω(t) plot keeps every trace when frames add less than a pixel each', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => {
      const pgd = window.playground;
      const d = pgd.wasm.preset('crossing');
      d.goal.y = 250;
      d.t_max = 3600;
      pgd.setScenario(d);
      pgd.step(4000); // t = 400 s: the axis is 0…600 s
    });
    await page.locator('#plot-omega').scrollIntoViewIfNeeded();
    // Frames of a run at ×16 and 60 frames/s: 0.3 s (3 steps) of simulation each, under a pixel.
    const range = await page.evaluate(async () => {
      const pgd = window.playground;
      const t0 = pgd.time();
      for (let k = 0; k < 600; k += 1) pgd.step(3);
      const c = document.getElementById('plot-omega');
      const w = c.getBoundingClientRect().width - 2;
      const tAxis = pgd._app.plots.tAxis;
      const px = (t) => 48 + (t / tAxis) * (w - 48 - 10);
      return { x0: Math.ceil(px(t0)) + 2, x1: Math.floor(px(pgd.time())) - 2, h: c.getBoundingClientRect().height - 2 };
    });
    assert.ok(range.x1 - range.x0 > 50, JSON.stringify(range));
    // Columns of the new part of the plot with a pixel of the fuzzy (#0072B2)
    // or saturation (#7B4FA6) line: both lie near ω = 0 on top of the sign
    // robot's orange band (drawn in this order), anti-aliased over two rows.
    // "Blue enough, and bluer than green" finds them and not the band or grey.
    const countFuzzy = () => page.evaluate(({ x0, x1, h }) => {
      const c = document.getElementById('plot-omega');
      const dpr = c.width / (c.getBoundingClientRect().width - 2);
      const W = Math.round((x1 - x0) * dpr), H = Math.round(h * dpr);
      const img = c.getContext('2d').getImageData(Math.round(x0 * dpr), 0, W, H).data;
      let n = 0;
      for (let x = 0; x < W; x += 1) {
        for (let y = 0; y < H; y += 1) {
          const i = 4 * (y * W + x);
          if (img[i + 2] > 80 && img[i + 2] > img[i + 1] + 20) { n += 1; break; }
        }
      }
      return n;
    }, range);
    const incremental = await countFuzzy();
    // What a full redraw (a window resize) shows of the same data.
    await page.evaluate(() => { window.playground._app.plots.update(true); });
    const full = await countFuzzy();
    assert.ok(full >= 0.9 * (range.x1 - range.x0), `the smooth ω lines are on the plot after a full redraw (${full} columns)`);
    assert.ok(incremental >= 0.9 * full, `incremental drawing shows the fuzzy/saturation lines in ${incremental} columns, a full redraw in ${full}`);
    await ctx.close();
  });

  it('a custom scenario from a link shows "custom"; Reset to preset keeps it one Back away', async () => {
    const { page: p0, ctx: c0 } = await openPage(web.browser, web.server.url);
    const custom = await p0.evaluate(() => {
      const d = window.playground.wasm.preset('paper-static');
      d.name = 'my lecture';
      d.obstacles[1].x = -1.4;
      d.obstacles.push({ x: 1.5, y: 3.5, radius: 0.3, heading: 0, speed: 0 });
      return JSON.stringify(window.playground.wasm.validate(d));
    });
    await c0.close();
    const { page, ctx } = await openPage(web.browser, `${web.server.url}#s=${base64url(custom)}`);
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'my lecture');
    const shown = await page.$eval('#preset-select', (s) => s.selectedOptions[0]?.textContent);
    assert.equal(shown, 'custom', 'the preset menu says the scenario is custom');
    await page.click('#btn-reset-preset');
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
    assert.equal(await page.$eval('#preset-select', (s) => s.value), 'paper-static');
    // The browser's Back brings the link's scenario back, on the same page.
    await page.goBack();
    await page.waitForFunction(() => window.playground?.scenario?.().name === 'my lecture', null, { timeout: 5000 });
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), JSON.parse(custom));
    assert.equal(await page.$eval('#preset-select', (s) => s.selectedOptions[0]?.textContent), 'custom');
    // And Forward the preset again.
    await page.goForward();
    await page.waitForFunction(() => window.playground.scenario().name === 'paper-static', null, { timeout: 5000 });
    await ctx.close();
  });

  it('a robot inside an obstacle is not explained as a blind spot inside C, and the labels do not overlap', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    // Obstacle 0 of paper-static at (0.3, 2.5) with radius 3 contains the start and all of C.
    await page.evaluate(() => {
      const d = window.playground.scenario();
      d.obstacles[0].radius = 3;
      window.playground.setScenario(d);
    });
    // Select obstacle 0 with a real click, so its "drag to set velocity" handle shows too.
    const at = await page.evaluate(() => window.playground.worldToClient(0.3, 2.5 + 1.5));
    await page.mouse.click(at.x, at.y);
    await nextFrames(page);
    const text = await page.locator('#explain').textContent();
    assert.doesNotMatch(text, /wholly inside C/);
    assert.match(text, /contains all of C/);
    const boxes = await page.evaluate(() => window.playground._app.scene.labels.boxes);
    const names = boxes.map((b) => b.text);
    for (const n of ['not seen by the planner', 'drag to set velocity']) assert.ok(names.includes(n), `${n} in ${names}`);
    assert.ok(names.some((n) => n.startsWith('case')), names.join());
    for (let i = 0; i < boxes.length; i += 1) {
      for (let j = i + 1; j < boxes.length; j += 1) {
        const a = boxes[i], b = boxes[j];
        if (!a.text && !b.text) continue; // two robots' reserved boxes may overlap; labels may not
        const hit = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
        assert.ok(!hit, `labels “${a.text}” and “${b.text || 'a robot'}” overlap`);
      }
    }
    await ctx.close();
  });

  it('Tab reaches Import JSON with a visible focus ring, and Enter opens the file picker', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.focus('#btn-export');
    await page.keyboard.press('Tab');
    const focus = await focusedLook(page);
    assert.equal(focus.text, 'Import JSON');
    assert.ok(focus.w > 20 && focus.h > 10, `the focused element is visible (${focus.w}×${focus.h})`);
    assert.ok(focus.visible && focus.outline !== 'none' && focus.outlineWidth >= 2, JSON.stringify(focus));
    const doc = await page.evaluate(() => { const d = window.playground.wasm.preset('gap'); d.name = 'from the keyboard'; return JSON.stringify(d); });
    // Listen first, and let the listener's set-up reach the browser (one
    // round trip) before the key: else the picker can open unintercepted.
    const chooserP = page.waitForEvent('filechooser');
    await page.evaluate(() => 0);
    await page.keyboard.press('Enter');
    const chooser = await chooserP;
    await chooser.setFiles({ name: 'k.json', mimeType: 'application/json', buffer: Buffer.from(doc) });
    await page.waitForFunction(() => window.playground.scenario().name === 'from the keyboard');
    await ctx.close();
  });

  it('the scene works from the keyboard: select, move, delete, deselect, play; no key scrolls the page', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    // Tab into the canvas: it shows a focus ring.
    await page.focus('#speed-select');
    await page.keyboard.press('Tab');
    const focus = await focusedLook(page);
    assert.equal(focus.id, 'scene');
    assert.ok(focus.visible && focus.outline !== 'none' && focus.outlineWidth >= 2, JSON.stringify(focus));
    const inspector = () => page.locator('#inspector h3').first().textContent().catch(() => '');
    const scrollY = () => page.evaluate(() => window.scrollY);
    const y0 = await scrollY();
    // N cycles start → goal → obstacle 0 → …; Shift+N goes back.
    await page.keyboard.press('n');
    assert.match(await inspector(), /Start/);
    await page.keyboard.press('n');
    assert.match(await inspector(), /Goal/);
    await page.keyboard.press('n');
    assert.match(await inspector(), /Obstacle 0/);
    await page.keyboard.press('Shift+N');
    assert.match(await inspector(), /Goal/);
    await page.keyboard.press('3');
    assert.match(await inspector(), /Obstacle 3/);
    // Arrows move it (0.1 m, Shift: 1 m).
    const o3 = await page.evaluate(() => window.playground.scenario().obstacles[3]);
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('Shift+ArrowRight');
    const o3b = await page.evaluate(() => window.playground.scenario().obstacles[3]);
    assert.ok(Math.abs(o3b.y - (o3.y - 0.1)) < 1e-9 && Math.abs(o3b.x - (o3.x + 1)) < 1e-9, JSON.stringify([o3, o3b]));
    // Delete removes it; Escape deselects.
    const n = await page.evaluate(() => window.playground.scenario().obstacles.length);
    await page.keyboard.press('Delete');
    assert.equal(await page.evaluate(() => window.playground.scenario().obstacles.length), n - 1);
    await page.keyboard.press('g');
    assert.match(await inspector(), /Goal/);
    await page.keyboard.press('Escape');
    assert.equal(await page.locator('#inspector h3').count(), 0, 'nothing selected');
    // With nothing selected, arrows, Home/End and Space do not scroll the page.
    for (const k of ['ArrowDown', 'ArrowDown', 'ArrowUp', 'ArrowLeft', 'ArrowRight', 'End', 'Home']) await page.keyboard.press(k);
    assert.equal(await scrollY(), y0, 'arrows/Home/End on the scene do not scroll');
    assert.equal(await page.evaluate(() => window.playground.time()), 0, 'no key moved time by default');
    await page.keyboard.press(' ');
    assert.equal(await playing(page), true, 'Space plays');
    await page.keyboard.press(' ');
    assert.equal(await playing(page), false, 'Space pauses');
    assert.equal(await scrollY(), y0, 'Space does not scroll');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'scene');
    await ctx.close();
  });

  it('error messages name their subject; a bad link is called a link', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.setInputFiles('#file-import', { name: 'notjson.json', mimeType: 'application/json', buffer: Buffer.from('this is not json') });
    const err = page.locator('.banner-error');
    await err.waitFor();
    const text = (await err.textContent()).replace(/\s+/g, ' ');
    assert.match(text, /notjson\.json/);
    assert.doesNotMatch(text, /:\s*is invalid/, text);
    assert.match(text, /the file is not valid JSON/, text);
    await ctx.close();
    const bad = await openPage(web.browser, `${web.server.url}#s=${base64url('{"name": "half a docu')}`);
    const warn = bad.page.locator('.banner-warn');
    const title = await warn.locator('strong').first().textContent();
    assert.match(title, /link/i);
    assert.doesNotMatch(title, /saved scenario/);
    const body = (await warn.locator('.notice-message').textContent()).replace(/\s+/g, ' ');
    assert.doesNotMatch(body, /unreadable:\s*is invalid/, body);
    assert.match(body, /unreadable: it is not valid JSON/, body);
    await bad.ctx.close();
  });

  it('on a phone, vertical swipes that start on the canvases scroll the page; a touch on an obstacle still drags it', async () => {
    const context = await web.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
    const { page } = await openPage(web.browser, web.server.url, { context });
    const cdp = await context.newCDPSession(page);
    const swipe = async (x, y, dy) => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
      for (let i = 1; i <= 10; i += 1) {
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y + (dy * i) / 10 }] });
      }
      // Hold still before lifting the finger, so no fling carries on scrolling.
      for (let i = 0; i < 5; i += 1) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y + dy }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    const scrollY = () => page.evaluate(() => window.scrollY);
    const centreOf = async (sel) => {
      await page.evaluate((s) => document.querySelector(s).scrollIntoView({ block: 'center' }), sel);
      const b = await page.locator(sel).boundingBox();
      return { x: b.x + b.width * 0.5, y: b.y + b.height * 0.5 };
    };
    for (const sel of ['#curve-canvas', '#mf-canvas', '#cons-canvas']) {
      const c = await centreOf(sel);
      const y0 = await scrollY();
      await swipe(c.x, c.y, -150);
      await page.waitForFunction((y) => window.scrollY > y + 50, y0, { timeout: 3000 }).catch(() => {});
      assert.ok((await scrollY()) > y0 + 50, `a swipe up on ${sel} scrolls the page (${y0} → ${await scrollY()})`);
    }
    // The scene: empty space scrolls, an obstacle is dragged.
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.evaluate(() => window.playground.fit());
    await nextFrames(page);
    const empty = await page.evaluate(() => {
      const d = window.playground.scenario();
      return window.playground.worldToClient(d.start.x + 3, d.start.y + 1);
    });
    let y0 = await scrollY();
    await swipe(empty.x, empty.y, -150);
    await page.waitForFunction((y) => window.scrollY > y + 50, y0, { timeout: 3000 }).catch(() => {});
    assert.ok((await scrollY()) > y0 + 50, `a swipe up on the scene's empty space scrolls (${y0} → ${await scrollY()})`);
    // Wait until any scrolling has come to rest (a fling may still run).
    await page.evaluate(async () => {
      window.scrollTo(0, 0);
      let last = -1, still = 0;
      while (still < 10) {
        await new Promise((r) => requestAnimationFrame(r));
        still = window.scrollY === last ? still + 1 : 0;
        last = window.scrollY;
      }
    });
    const o = await page.evaluate(() => window.playground.scenario().obstacles[2]);
    const at = await page.evaluate(([x, y]) => window.playground.worldToClient(x, y), [o.x, o.y]);
    y0 = await scrollY();
    await swipe(at.x, at.y, -40);
    const o2 = await page.evaluate(() => window.playground.scenario().obstacles[2]);
    assert.equal(await scrollY(), y0, 'dragging an obstacle does not scroll');
    assert.ok(o2.y > o.y + 0.3, `the obstacle moved up (${o.y} → ${o2.y})`);
    // The batch status line is not cut off.
    await page.waitForSelector('body[data-batch-ready="true"]', { timeout: 10000 });
    const cut = await page.$eval('#batch-status', (el) => ({ sw: el.scrollWidth, cw: el.clientWidth, text: el.textContent }));
    assert.ok(cut.text.length > 10 && cut.sw <= cut.cw, JSON.stringify(cut));
    await context.close();
  });

  it('the x(t)/y(t) tick labels are not clipped at the right edge and do not touch the axis title', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    // Robots that never move, so the run lasts to t_max = 1500 s: the t axis ends at 1500.
    await page.evaluate(() => {
      const d = window.playground.wasm.preset('paper-static');
      d.robot.speed = 0;
      d.t_max = 1500;
      window.playground.setScenario(d);
      window.playground.step(15000);
    });
    assert.equal(await page.evaluate(() => window.playground._app.plots.tAxis), 1500);
    const widest = await page.evaluate(() => {
      const ctx = document.createElement('canvas').getContext('2d');
      ctx.font = '11px system-ui, sans-serif';
      return Math.max(...['0', '500', '1000', '1500'].map((t) => ctx.measureText(t).width));
    });
    for (const id of ['plot-x', 'plot-y']) {
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      const box = await page.locator(`#${id}`).boundingBox();
      const h = box.height - 2;
      // The tick-label band under the plot area (M.b = 24 px).
      const cols = await inkColumns(page, id, h - 20, h - 1);
      const W = cols.length;
      assert.equal(cols[W - 1] || cols[W - 2], false, `${id}: ink at the right edge (a clipped label)`);
      // Right of the y labels, every run of ink is one label: none is wider than the widest tick text.
      for (const [a, b] of runs(cols.slice(48), 4)) {
        assert.ok(b - a + 1 <= widest + 3, `${id}: labels run together at x ${48 + a}…${48 + b} (${b - a + 1} px > ${widest.toFixed(1)})`);
      }
      // The "1500" is still shown.
      const right = runs(cols, 4).at(-1);
      assert.ok(right && right[0] > W - 60, `${id}: the last tick label is shown`);
    }
    await ctx.close();
  });
});

describe('first-use friction', () => {
  it('a decimal comma, a clamped value, repeated notices, Add obstacle, a collided robot in the legend', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    // "1,5" is 1.5, not 15; a value over the limit is clamped with a note.
    const f = page.locator('#in-speed');
    await retype(page, f, '0,15', 'Enter');
    assert.equal(await page.evaluate(() => window.playground.scenario().robot.speed), 0.15);
    await page.keyboard.press('Control+A');
    await page.keyboard.type('99');
    await page.keyboard.press('Enter');
    const max = await page.evaluate(() => window.playground.wasm.limits().max_speed);
    assert.equal(await page.evaluate(() => window.playground.scenario().robot.speed), max);
    assert.match(await page.locator('.field-note').textContent(), new RegExp(`Speed V.*clamped: 99 is above the maximum ${max}`));
    // Eight failed imports of one file: one notice, counted; never more than three notices.
    for (let i = 0; i < 8; i += 1) {
      await page.setInputFiles('#file-import', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('nope') });
    }
    await page.waitForFunction(() => document.querySelector('#notices')?.textContent.includes('(×8)'));
    assert.ok((await page.locator('#notices > .banner').count()) <= 3);
    // Add obstacle puts each new one clear of the others, the start and the goal.
    for (let i = 0; i < 3; i += 1) await page.click('#btn-add-obstacle');
    const d = await page.evaluate(() => window.playground.scenario());
    const gap = d.robot.radius + d.planner.safety_margin;
    for (let i = d.obstacles.length - 3; i < d.obstacles.length; i += 1) {
      const a = d.obstacles[i];
      for (let j = 0; j < d.obstacles.length; j += 1) {
        if (j === i) continue;
        const b = d.obstacles[j];
        assert.ok(Math.hypot(a.x - b.x, a.y - b.y) >= a.radius + b.radius + gap, `new obstacle ${i} overlaps obstacle ${j}`);
      }
      assert.ok(Math.hypot(a.x - d.goal.x, a.y - d.goal.y) > a.radius + d.goal_tolerance);
      assert.ok(Math.hypot(a.x - d.start.x, a.y - d.start.y) > a.radius + d.robot.radius);
    }
    // A robot that collided and then arrived is not shown with a bare ✓.
    await page.evaluate(() => {
      const s = window.playground.wasm.preset('paper-static');
      Object.assign(s.obstacles[0], { x: 0, y: 1.2, radius: 0.3 });
      s.planner.disc_radius = 0.2;
      window.playground.setScenario(s);
      window.playground.step(3000);
    });
    await nextFrames(page);
    const m = await page.evaluate(() => window.playground.metrics());
    assert.ok(m.every((r) => r.collided && r.reached), JSON.stringify(m.map((r) => [r.collided, r.reached])));
    const legend = await page.locator('#legend').textContent();
    assert.match(legend, /collided, arrived/);
    assert.doesNotMatch(legend, /✓/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
