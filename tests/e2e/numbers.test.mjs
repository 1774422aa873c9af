// Numbers the page shows: a refusal writes a huge number in short notation,
// and rounding noise of the mirror-symmetric default controller does not
// show as a command (the Eq. 9 readout, the trace CSV download).
// Run from the repo root after `trunk build --release`:
//   node --test tests/e2e/numbers.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { useBrowser, openPage, retype } from './helpers.mjs';

const web = useBrowser();

describe('numbers on the page', () => {
  it('a width of 1e308 typed into σ is refused in short notation, and nothing changes', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const before = await page.evaluate(() => window.playground.scenario().fuzzy.sets[0].width);
    const field = page.locator('#rules tbody tr[data-index="0"] input[data-field="width"]');
    await retype(page, field, '1e308', 'Enter');
    const message = 'fuzzy.sets[0].width must be <= 1000000, got 1e+308';
    await page.waitForFunction((m) => document.body.innerText.includes(m), message, { timeout: 5000 });
    const text = await page.evaluate(() => document.body.innerText);
    assert.doesNotMatch(text, /0{20}/, 'a number written out digit by digit');
    assert.equal(await page.evaluate(() => window.playground.scenario().fuzzy.sets[0].width), before);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('aimed at the goal, the default controller turns by no more than rounding, and the page says 0: in the readout and in the trace CSV', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.step(0));
    const act = await page.evaluate(() => window.playground._app.frame.act);
    assert.ok(act, 'the Eq. 9 readout explains a robot');
    // paper-static starts aimed at the goal: the planner's e is one ulp of
    // π/2 (2.2e-16, from atan2), not 0. The controller is exactly odd, so ω
    // has e's sign and its size (before the fix, ω(0) = −5.8e-20 turned the
    // other way); the page writes both as 0 and keeps the exact value in the
    // title only.
    assert.ok(Math.abs(act.e) <= 4.5e-16, `e = ${act.e}`);
    assert.ok(Math.abs(act.omega) <= Math.abs(act.e), `ω = ${act.omega}`);
    assert.ok(act.omega === 0 || Math.sign(act.omega) === Math.sign(act.e), `ω = ${act.omega} turns against e = ${act.e}`);
    const shown = await page.$eval('#eq9', (el) => el.innerText);
    assert.doesNotMatch(shown, /e-\d/, shown);
    assert.match(shown, /ω = 0 rad\/s/, shown);

    // The trace download (the button, as a user gets it) spells numbers with
    // exponents and starts from a command of exactly 0.
    await page.evaluate(() => window.playground.step(50));
    const button = page.locator('#btn-trace-csv');
    await button.scrollIntoViewIfNeeded();
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    const csv = fs.readFileSync(await download.path(), 'utf8');
    const fuzzy = csv.split('\n').filter((l) => l.includes(',fuzzy,'));
    assert.equal(fuzzy[0], '0.0,fuzzy,0.0,0.0,1.5707963267948966,0.0,0.0,0');
    assert.match(fuzzy[1], /^0\.1,fuzzy,1\.2246467991473534e-18,/);
    assert.doesNotMatch(csv, /0\.0000000/, 'a tiny number written out with its zeros');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
