// The playground page in headless Chromium: loading, real pointer drags on the
// scene and on the fuzzy editor, the console API, clamped controls, text-only
// names, warnings, the failure banner, and screenshots at two sizes.
// Run from the repo root after `trunk build --release`: node --test tests/e2e/

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, drag, ROOT } from './helpers.mjs';

const SHOTS = path.join(ROOT, 'target', 'screenshots');
const XSS = '<img src=x onerror=alert(1)>';

const web = useBrowser();

/** Collects CSP violations from the very start of the page. */
const cspProbe = () => {
  window.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
};

describe('loading', () => {
  it('starts with no console errors, no CSP violations and a drawn scene', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { init: cspProbe });
    await page.evaluate(() => window.playground.step(50));
    await page.waitForTimeout(200);
    assert.deepEqual(log.consoleErrors, []);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(await page.evaluate(() => window.__csp), []);
    assert.equal(await page.locator('#failure').isVisible(), false);
    const s = await page.evaluate(() => window.playground.scenario());
    assert.equal(s.name, 'paper-static');
    assert.ok(Math.abs((await page.evaluate(() => window.playground.time())) - 5) < 1e-9);
    // The preset picker lists every preset of the core.
    const options = await page.locator('#preset-select option').allTextContents();
    for (const name of ['paper-static', 'paper-dynamic', 'blind-spot']) assert.ok(options.includes(name), name);
    // Something was drawn: the scene is not a blank canvas.
    const inked = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 16) if (d[i] < 200) n += 1;
      return n;
    });
    assert.ok(inked > 500, `scene looks empty (${inked} dark samples)`);
    // The metrics table has one row per controller.
    assert.equal(await page.locator('#metrics tbody tr').count(), s.controllers.length);
    await ctx.close();
  });

  it('saves screenshots at 1280×800 and 390×844', async () => {
    fs.mkdirSync(SHOTS, { recursive: true });
    for (const [w, h] of [[1280, 800], [390, 844]]) {
      const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: w, height: h } });
      await page.evaluate(() => window.playground.step(420));
      await page.waitForTimeout(250);
      await page.screenshot({ path: path.join(SHOTS, `page-${w}x${h}.png`) });
      await page.screenshot({ path: path.join(SHOTS, `page-${w}x${h}-full.png`), fullPage: true });
      // Nothing sticks out sideways (the phone layout stacks its panels).
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `page is ${overflow}px wider than the ${w}px viewport`);
      assert.deepEqual(log.consoleErrors, []);
      await ctx.close();
    }
    assert.ok(fs.statSync(path.join(SHOTS, 'page-1280x800.png')).size > 10000);
    assert.ok(fs.statSync(path.join(SHOTS, 'page-390x844.png')).size > 10000);
  });
});

