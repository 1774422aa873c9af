// The fuzzy editor in headless Chromium: every set shape drawn and dragged
// through the core's handles, the shape selector, the rule table, and
// regressions of the editor's numbers and labels: values below display
// precision, crowded ±ω_max labels, sets outside the input universe, and
// long set labels.
// Run from the repo root after `trunk build --release`:
//   node --test tests/e2e/fuzzy-editor.test.mjs
// SHOTS=1 also writes screenshots of the editor with mixed shapes to
// target/screenshots/shapes-*.png.

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, drag, ROOT, useTempDir, MIXED_SETS } from './helpers.mjs';

const web = useBrowser();
const tmp = useTempDir('fuzzynav-edge-');

const HALF_PI = Math.PI / 2;

/** paper-static's document with these sets (and optionally rules). */
async function withFuzzy(page, fuzzy) {
  await page.evaluate((fuzzy) => {
    const d = window.playground.scenario();
    d.fuzzy = fuzzy;
    window.playground.setScenario(d);
  }, fuzzy);
  await page.waitForTimeout(150);
}

const MIXED = {
  sets: MIXED_SETS,
  consequents: [-0.3, -0.1, 0, 0.1, 0.3],
};

function overlaps(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

function assertNoOverlap(boxes, what) {
  for (let i = 0; i < boxes.length; i += 1) {
    for (let j = i + 1; j < boxes.length; j += 1) {
      assert.ok(!overlaps(boxes[i], boxes[j]), `${what}: "${boxes[i].text}" overlaps "${boxes[j].text}" ${JSON.stringify([boxes[i], boxes[j]])}`);
    }
  }
}

async function hooks(page) {
  await page.evaluate(() => window.playground.step(0));
  return page.evaluate(() => { const h = window.playground.fuzzyEditor(); delete h.handleClients; return h; });
}

async function typeInto(page, selector, text) {
  const input = page.locator(selector);
  await input.click();
  await input.fill(text);
  await input.press('Enter');
  await page.waitForTimeout(100);
}

describe('numbers and labels regressions', () => {
  it('values below display precision read 0, the exact value is in a tooltip', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.step(0));
    const text = await page.textContent('#eq9');
    assert.ok(text.length > 20, text);
    assert.doesNotMatch(text, /\d(\.\d+)?e[-+]?\d/, `scientific rounding noise in: ${text}`);
    const act = await page.evaluate(() => window.playground._app.frame.act);
    assert.ok(act, 'the Eq. 9 readout explains a robot');
    // The first frame's e is rounding noise (|e| < 1e-12): it reads 0 and its
    // exact value is in a tooltip.
    if (act.e !== 0 && Math.abs(act.e) < 5e-5) {
      assert.match(text, /e = 0 rad/);
      const titles = await page.$$eval('#eq9 [title]', (els) => els.map((e) => e.title));
      assert.ok(titles.some((t) => t.includes(String(act.e))), `no tooltip with ${act.e}: ${JSON.stringify(titles)}`);
    }
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('the consequents plot labels do not collide when a consequent exceeds ω_max', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await typeInto(page, '#rules tbody tr[data-index="6"] input[data-field="y"]', '3');
    const doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.consequents[6], 3);
    const h = await hooks(page);
    assert.ok(h.consLabels.length >= 1, 'the ±ω_max lines are labelled');
    assertNoOverlap(h.consLabels, 'consequents plot');
    for (const b of h.consLabels) assert.ok(b.x >= 0 && b.x + b.w <= h.consSize.w, `${b.text} is clipped`);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('Add set puts sets inside the input universe; centres outside it are flagged', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await typeInto(page, '#rules tbody tr[data-index="0"] input[data-field="center"]', '-3');
    let doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.sets[0].center, -3);
    await page.click('#btn-add-set');
    await page.click('#btn-add-set');
    doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.sets.length, 9);
    const centres = doc.fuzzy.sets.map((s) => s.center);
    for (const c of centres.slice(7)) {
      assert.ok(c >= -HALF_PI && c <= HALF_PI, `new set at ${c} is outside [−π/2, π/2]`);
      for (const other of centres.filter((x) => x !== c)) assert.ok(Math.abs(other - c) > 0.05, `new set at ${c} sits on ${other}`);
    }
    // The set at −3 is flagged, in the table and on the plot.
    const flag = await page.locator('#rules tbody tr[data-index="0"]').getAttribute('data-outside');
    assert.equal(flag, 'true');
    const title = await page.locator('#rules tbody tr[data-index="0"] input[data-field="center"]').getAttribute('title');
    assert.match(title ?? '', /outside/);
    assert.equal(await page.locator('#rules tbody tr[data-index="1"]').getAttribute('data-outside'), null);
    const h = await hooks(page);
    assertNoOverlap(h.mfLabels, 'membership plot');
    assert.ok(h.mfLabels.some((b) => b.text.includes('NL') && b.outside), 'NL is marked as off the plot');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a hand-written MATLAB file: centres at ±1.571 and −1.5708 are not flagged, a pi range imports', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const file = path.join(tmp(), 'edges.fis');
    fs.writeFileSync(file, [
      '[System]', "Name='edges'", "Type='sugeno'", 'NumInputs=1', 'NumOutputs=1', 'NumRules=3',
      "AndMethod='prod'", "OrMethod='probor'", "ImpMethod='prod'", "AggMethod='sum'", "DefuzzMethod='wtaver'", '',
      '[Input1]', "Name='e'", 'Range=[-pi/2 pi/2]', 'NumMFs=3',
      "MF1='NL':'gaussmf',[0.3 -1.5708]", "MF2='Z':'gaussmf',[0.3 0]", "MF3='PL':'gaussmf',[0.3 1.571]", '',
      '[Output1]', "Name='omega'", 'Range=[-0.3 0.3]', 'NumMFs=3',
      "MF1='l':'constant',[-0.3]", "MF2='z':'constant',[0]", "MF3='r':'constant',[0.3]", '',
      '[Rules]', '1, 1 (1) : 1', '2, 2 (1) : 1', '3, 3 (1) : 1', '',
    ].join('\n'));
    await page.setInputFiles('#file-import-controller', file);
    await page.waitForFunction(() => window.playground.scenario().fuzzy.sets.length === 3);
    const doc = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(doc.fuzzy.sets.map((s) => s.center), [-1.5708, 0, 1.571]);
    await page.waitForTimeout(150);
    for (const i of [0, 1, 2]) {
      assert.equal(await page.locator(`#rules tbody tr[data-index="${i}"]`).getAttribute('data-outside'), null, `set ${i + 1} flagged`);
    }
    let h = await hooks(page);
    assert.ok(h.mfLabels.every((b) => !b.outside), 'no label is pinned as off the plot');
    // Beyond the tolerance a centre is still flagged: typed with the keyboard.
    await typeInto(page, '#rules tbody tr[data-index="2"] input[data-field="center"]', '1.6');
    assert.equal(await page.locator('#rules tbody tr[data-index="2"]').getAttribute('data-outside'), 'true');
    h = await hooks(page);
    assert.ok(h.mfLabels.some((b) => b.text.includes('PL') && b.outside), 'PL at 1.6 is marked as off the plot');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('long set labels do not overrun their neighbours on the membership plot', async () => {
    for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
      const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport });
      await page.evaluate(() => {
        const d = window.playground.scenario();
        const long = ['NEGATIVE-LARGE', 'NEGATIVE-MEDIUM', 'NEGATIVE-SMALL', 'ZERO-ERROR', 'POSITIVE-SMALL', 'POSITIVE-MEDIUM', 'POSITIVE-LARGE'];
        d.fuzzy.sets.forEach((s, i) => { s.label = long[i]; });
        window.playground.setScenario(d);
      });
      await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
      const h = await hooks(page);
      assert.ok(h.mfLabels.length >= 1);
      assertNoOverlap(h.mfLabels, `membership plot at ${viewport.width}`);
      for (const b of h.mfLabels) assert.ok(b.x >= 0 && b.x + b.w <= h.mfSize.w, `${b.text} is clipped at ${viewport.width}`);
      assert.deepEqual(log.errors, []);
      await ctx.close();
    }
  });
});

