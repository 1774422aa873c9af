// Keeping and sharing: the URL hash alone reproduces a scenario; every change
// is saved to localStorage and restored on reload; the hash wins over
// storage; unreadable hashes and storage entries fall back visibly and keep
// their raw text; export/import round-trip in the CLI's schema.

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, base64url } from './helpers.mjs';

const KEY = 'fuzzynav.scenario.v1';

const web = useBrowser();

/** An edited scenario: a preset with obstacles, fuzzy sets and planner changed. */
function edit(d) {
  d.name = 'shared ✓ scenario';
  d.obstacles.push({ x: -2.5, y: 7, radius: 0.35, heading: 0.4, speed: 0.07 });
  d.obstacles[1].x += 0.25;
  d.fuzzy.sets[2].width = 0.41;
  d.fuzzy.sets[4].center = 0.6;
  d.fuzzy.consequents[6] = 0.27;
  d.planner.mode = 'extent';
  d.planner.disc_radius = 0.8;
  d.saturation.boundary = 0.3;
  d.controllers = ['fuzzy', 'saturation'];
  return d;
}

describe('URL hash and localStorage', () => {
  it('the URL alone reproduces a scenario in a fresh context', async () => {
    const a = await openPage(web.browser, web.server.url);
    const url = await a.page.evaluate((src) => {
      const d = (0, eval)(`(${src})`)(window.playground.scenario());
      window.playground.setScenario(d);
      return location.href;
    }, edit.toString());
    const expected = await a.page.evaluate(() => window.playground.scenario());
    const m = await a.page.evaluate(() => { window.playground.step(3000); return window.playground.metrics(); });
    assert.match(url, /#s=[A-Za-z0-9_-]+$/);
    await a.ctx.close();

    const b = await openPage(web.browser, url);
    assert.deepEqual(await b.page.evaluate(() => window.playground.scenario()), expected);
    const m2 = await b.page.evaluate(() => { window.playground.step(3000); return window.playground.metrics(); });
    assert.deepEqual(m2, m, 'the same run, to the bit');
    assert.equal(await b.page.locator('.banner-warn').count(), 0);
    assert.deepEqual(b.log.consoleErrors, []);
    await b.ctx.close();
  });

  it('every change is saved to localStorage and restored on reload; the hash wins', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    // A change through the UI (a field), not the API.
    await page.locator('#in-disc').fill('0.95');
    await page.locator('#in-disc').press('Enter');
    await page.waitForFunction((k) => JSON.parse(localStorage.getItem(k) || '{}')?.planner?.disc_radius === 0.95, KEY);
    await page.goto(web.server.url); // no hash
    await page.evaluate(() => window.playground.ready);
    assert.equal(await page.evaluate(() => window.playground.scenario().planner.disc_radius), 0.95);
    // A link with another scenario beats what is stored.
    const other = await page.evaluate(() => { const d = window.playground.wasm.preset('gap'); return JSON.stringify(d); });
    await page.goto(`${web.server.url}#s=${base64url(other)}`);
    await page.evaluate(() => window.playground.ready);
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'gap');
    await ctx.close();
  });

  it('a corrupted hash falls back to the default, says so and keeps the raw text', async () => {
    for (const [hash, raw] of [
      ['#s=%%%not-base64!!', null],
      [`#s=${base64url('{"name": "half a docu')}`, '{"name": "half a docu'],
      [`#s=${base64url('{"name":"x","dt":0.1}')}`, '{"name":"x","dt":0.1}'],
    ]) {
      const { page, ctx, log } = await openPage(web.browser, web.server.url + hash);
      assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
      const notice = page.locator('.banner-warn');
      assert.equal(await notice.isVisible(), true);
      assert.match(await notice.textContent(), /link.*unreadable.*default scenario/s);
      const text = await notice.locator('textarea').inputValue();
      assert.ok(text.includes(raw ?? 'not-base64'), text);
      assert.equal(await notice.getByRole('button', { name: 'Download text' }).isVisible(), true);
      assert.equal(await notice.getByRole('button', { name: 'Copy text' }).isVisible(), true);
      assert.deepEqual(log.errors, []);
      assert.equal(await page.locator('#failure').isVisible(), false);
      await ctx.close();
    }
  });

  it('a corrupted localStorage entry falls back, says so and keeps the raw text', async () => {
    // Write the bad entry from another page of the same origin (the app itself
    // saves its scenario when it is left, which would overwrite it).
    const ctx = await web.browser.newContext({ viewport: { width: 1280, height: 800 } });
    const setup = await ctx.newPage();
    await setup.goto(`${web.server.url}favicon.svg`);
    await setup.evaluate((k) => localStorage.setItem(k, '{"name": "broken", "dt": -1, oops'), KEY);
    await setup.close();
    const { page } = await openPage(web.browser, web.server.url, { context: ctx });
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
    const notice = page.locator('.banner-warn');
    assert.equal(await notice.isVisible(), true);
    assert.match(await notice.textContent(), /saved in this browser/);
    assert.equal(await notice.locator('textarea').inputValue(), '{"name": "broken", "dt": -1, oops');
    // The unreadable text is also put aside in storage, so the next save does not lose it.
    assert.equal(await page.evaluate(() => localStorage.getItem('fuzzynav.scenario.unreadable')), '{"name": "broken", "dt": -1, oops');
    // A download of the raw text is offered.
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      notice.getByRole('button', { name: 'Download text' }).click(),
    ]);
    assert.match(download.suggestedFilename(), /unreadable/);
    await ctx.close();
  });

  it('exports JSON in the CLI schema and imports it back; a bad import changes nothing', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.evaluate((src) => window.playground.setScenario((0, eval)(`(${src})`)(window.playground.scenario())), edit.toString());
    const expected = await page.evaluate(() => window.playground.scenario());
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export')]);
    const fs = await import('node:fs/promises');
    const text = await fs.readFile(await download.path(), 'utf8');
    assert.deepEqual(JSON.parse(text), expected);
    await page.selectOption('#preset-select', 'blind-spot');
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'blind-spot');
    await page.setInputFiles('#file-import', { name: 'back.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction((n) => window.playground.scenario().name === n, expected.name);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), expected);
    // A bad file: an error notice naming the field, and the scenario stays.
    const bad = JSON.parse(text);
    bad.obstacles[0].radius = 0;
    await page.setInputFiles('#file-import', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
    await page.waitForSelector('.banner-error');
    assert.match(await page.locator('.banner-error').textContent(), /obstacles\[0\]\.radius/);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), expected);
    // Reset to preset restores the chosen preset.
    await page.click('#btn-reset-preset');
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'blind-spot');
    await ctx.close();
  });
});