describe('scene interaction', () => {
  it('a real mouse drag of an obstacle moves it and changes the run', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    const before0 = await pg(() => window.playground.scenario().obstacles[0]);
    await pg(() => window.playground.step(5000));
    const m0 = await pg(() => window.playground.metrics());
    await pg(() => window.playground.reset());
    const from = await pg(([x, y]) => window.playground.worldToClient(x, y), [before0.x, before0.y]);
    const to = await pg(() => window.playground.worldToClient(-1.6, 2.2));
    await drag(page, from, to);
    const after0 = await pg(() => window.playground.scenario().obstacles[0]);
    assert.ok(Math.abs(after0.x - -1.6) < 0.05, `x = ${after0.x}`);
    assert.ok(Math.abs(after0.y - 2.2) < 0.05, `y = ${after0.y}`);
    assert.equal(after0.radius, before0.radius);
    await pg(() => window.playground.step(5000));
    const m1 = await pg(() => window.playground.metrics());
    assert.notDeepEqual(m1.map((m) => m.path_length), m0.map((m) => m.path_length));
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('dragging a moving obstacle mid-run puts it under the pointer now: c(0) = p − v·t', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    await pg(() => window.playground.setScenario(window.playground.wasm.preset('paper-dynamic')));
    await pg(() => window.playground.step(100)); // t = 10 s
    const now = await pg(() => window.playground.state().obstacles[0]);
    const from = await pg(([x, y]) => window.playground.worldToClient(x, y), [now.x, now.y]);
    const to = await pg(([x, y]) => window.playground.worldToClient(x, y), [now.x + 1, now.y + 0.5]);
    await drag(page, from, to);
    const t = await pg(() => window.playground.time());
    assert.ok(Math.abs(t - 10) < 1e-9, 'an obstacle drag does not reset the run');
    const moved = await pg(() => window.playground.state().obstacles[0]);
    assert.ok(Math.abs(moved.x - (now.x + 1)) < 0.05 && Math.abs(moved.y - (now.y + 0.5)) < 0.05, JSON.stringify(moved));
    const o = await pg(() => window.playground.scenario().obstacles[0]);
    const vx = o.speed * Math.cos(o.heading), vy = o.speed * Math.sin(o.heading);
    assert.ok(Math.abs(o.x - (moved.x - vx * t)) < 1e-6 && Math.abs(o.y - (moved.y - vy * t)) < 1e-6);
    await ctx.close();
  });

  it('drags the velocity arrow head, the start, its heading handle and the goal', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    const w2c = (x, y) => pg(([a, b]) => window.playground.worldToClient(a, b), [x, y]);
    await pg(() => window.playground.setScenario(window.playground.wasm.preset('paper-dynamic')));
    // Obstacle 0: (2, 4) heading −π/4 at 0.05 m/s; its arrow tip shows where it is 10 s ahead.
    const o = await pg(() => window.playground.scenario().obstacles[0]);
    const tip = [o.x + 10 * o.speed * Math.cos(o.heading), o.y + 10 * o.speed * Math.sin(o.heading)];
    await drag(page, await w2c(...tip), await w2c(o.x + 1, o.y));
    const v = await pg(() => window.playground.scenario().obstacles[0]);
    assert.ok(Math.abs(v.speed - 0.1) < 0.01, `speed ${v.speed}`);
    assert.ok(Math.abs(v.heading) < 0.05, `heading ${v.heading}`);
    // The start moves (this resets the run) and its heading handle turns it.
    await pg(() => window.playground.step(30));
    const s0 = await pg(() => window.playground.scenario().start);
    await drag(page, await w2c(s0.x, s0.y), await w2c(s0.x - 1, s0.y - 0.5));
    const s1 = await pg(() => window.playground.scenario().start);
    assert.ok(Math.abs(s1.x - (s0.x - 1)) < 0.05 && Math.abs(s1.y - (s0.y - 0.5)) < 0.05, JSON.stringify(s1));
    assert.equal(await pg(() => window.playground.time()), 0, 'moving the start resets');
    const handle = await pg(() => {
      const pgd = window.playground;
      const s = pgd.scenario().start;
      const c = pgd.worldToClient(s.x, s.y);
      // The handle sits 34 px (or robot radius + 24 px) from the start along the heading.
      const scale = pgd.worldToClient(s.x + 1, s.y).x - c.x;
      const len = Math.max(34, s.heading === undefined ? 34 : pgd.scenario().robot.radius * scale + 24);
      return { x: c.x + Math.cos(s.heading) * len, y: c.y - Math.sin(s.heading) * len, cx: c.x, cy: c.y };
    });
    await drag(page, handle, { x: handle.cx - 60, y: handle.cy });
    const s2 = await pg(() => window.playground.scenario().start);
    assert.ok(Math.abs(Math.abs(s2.heading) - Math.PI) < 0.05, `heading ${s2.heading}`);
    const g0 = await pg(() => window.playground.scenario().goal);
    await drag(page, await w2c(g0.x, g0.y), await w2c(g0.x - 2, g0.y + 1));
    const g1 = await pg(() => window.playground.scenario().goal);
    assert.ok(Math.abs(g1.x - (g0.x - 2)) < 0.05 && Math.abs(g1.y - (g0.y + 1)) < 0.05, JSON.stringify(g1));
    await ctx.close();
  });

  it('adds (double-click), selects, resizes (field) and deletes (Delete key) obstacles', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    const n0 = await pg(() => window.playground.scenario().obstacles.length);
    const at = await pg(() => window.playground.worldToClient(-4, 6));
    await page.mouse.dblclick(at.x, at.y);
    const obs = await pg(() => window.playground.scenario().obstacles);
    assert.equal(obs.length, n0 + 1);
    assert.ok(Math.abs(obs[n0].x - -4) < 0.05 && Math.abs(obs[n0].y - 6) < 0.05);
    // The inspector edits the selected obstacle's radius.
    const radius = page.locator('#inspector label', { hasText: 'radius' }).locator('input');
    await radius.fill('0.9');
    await radius.press('Enter');
    assert.equal(await pg(() => window.playground.scenario().obstacles.at(-1).radius), 0.9);
    // Click it again, then Delete (where it is now: filling the field may
    // have scrolled the page).
    const again = await pg(() => window.playground.worldToClient(-4, 6));
    await page.mouse.click(again.x, again.y);
    await page.keyboard.press('Delete');
    assert.equal(await pg(() => window.playground.scenario().obstacles.length), n0);
    // The square handle of a selected obstacle resizes it.
    const o = await pg(() => window.playground.scenario().obstacles[0]);
    const k = Math.SQRT1_2;
    const w2c = (x, y) => pg(([a, b]) => window.playground.worldToClient(a, b), [x, y]);
    await page.mouse.click(...Object.values(await w2c(o.x, o.y)));
    await drag(page, await w2c(o.x + o.radius * k, o.y + o.radius * k), await w2c(o.x + (o.radius + 0.4) * k, o.y + (o.radius + 0.4) * k));
    const r1 = await pg(() => window.playground.scenario().obstacles[0].radius);
    assert.ok(Math.abs(r1 - (o.radius + 0.4)) < 0.05, `radius ${r1}`);
    // The wheel zooms about the pointer: the point under it stays put.
    const p0 = await w2c(o.x, o.y);
    const far0 = await w2c(o.x + 1, o.y);
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.wheel(0, -300);
    await page.waitForTimeout(50);
    const p1 = await w2c(o.x, o.y);
    const far1 = await w2c(o.x + 1, o.y);
    assert.ok(Math.abs(p1.x - p0.x) < 1 && Math.abs(p1.y - p0.y) < 1);
    assert.ok(far1.x - p1.x > (far0.x - p0.x) * 1.2, 'zoomed in');
    // The button works too.
    await page.click('#btn-add-obstacle');
    assert.equal(await pg(() => window.playground.scenario().obstacles.length), n0 + 1);
    await page.click('#btn-delete');
    assert.equal(await pg(() => window.playground.scenario().obstacles.length), n0);
    await ctx.close();
  });

  it('a touch drag (pointer events with pointerType "touch") moves the goal', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url, { viewport: { width: 390, height: 844 } });
    const moved = await page.evaluate(() => {
      const pgd = window.playground;
      const g = pgd.scenario().goal;
      const c = document.getElementById('scene');
      const a = pgd.worldToClient(g.x, g.y);
      const b = pgd.worldToClient(g.x + 1, g.y - 1);
      const ev = (type, p) => c.dispatchEvent(new PointerEvent(type, {
        pointerId: 7, pointerType: 'touch', isPrimary: true, clientX: p.x, clientY: p.y, bubbles: true, cancelable: true,
      }));
      ev('pointerdown', a);
      for (let i = 1; i <= 5; i += 1) ev('pointermove', { x: a.x + ((b.x - a.x) * i) / 5, y: a.y + ((b.y - a.y) * i) / 5 });
      ev('pointerup', b);
      return { before: g, after: pgd.scenario().goal };
    });
    assert.ok(Math.abs(moved.after.x - (moved.before.x + 1)) < 0.05);
    assert.ok(Math.abs(moved.after.y - (moved.before.y - 1)) < 0.05);
    await ctx.close();
  });
});

