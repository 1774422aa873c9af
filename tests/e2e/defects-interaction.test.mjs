// Regression tests of the page's interaction: a drag under
// a notice, the lesson's own undo scope, cancelling a batch while its workers
// start, refusals said next to the field, the lesson card's action, target
// and size, and the friction list (Back and Copy link in a lesson, triangle
// feet off the plot, the tune scatter's log ticks). Real mouse, keyboard and
// touch input in headless Chromium; each of these failed on the page before
// its fix. Run from the repo root after `trunk build --release`:
//   node --test tests/e2e/defects-interaction.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, drag, nextFrames, retype } from './helpers.mjs';

const web = useBrowser();

/** Obstacle i's centre at the time shown, from the frame the page drew. */
const obstacleAt = (page, i) => page.evaluate((k) => {
  const o = window.playground._app.frame.obs;
  return { x: o[2 * k], y: o[2 * k + 1] };
}, i);

/** How much of element rectangle `a` lies under rectangle `b`, as a share of `a`'s area. */
function covered(a, b) {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? (w * h) / (a.width * a.height) : 0;
}

/** The share of rectangle `a` inside the viewport. */
function inView(a, vw, vh) {
  return covered(a, { x: 0, y: 0, width: vw, height: vh });
}

describe('interaction regressions', () => {
  // The "Edited at t = 20.0 s" notice was inserted above the scene during
  // the drag and pushed the canvas 48 px down under the pointer: the
  // obstacle landed 1.84 m higher although the drag was sideways.
  it('a drag follows the pointer when a notice appears mid-drag', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => {
      const pg = window.playground;
      pg.setScenario(pg.wasm.preset('paper-static'));
      pg.seek(40);
      pg.seek(20);
    });
    await nextFrames(page);
    const before = await obstacleAt(page, 2);
    const scale = await page.evaluate(() => window.playground._app.scene.view.scale);
    const top0 = await page.evaluate(() => document.getElementById('scene').getBoundingClientRect().top);
    const from = await page.evaluate(([x, y]) => window.playground.worldToClient(x, y), [before.x, before.y]);
    await drag(page, from, { x: from.x - 40, y: from.y }, 16);
    await nextFrames(page);
    assert.match(await page.locator('#notices').textContent(), /Edited at t = 20\.0 s/, 'the notice did appear mid-drag');
    const top1 = await page.evaluate(() => document.getElementById('scene').getBoundingClientRect().top);
    assert.equal(top1, top0, 'the notice did not move the scene');
    const after = await obstacleAt(page, 2);
    assert.ok(Math.abs(after.y - before.y) < 1.5 / scale, `a sideways drag keeps y: ${before.y} → ${after.y}`);
    assert.ok(Math.abs(after.x - (before.x - 40 / scale)) < 1.5 / scale, `40 px left: ${before.x} → ${after.x} (scale ${scale} px/m)`);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // Undo before doing anything put the user's own scenario in place of
  // step 1's scene while the card stayed on step 1.
  it('in a lesson, undo has nothing to take back before the student edits', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    const setup = (await page.evaluate(() => window.playground.lesson())).setup;
    assert.equal(await page.isDisabled('#btn-undo'), true, 'Undo is disabled at the start of a step');
    await page.keyboard.press('Control+z');
    await nextFrames(page);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), setup, 'the step\'s scene stays');
    assert.equal((await page.evaluate(() => window.playground.lesson())).done, false, 'no false ✓ Done');
    // The next step starts with nothing to undo either.
    await page.click('#lesson .lesson-nav button.primary');
    assert.deepEqual(await page.evaluate(() => window.playground.undoState()), { undo: 0, redo: 0 });
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // After leaving, the lesson's edits were still on the user's stack: Undo
  // brought the lesson's scene back, and a second Undo the user's at t = 0.
  it('leaving a lesson gives back the user\'s undo stack as it was, at the user\'s time', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const preset = await page.evaluate(() => window.playground.scenario());
    const o = await obstacleAt(page, 0);
    const from = await page.evaluate(([x, y]) => window.playground.worldToClient(x, y), [o.x, o.y]);
    await drag(page, from, { x: from.x + 30, y: from.y + 20 });
    await page.evaluate(() => window.playground.step(200));
    const user = await page.evaluate(() => ({ doc: window.playground.scenario(), t: window.playground.time(), undo: window.playground.undoState() }));
    assert.deepEqual(user.undo, { undo: 1, redo: 0 });
    assert.ok(Math.abs(user.t - 20) < 1e-9);

    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    // Step 1's task: drag obstacle 1 sideways.
    const o1 = await obstacleAt(page, 1);
    const from1 = await page.evaluate(([x, y]) => window.playground.worldToClient(x, y), [o1.x, o1.y]);
    await drag(page, from1, { x: from1.x + 30, y: from1.y });
    assert.deepEqual(await page.evaluate(() => window.playground.undoState()), { undo: 1, redo: 0 }, 'the lesson\'s own edit, alone');
    await page.click('#lesson button:has-text("Leave lesson")');
    await nextFrames(page);
    const back = await page.evaluate(() => ({ doc: window.playground.scenario(), t: window.playground.time(), undo: window.playground.undoState() }));
    assert.deepEqual(back.doc, user.doc);
    assert.equal(back.t, user.t);
    assert.deepEqual(back.undo, user.undo, 'the user\'s stack, as it was');
    await page.keyboard.press('Control+z');
    await nextFrames(page);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), preset, 'Undo takes back the user\'s own drag');
    assert.ok(Math.abs((await page.evaluate(() => window.playground.time())) - 20) < 1e-9, 'at the user\'s time, not t = 0');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // Cancel 60–300 ms after Run with many workers left an uncaught
  // CancelledError, the red "bad state" banner, and the panel stuck at
  // "Running: 0 / 100" with Run disabled.
  it('Cancel while the workers start leaves the batch panel usable, with no uncaught error', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    await page.locator('#batch-panel').scrollIntoViewIfNeeded();
    await page.fill('#batch-episodes', '100');
    await page.fill('#batch-workers', '64');
    await page.press('#batch-workers', 'Tab');
    for (const wait of [60, 150, 300]) {
      await page.click('#batch-run');
      await page.waitForTimeout(wait);
      await page.click('#batch-cancel');
      await page.waitForFunction(() => window.playground.batchState().state !== 'running', null, { timeout: 5000 });
      assert.equal((await page.evaluate(() => window.playground.batchState())).state, 'cancelled', `cancelled after ${wait} ms`);
      assert.equal(await page.isEnabled('#batch-run'), true, 'Run is enabled again');
      assert.match(await page.textContent('#batch-status'), /^Cancelled/);
    }
    await page.waitForTimeout(300);
    assert.equal(await page.locator('#failure').isHidden(), true, 'no failure banner');
    assert.deepEqual(log.errors, []);
    // And the next run completes.
    await page.fill('#batch-episodes', '20');
    await page.fill('#batch-workers', '2');
    await page.press('#batch-workers', 'Tab');
    await page.click('#batch-run');
    await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 60000 });
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('500 workers is said to become 64, next to the field', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    const field = page.locator('#batch-workers');
    await retype(page, field, '500', 'Tab');
    assert.equal(await field.inputValue(), '64');
    const note = await describedBy(page, '#batch-workers');
    assert.ok(note, 'the field points to a note');
    assert.match(note.text, /500 is above the maximum 64, so 64 is used/);
    assert.ok(note.near, `the note is next to the field: ${JSON.stringify(note)}`);
    await ctx.close();
  });

  // Typing −1 in a σ field just reverted it, the reason ~1000 px above the
  // viewport.
  it('a refused width is said next to its field (aria-invalid, aria-describedby), in the viewport', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const before = await page.evaluate(() => window.playground.scenario());
    const sel = '#rules tbody tr[data-index="3"] input[data-field="width"]';
    const field = page.locator(sel);
    await field.scrollIntoViewIfNeeded();
    const shown = await field.inputValue();
    await retype(page, field, '-1', 'Enter');
    await nextFrames(page);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), before, 'nothing changed');
    assert.equal(await field.inputValue(), shown, 'the field shows the value in force');
    assert.equal(await field.getAttribute('aria-invalid'), 'true');
    const note = await describedBy(page, sel);
    assert.ok(note, 'the field points to a note');
    assert.match(note.text, /width/);
    assert.match(note.text, /> 0|positive/);
    assert.ok(note.inView && note.near, `in the viewport, next to the field: ${JSON.stringify(note)}`);
    // Typing again takes the note away.
    await field.click();
    await page.keyboard.type('5');
    assert.equal(await field.getAttribute('aria-invalid'), null);
    // A clamped value says so next to its field too.
    const omega = page.locator('#in-omega');
    await retype(page, omega, '99', 'Enter');
    const clamped = await describedBy(page, '#in-omega');
    assert.ok(clamped && clamped.inView && clamped.near, JSON.stringify(clamped));
    assert.match(clamped.text, /99 is above the maximum/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // On the phone the fuzzy panel is ~2000 px below the notices at the top.
  it('an import refusal from the fuzzy panel is said in the panel, in the viewport (390×844)', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url, { viewport: { width: 390, height: 844 } });
    await page.evaluate(() => document.querySelector('.controller-files').scrollIntoView({ block: 'end' }));
    const y = await page.evaluate(() => window.scrollY);
    assert.ok(y > 150, `the page is scrolled (${y})`);
    await page.setInputFiles('#file-import-controller', { name: 'broken.fis', mimeType: 'text/plain', buffer: Buffer.from('this is not a FIS file\n') });
    await page.waitForFunction(() => /Could not import broken\.fis/.test(document.body.innerText));
    const where = await page.evaluate(() => {
      const group = document.querySelector('.controller-files').getBoundingClientRect();
      const hits = [...document.querySelectorAll('body *')].filter((el) => el.children.length === 0 && /Could not import broken\.fis/.test(el.textContent));
      return hits.map((el) => {
        const r = el.getBoundingClientRect();
        return { top: r.top, bottom: r.bottom, groupTop: group.top, groupBottom: group.bottom, vh: innerHeight };
      });
    });
    assert.ok(where.some((r) => r.top >= 0 && r.bottom <= r.vh && (Math.abs(r.top - r.groupBottom) < 120 || Math.abs(r.bottom - r.groupTop) < 120)), JSON.stringify(where));
    await ctx.close();
  });

  // The card covered the curve of step 5, scrolled to the membership plot in
  // step 4, and sent the student 950 px up to Play in steps 2–3.
  it('the lesson card has the step\'s own action and leaves its target in view (1280×800)', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    const targets = { 2: '#plot-omega', 3: '#plot-omega', 4: '#curve-canvas', 5: '#curve-canvas', 6: '#scene' };
    for (let n = 2; n <= 6; n += 1) {
      await page.click(`#lesson .lesson-dot >> nth=${n - 1}`);
      await nextFrames(page);
      const card = await page.locator('#lesson').boundingBox();
      const t = await page.locator(targets[n]).boundingBox();
      assert.ok(inView(t, 1280, 800) > 0.9, `step ${n}: ${targets[n]} is in view (${JSON.stringify(t)})`);
      assert.ok(covered(t, card) < 0.1, `step ${n}: the card leaves ${targets[n]} visible (${covered(t, card).toFixed(2)} covered)`);
    }
    // Steps 2 and 3 ask to play: the card plays.
    await page.click('#lesson .lesson-dot >> nth=1');
    const play = page.locator('#lesson .lesson-actions button', { hasText: 'Play' });
    assert.equal(await play.count(), 1, 'a Play button on the card');
    await play.click();
    assert.equal(await page.getAttribute('#btn-play', 'aria-pressed'), 'true', 'the run plays');
    await page.waitForFunction(() => window.playground.lesson().done, null, { timeout: 60000 });
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  // On the phone the card covered 46 % of the screen, and its ✓ needed
  // scrolling inside the card.
  it('on a 390×844 phone the card takes at most a third of the screen, plays, and shows its ✓', async () => {
    const ctx = await web.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
    const { page, log } = await openPage(web.browser, web.server.url, { context: ctx });
    await page.tap('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    await page.tap('#lesson .lesson-nav button.primary');
    await nextFrames(page);
    assert.equal((await page.evaluate(() => window.playground.lesson())).step, 2);
    const card = await page.locator('#lesson').boundingBox();
    assert.ok(card.height <= 844 * 0.36, `the card is ${card.height} px high (${(100 * card.height / 844).toFixed(0)} %)`);
    const t = await page.locator('#plot-omega').boundingBox();
    assert.ok(t.y + t.height * 0.5 < card.y && t.y >= 0, `ω(t) is above the card: ${JSON.stringify(t)}`);
    await page.tap('#lesson .lesson-actions button:has-text("Play")');
    await page.waitForFunction(() => window.playground.lesson().done, null, { timeout: 60000 });
    await nextFrames(page);
    const check = await page.evaluate(() => {
      const seen = (el) => {
        if (!el) return false;
        const r = el.getBoundingClientRect();
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        return r.width > 0 && r.top >= 0 && r.bottom <= innerHeight && (hit === el || el.contains(hit));
      };
      const badge = document.querySelector('#lesson .lesson-badge');
      return { badge: seen(badge), badgeText: badge?.textContent, check: seen(document.querySelector('#lesson .lesson-check')) };
    });
    assert.ok(check.badge, `the ✓ is in sight without scrolling the card: ${JSON.stringify(check)}`);
    assert.match(check.badgeText, /✓/);
    assert.ok(check.check, 'the done text\'s ✓ is in the card\'s visible part');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('the browser\'s Back during a lesson leaves the lesson, not the page', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => { window.__samePage = true; window.playground.step(100); window.playground.flush(); });
    const user = await page.evaluate(() => ({ doc: window.playground.scenario(), t: window.playground.time(), hash: location.hash }));
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    await page.goBack();
    await nextFrames(page);
    assert.equal(await page.evaluate(() => window.__samePage === true), true, 'still the same page');
    const after = await page.evaluate(() => ({ open: window.playground.lesson().open, doc: window.playground.scenario(), t: window.playground.time(), hash: location.hash }));
    assert.equal(after.open, false, 'the lesson is closed');
    assert.deepEqual(after.doc, user.doc);
    assert.equal(after.t, user.t);
    assert.equal(after.hash, user.hash);
    // Leaving with the card's button and then Back goes where Back went before the lesson.
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    await page.click('#lesson button:has-text("Leave lesson")');
    await page.waitForFunction((h) => location.hash === h, user.hash);
    assert.equal(await page.evaluate(() => window.playground.time()), user.t);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('Copy link in a lesson copies the lesson step, not the user\'s scenario', async () => {
    const ctx = await web.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await ctx.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(web.server.url).origin });
    const { page, log } = await openPage(web.browser, web.server.url, { context: ctx });
    await page.evaluate(() => { const d = window.playground.scenario(); d.name = 'my own'; window.playground.setScenario(d); });
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    await page.click('#lesson .lesson-dot >> nth=2');
    await page.click('#btn-share');
    await page.waitForFunction(() => document.querySelector('#notices')?.textContent.includes('link'));
    const url = await page.evaluate(async () => {
      try { return await navigator.clipboard.readText(); } catch { return document.querySelector('#notices .raw-text')?.value ?? ''; }
    });
    const hash = new URL(url).hash;
    assert.equal(hash, '#lesson=3', url);
    const other = await openPage(web.browser, url, { context: ctx });
    await other.page.evaluate(() => window.playground.lessonReady);
    await other.page.waitForFunction(() => window.playground.lesson().open);
    assert.equal((await other.page.evaluate(() => window.playground.lesson())).step, 3);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a triangle foot outside ±π/2 is grabbed at the plot\'s edge and dragged in', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const n = await page.evaluate(() => window.playground.scenario().fuzzy.sets.length);
    const last = n - 1;
    const select = page.locator(`#rules tbody tr[data-index="${last}"] select`);
    await select.scrollIntoViewIfNeeded();
    await select.selectOption('triangle');
    await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
    // Select the set (its feet are drawn while it is selected): click its peak.
    const peak = await page.evaluate((i) => window.playground.mfCenterClient(i), last);
    await page.mouse.click(Math.min(peak.x, (await page.locator('#mf-canvas').boundingBox()).x + (await page.locator('#mf-canvas').boundingBox()).width - 14), peak.y);
    await nextFrames(page);
    const handles = await page.evaluate((i) => window.playground.fuzzyEditor().handleClients(i), last);
    const foot = handles.find((hd) => hd.e > Math.PI / 2);
    assert.ok(foot, `a foot lies off the plot: ${JSON.stringify(handles.map((hd) => hd.e))}`);
    const box = await page.locator('#mf-canvas').boundingBox();
    assert.ok(foot.x > box.x + box.width, 'it lies beyond the canvas');
    const at = foot.drawn ?? { x: box.x + box.width - 12 - 7, y: foot.y };
    assert.ok(at.x < box.x + box.width, 'it is drawn on the plot');
    await drag(page, at, { x: at.x - 40, y: at.y });
    const moved = await page.evaluate(([i, p]) => window.playground.scenario().fuzzy.sets[i][p], [last, foot.param]);
    assert.ok(moved < foot.e - 0.4 && moved <= Math.PI / 2 + 1e-9, `${foot.param}: ${foot.e} → ${moved}`);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('the tune scatter\'s log axis has more than one tick', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: 1400, height: 900 } });
    await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
    await page.evaluate(() => window.playground.tune({ seed: 4, episodes: 16, budget: 10, workers: 2 }));
    await page.locator('#tune-scatter').scrollIntoViewIfNeeded();
    await nextFrames(page);
    const ds = await page.evaluate(() => ({ ...document.getElementById('tune-scatter').dataset }));
    assert.equal(ds.logX, 'true', 'sign is far off: a log axis');
    const ticks = JSON.parse(ds.xTicks);
    assert.ok(ticks.length >= 3, `ticks: ${ticks.join(', ')}`);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});

/** The note an element's aria-describedby points to: its text, whether it
 *  is in the viewport and whether it is next to the element (within 80 px
 *  below or above it, overlapping it sideways). */
async function describedBy(page, selector) {
  return page.evaluate((sel) => {
    const el = document.querySelector(sel);
    const ids = (el.getAttribute('aria-describedby') || '').split(/\s+/).filter(Boolean);
    const notes = ids.map((id) => document.getElementById(id)).filter((n) => n && n.textContent.trim());
    if (!notes.length) return null;
    const n = notes[notes.length - 1];
    const a = el.getBoundingClientRect(), b = n.getBoundingClientRect();
    return {
      text: n.textContent,
      inView: b.top >= 0 && b.bottom <= innerHeight && b.left >= 0 && b.right <= innerWidth,
      near: b.top - a.bottom < 80 && a.top - b.bottom < 80 && b.left < a.right + 40 && b.right > a.left - 40,
    };
  }, selector);
}