describe('set shapes in the editor', () => {
  it('dragging a triangle vertex changes the set, its curve and ω', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await withFuzzy(page, MIXED);
    await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
    const before = await page.evaluate(() => ({
      curve: [...window.playground._app.fuzzy.curveData.fuzzy],
      omega: window.playground._app.sim.omegas(0.15)[0],
      mu: window.playground.wasm.memberships(window.playground.scenario(), -1.5707963267948966, 1.5707963267948966, 241).mu[2],
    }));
    const handles = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(2));
    assert.deepEqual(handles.map((h) => h.param), ['a', 'b', 'c']);
    const peak = handles[1];
    const target = await page.evaluate(() => window.playground._app.fuzzy.mf.toClient(0.2, 1));
    // Select the set, then drag its peak b from 0 to 0.2.
    await page.mouse.click(peak.x, peak.y);
    const again = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(2));
    await drag(page, again[1], { x: target.x, y: again[1].y });
    const doc = await page.evaluate(() => window.playground.scenario());
    const z = doc.fuzzy.sets[2];
    assert.equal(z.shape, 'triangle');
    assert.ok(Math.abs(z.b - 0.2) < 0.02, `b = ${z.b}`);
    assert.equal(z.a, -0.3);
    assert.equal(z.c, 0.3);
    assert.equal(doc.version, 2);
    const after = await page.evaluate(() => ({
      curve: [...window.playground._app.fuzzy.curveData.fuzzy],
      omega: window.playground._app.sim.omegas(0.15)[0],
      mu: window.playground.wasm.memberships(window.playground.scenario(), -1.5707963267948966, 1.5707963267948966, 241).mu[2],
    }));
    assert.notDeepEqual(after.mu, before.mu, 'the triangle curve moved');
    assert.notDeepEqual(after.curve, before.curve, 'the control curve changed');
    assert.notEqual(after.omega, before.omega, 'ω at e = 0.15 changed');
    // The vertex cannot pass its neighbour: drag b far right, it stops at c.
    const h2 = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(2));
    const far = await page.evaluate(() => window.playground._app.fuzzy.mf.toClient(1.2, 1));
    await drag(page, h2[1], { x: far.x, y: h2[1].y });
    const z2 = (await page.evaluate(() => window.playground.scenario())).fuzzy.sets[2];
    assert.equal(z2.b, z2.c);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('bell handles: width and slope drags change only their parameter', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await withFuzzy(page, MIXED);
    await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
    await page.evaluate(() => window.playground._app.fuzzy.select(1));
    const hs = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(1));
    assert.deepEqual(hs.map((h) => h.kind), ['center', 'width', 'slope']);
    const slope = hs[2];
    // Towards the centre: flatter.
    await drag(page, slope, { x: slope.x + 6, y: slope.y });
    let b = (await page.evaluate(() => window.playground.scenario())).fuzzy.sets[1];
    assert.equal(b.center, -0.5);
    assert.equal(b.width, 0.2);
    assert.ok(b.slope < 2, `slope ${b.slope} should flatten when its handle moves towards the centre`);
    // Away from the centre, towards the half-height: steeper (within the limit).
    const hs2 = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(1));
    await drag(page, hs2[2], { x: hs2[2].x - 10, y: hs2[2].y });
    b = (await page.evaluate(() => window.playground.scenario())).fuzzy.sets[1];
    assert.ok(b.slope > 2 && b.slope <= 1000, `slope ${b.slope} should steepen`);
    // The width handle changes only the width.
    const hs3 = await page.evaluate(() => window.playground.fuzzyEditor().handleClients(1));
    const slopeNow = b.slope;
    await drag(page, hs3[1], { x: hs3[1].x + 15, y: hs3[1].y });
    b = (await page.evaluate(() => window.playground.scenario())).fuzzy.sets[1];
    assert.ok(b.width > 0.2, `width ${b.width}`);
    assert.equal(b.slope, slopeNow);
    assert.equal(b.center, -0.5);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('the shape selector converts a set and the parameter fields follow', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const sel = page.locator('#rules tbody tr[data-index="3"] select[data-field="shape"]');
    await sel.selectOption('trapezoid');
    await page.waitForTimeout(100);
    let doc = await page.evaluate(() => window.playground.scenario());
    const q = doc.fuzzy.sets[3];
    assert.equal(q.shape, 'trapezoid');
    assert.ok(q.a < q.b && q.b < q.c && q.c < q.d);
    assert.ok(Math.abs((q.b + q.c) / 2) < 1e-12, 'centre kept');
    assert.equal(doc.version, 2);
    const fields = await page.$$eval('#rules tbody tr[data-index="3"] input[data-param]', (els) => els.map((e) => e.dataset.field));
    assert.deepEqual(fields, ['a', 'b', 'c', 'd']);
    // Typing a vertex out of order is refused by the core with the field named.
    await typeInto(page, '#rules tbody tr[data-index="3"] input[data-field="b"]', '0.5');
    doc = await page.evaluate(() => window.playground.scenario());
    assert.ok(doc.fuzzy.sets[3].b <= doc.fuzzy.sets[3].c, 'order kept');
    await sel.selectOption('gaussian');
    doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.sets[3].shape, undefined);
    assert.ok(doc.fuzzy.sets[3].width > 0);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('the rule table edits set → consequent and weight, adds and removes rules', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    assert.equal(await page.locator('#rule-table tbody tr').count(), 7);
    const omega0 = await page.evaluate(() => window.playground._app.sim.omegas(0.4)[0]);
    // Rule 5 (PS → y5) now points at y7 (PB) with weight 0.5.
    await page.locator('#rule-table tbody tr[data-rule="4"] select[data-field="then"]').selectOption('6');
    await typeInto(page, '#rule-table tbody tr[data-rule="4"] input[data-field="weight"]', '0.5');
    let doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.rules.length, 7);
    assert.deepEqual(doc.fuzzy.rules[4], { if: 4, then: 6, weight: 0.5 });
    assert.equal(doc.version, 2);
    assert.notEqual(await page.evaluate(() => window.playground._app.sim.omegas(0.4)[0]), omega0);
    await page.click('#btn-add-rule');
    doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.rules.length, 8);
    assert.equal(await page.locator('#rule-table tbody tr').count(), 8);
    await page.locator('#rule-table tbody tr[data-rule="7"] button[data-action="remove-rule"]').click();
    doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.rules.length, 7);
    // Removing a set drops its rules and renumbers the rest.
    await page.evaluate(() => window.playground._app.fuzzy.select(0));
    await page.click('#btn-remove-set');
    doc = await page.evaluate(() => window.playground.scenario());
    assert.equal(doc.fuzzy.sets.length, 6);
    assert.ok(doc.fuzzy.rules.every((r) => r.if < 6 && r.then < doc.fuzzy.consequents.length));
    assert.deepEqual(doc.fuzzy.rules[3], { if: 3, then: 5, weight: 0.5 });
    // The page's run is the CLI's: the rules path runs in wasm, no error.
    const csv = await page.evaluate(() => window.playground.traceCsv());
    assert.ok(csv.split('\n').length > 100);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('screenshots of the editor with mixed shapes', async () => {
    const dir = process.env.SHOTS_DIR ?? path.join(ROOT, 'target', 'screenshots');
    fs.mkdirSync(dir, { recursive: true });
    for (const [name, viewport] of [['1280x800', { width: 1280, height: 800 }], ['390x844', { width: 390, height: 844 }]]) {
      const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport });
      await withFuzzy(page, { ...MIXED, rules: [
        { if: 0, then: 0 }, { if: 1, then: 1 }, { if: 2, then: 2 }, { if: 3, then: 3, weight: 0.7 }, { if: 4, then: 4 }, { if: 3, then: 4, weight: 0.3 },
      ] });
      await page.evaluate(() => { window.playground.step(120); window.playground._app.fuzzy.select(2); });
      await page.waitForTimeout(200);
      const panel = page.locator('.fuzzy-panel');
      await panel.scrollIntoViewIfNeeded();
      await panel.screenshot({ path: path.join(dir, `shapes-${name}.png`) });
      const h = await hooks(page);
      assertNoOverlap(h.mfLabels, `membership plot at ${name}`);
      assertNoOverlap(h.consLabels, `consequents plot at ${name}`);
      assert.deepEqual(log.errors, []);
      assert.deepEqual(log.consoleErrors, []);
      await ctx.close();
    }
  });
});