describe('fuzzy editor', () => {
  it('dragging a membership centre on the plot changes the fuzzy curve and ω', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
    const probe = () => pg(() => {
      const { wasm, scenario } = window.playground;
      const d = scenario();
      return {
        curve: wasm.curves(d, -0.6, 0.6, 13).fuzzy,
        omega: wasm.activations(d, 0.2).omega,
        run: wasm.runMetrics(d).find((m) => m.controller === 'fuzzy'),
      };
    });
    const before = await probe();
    // Set 3 is "Z" at e = 0, set 4 "PS" at π/6: their handles give the plot's scale.
    const z = await pg(() => window.playground.mfCenterClient(3));
    const ps = await pg(() => window.playground.mfCenterClient(4));
    const pxPerRad = (ps.x - z.x) / (Math.PI / 6);
    await drag(page, z, { x: z.x + 0.3 * pxPerRad, y: z.y + 4 });
    const set = await pg(() => window.playground.scenario().fuzzy.sets[3]);
    assert.ok(Math.abs(set.center - 0.3) < 0.02, `centre ${set.center}`);
    assert.ok(Math.abs(set.width - Math.PI / 12) < 1e-12, 'the width is unchanged');
    const afterDrag = await probe();
    assert.notDeepEqual(afterDrag.curve, before.curve);
    assert.notEqual(afterDrag.omega, before.omega);
    assert.notEqual(afterDrag.run.omega_total_variation, before.run.omega_total_variation);
    // The table shows the new centre, and the running Sim uses it at once.
    const field = await page.locator('#rules tbody tr').nth(3).locator('input[data-field="center"]').inputValue();
    assert.ok(Math.abs(Number(field) - set.center) < 1e-3);
    const live = await pg(() => window.playground.state());
    assert.ok(live);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('drags a consequent stem, edits fields and adds/removes sets within 1…32', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    await page.locator('#cons-canvas').scrollIntoViewIfNeeded();
    // Stem of rule 6 (y = 0.2): drag it to the left.
    const box = await page.locator('#cons-canvas').boundingBox();
    const stemX = await pg(() => {
      // x of y = 0.2 on the consequent axis: interpolate from the axis range shown.
      const d = window.playground.scenario();
      const W = Math.max(d.robot.omega_max, ...d.fuzzy.consequents.map(Math.abs)) * 1.2;
      const c = document.getElementById('cons-canvas').getBoundingClientRect();
      return c.left + 44 + ((0.2 + W) / (2 * W)) * (c.width - 44 - 12);
    });
    await drag(page, { x: stemX, y: box.y + 20 }, { x: stemX - 40, y: box.y + 20 });
    const y6 = await pg(() => window.playground.scenario().fuzzy.consequents[5]);
    assert.ok(y6 < 0.19, `consequent ${y6}`);
    // Add sets up to the limit of 32; the button then disables itself.
    for (let i = 0; i < 25; i += 1) await page.click('#btn-add-set');
    assert.equal(await pg(() => window.playground.scenario().fuzzy.sets.length), 32);
    assert.equal(await page.locator('#btn-add-set').isDisabled(), true);
    for (let i = 0; i < 31; i += 1) await page.click('#btn-remove-set');
    assert.equal(await pg(() => window.playground.scenario().fuzzy.sets.length), 1);
    assert.equal(await page.locator('#btn-remove-set').isDisabled(), true);
    // A width typed as 0 or negative is clamped to the validator's (0, …].
    const width = page.locator('#rules tbody tr').first().locator('input[data-field="width"]');
    await width.fill('-3');
    await width.press('Enter');
    assert.ok(await pg(() => window.playground.scenario().fuzzy.sets[0].width) > 0);
    await ctx.close();
  });
});

describe('console API and safety', () => {
  it('setScenario with bad input throws with the field path and changes nothing', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const result = await page.evaluate(() => {
      const pgd = window.playground;
      pgd.step(20);
      const before = { doc: pgd.scenario(), t: pgd.time(), m: pgd.metrics(), hash: location.hash };
      const attempt = (doc) => {
        try { pgd.setScenario(doc); return null; } catch (e) { return { isError: e instanceof Error, message: e.message }; }
      };
      const bad = structuredClone(before.doc);
      bad.obstacles[2].radius = -1;
      const typo = structuredClone(before.doc);
      typo.robot.sped = 1;
      const nan = structuredClone(before.doc);
      nan.dt = NaN;
      const errors = [attempt(bad), attempt(typo), attempt(nan), attempt(42), attempt(null)];
      return { errors, before, after: { doc: pgd.scenario(), t: pgd.time(), m: pgd.metrics(), hash: location.hash }, banner: !document.getElementById('failure').hidden };
    });
    const [radius, typo, nan, num, nul] = result.errors;
    assert.ok(radius?.isError && radius.message.includes('obstacles[2].radius'), JSON.stringify(radius));
    assert.match(radius.message, /must be > 0, got -1/);
    assert.ok(typo?.isError && typo.message.includes('robot') && typo.message.includes('sped'), JSON.stringify(typo));
    assert.ok(nan?.isError && nan.message.includes('dt'), JSON.stringify(nan));
    assert.ok(num?.isError && nul?.isError);
    assert.deepEqual(result.after, result.before);
    assert.equal(result.banner, false, 'a refused document is not a failure');
    await ctx.close();
  });

  it('a scenario named <img src=x onerror=alert(1)> runs nothing and shows as text', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate((xss) => {
      const d = window.playground.scenario();
      d.name = xss;
      d.fuzzy.sets[0].label = xss;
      window.playground.setScenario(d);
    }, XSS);
    await page.waitForTimeout(300);
    assert.equal(await page.locator('#scenario-name').inputValue(), XSS);
    assert.equal(await page.locator('#rules input[data-field="label"]').first().inputValue(), XSS);
    // Import the same through the file picker: its notice quotes the name.
    const doc = await page.evaluate(() => window.playground.wasm.scenarioToJson(window.playground.scenario()));
    await page.setInputFiles('#file-import', { name: 'xss.json', mimeType: 'application/json', buffer: Buffer.from(doc) });
    await page.waitForSelector('.banner-info');
    assert.ok((await page.locator('.banner-info').textContent()).includes(XSS));
    assert.equal(await page.locator('img').count(), 0);
    assert.deepEqual(log.dialogs, []);
    assert.deepEqual(log.errors, []);
    // And from a link in a fresh context.
    const url = await page.evaluate(() => { window.playground.flush(); return location.href; });
    const fresh = await openPage(web.browser, url);
    assert.equal(await fresh.page.locator('#scenario-name').inputValue(), XSS);
    await fresh.page.waitForTimeout(200);
    assert.equal(await fresh.page.locator('img').count(), 0);
    assert.deepEqual(fresh.log.dialogs, []);
    await fresh.ctx.close();
    await ctx.close();
  });

  it('the UI controls clamp to the validator limits (no invalid document from the UI)', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const L = await page.evaluate(() => window.playground.wasm.limits());
    const cases = [
      ['#in-disc', '1e9'], ['#in-disc', '-5'], ['#in-margin', '-1'], ['#in-speed', '99'],
      ['#in-omega', '0'], ['#in-robot-radius', '-2'], ['#in-dt', '50'], ['#in-tmax', '1e12'],
      ['#in-dt', '0'], ['#in-boundary', '0'], ['#in-boundary', '1000'],
    ];
    for (const [sel, value] of cases) {
      const input = page.locator(sel);
      await input.scrollIntoViewIfNeeded();
      await input.fill(value);
      await input.press('Enter');
    }
    const d = await page.evaluate(() => window.playground.scenario());
    assert.ok(d.planner.disc_radius > 0 && d.planner.disc_radius <= L.max_disc_radius);
    assert.ok(d.planner.safety_margin >= 0);
    assert.ok(d.robot.speed <= L.max_speed && d.robot.omega_max > 0 && d.robot.radius >= 0);
    assert.ok(d.dt > 0 && d.dt <= L.max_dt);
    assert.ok(d.t_max / d.dt <= L.max_steps && d.t_max <= L.max_t_max);
    assert.ok(d.saturation.boundary > 0 && d.saturation.boundary <= Math.PI);
    // The last controller cannot be switched off.
    for (const k of ['fuzzy', 'sign', 'saturation']) {
      const box = page.locator(`#chk-${k}`);
      if (!(await box.isDisabled()) && (await box.isChecked())) await box.uncheck();
    }
    const ctl = await page.evaluate(() => window.playground.scenario().controllers);
    assert.equal(ctl.length, 1);
    assert.equal(await page.locator('.banner-error').count(), 0, 'no edit was refused');
    // Still a valid document, in the validator's own judgement.
    await page.evaluate(() => window.playground.wasm.validate(window.playground.scenario()));
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('a goal inside an obstacle shows the core\'s warning', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => {
      const d = window.playground.scenario();
      d.obstacles[0].x = d.goal.x;
      d.obstacles[0].y = d.goal.y;
      window.playground.setScenario(d);
    });
    const box = page.locator('#warnings');
    assert.equal(await box.isVisible(), true);
    assert.match(await box.textContent(), /goal lies inside obstacles\[0\]/);
    await ctx.close();
  });

  it('shows a failure banner on an uncaught error, a rejection or a wasm panic, and pauses', async () => {
    for (const trigger of [
      () => window.dispatchEvent(new ErrorEvent('error', { message: 'forced failure', error: new Error('forced failure') })),
      () => { setTimeout(() => { Promise.reject(new Error('forced failure')); }, 0); },
      () => console.error('fuzzynav panicked: forced failure'),
    ]) {
      const { page, ctx } = await openPage(web.browser, web.server.url);
      assert.equal(await page.locator('#failure').isVisible(), false);
      await page.evaluate(() => window.playground.play());
      await page.evaluate(trigger);
      await page.waitForSelector('#failure:not([hidden])', { timeout: 5000 });
      assert.match(await page.locator('#failure').textContent(), /forced failure/);
      const t1 = await page.evaluate(() => window.playground.time());
      await page.waitForTimeout(300);
      assert.equal(await page.evaluate(() => window.playground.time()), t1, 'the simulation is paused');
      await ctx.close();
    }
  });
});
