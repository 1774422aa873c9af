// Undo/redo of scenario edits (web/js/shared/undo.js) in headless Chromium:
// one step per drag and per field, preset loads, imports and setScenario,
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y and the two buttons, and the browser's own
// text undo left alone inside text fields.
// Run after `trunk build --release`: node --test tests/e2e/undo.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, drag } from './helpers.mjs';

const web = useBrowser();

async function fresh() {
  const opened = await openPage(web.browser, web.server.url);
  const pg = (fn, arg) => opened.page.evaluate(fn, arg);
  return { ...opened, pg };
}

describe('undo and redo', () => {
  it('a whole drag is one step, undone and redone exactly', async () => {
    const { page, ctx, log, pg } = await fresh();
    const start = await pg(() => playground.scenario());
    assert.deepEqual(await pg(() => playground.undoState()), { undo: 0, redo: 0 });
    assert.equal(await page.isDisabled('#btn-undo'), true);
    assert.equal(await page.isDisabled('#btn-redo'), true);
    const o = start.obstacles[0];
    const from = await pg(([x, y]) => playground.worldToClient(x, y), [o.x, o.y]);
    const to = await pg(() => playground.worldToClient(-1.6, 2.2));
    await drag(page, from, to, 20);
    const dragged = await pg(() => playground.scenario());
    assert.ok(Math.abs(dragged.obstacles[0].x + 1.6) < 0.05, 'the drag moved the obstacle');
    assert.deepEqual(await pg(() => playground.undoState()), { undo: 1, redo: 0 }, '20 pointer moves, one undo step');
    assert.equal(await page.isEnabled('#btn-undo'), true);
    assert.equal(await pg(() => playground.undo()), true);
    assert.deepEqual(await pg(() => playground.scenario()), start, 'undo puts the document back exactly');
    assert.deepEqual(await pg(() => playground.undoState()), { undo: 0, redo: 1 });
    assert.equal(await pg(() => playground.undo()), false, 'nothing more to undo');
    assert.equal(await pg(() => playground.redo()), true);
    assert.deepEqual(await pg(() => playground.scenario()), dragged, 'redo puts the drag back exactly');
    // Two drags are two steps.
    const from2 = await pg(() => playground.worldToClient(-1.6, 2.2));
    const to2 = await pg(() => playground.worldToClient(-1, 3));
    await drag(page, from2, to2);
    assert.deepEqual(await pg(() => playground.undoState()), { undo: 2, redo: 0 }, 'a new edit clears the redo list');
    await pg(() => playground.undo());
    assert.deepEqual(await pg(() => playground.scenario()), dragged);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('typing in a field is one step; Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and the buttons', async () => {
    const { page, ctx, log, pg } = await fresh();
    const start = await pg(() => playground.scenario());
    await page.click('#in-disc');
    await page.fill('#in-disc', '');
    await page.keyboard.type('1.25');
    await page.locator('#in-disc').dispatchEvent('change');
    await page.locator('#scene').focus();
    const edited = await pg(() => playground.scenario());
    assert.equal(edited.planner.disc_radius, 1.25);
    assert.deepEqual(await pg(() => playground.undoState()), { undo: 1, redo: 0 }, 'keystrokes fold into one step');
    // Keys on the page (focus on the scene canvas, not a text field).
    await page.keyboard.press('Control+z');
    assert.deepEqual(await pg(() => playground.scenario()), start, 'Ctrl+Z');
    assert.equal(await page.inputValue('#in-disc'), String(start.planner.disc_radius), 'the field shows the undone value');
    await page.keyboard.press('Control+Shift+Z');
    assert.deepEqual(await pg(() => playground.scenario()), edited, 'Ctrl+Shift+Z');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+y');
    assert.deepEqual(await pg(() => playground.scenario()), edited, 'Ctrl+Y');
    // The buttons.
    await page.click('#btn-undo');
    assert.deepEqual(await pg(() => playground.scenario()), start, 'Undo button');
    assert.equal(await page.isEnabled('#btn-redo'), true);
    await page.click('#btn-redo');
    assert.deepEqual(await pg(() => playground.scenario()), edited, 'Redo button');
    assert.equal(await page.isDisabled('#btn-redo'), true);
    // A checkbox (controllers) is an edit too, undone from the keyboard with the focus still on it.
    await page.click('#chk-saturation');
    const withSat = await pg(() => playground.scenario());
    assert.notDeepEqual(withSat.controllers, edited.controllers);
    await page.keyboard.press('Control+z');
    assert.deepEqual(await pg(() => playground.scenario()), edited, 'Ctrl+Z on a checkbox undoes the scenario edit');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('Ctrl+Z inside a text field is the browser\'s text undo, not a scenario undo', async () => {
    const { page, ctx, pg } = await fresh();
    await page.click('#in-tmax');
    await page.fill('#in-tmax', '250');
    await page.locator('#in-tmax').dispatchEvent('change');
    await page.locator('#scene').focus();
    const before = await pg(() => playground.undoState());
    await page.click('#scenario-name');
    await page.keyboard.press('End');
    await page.keyboard.type('X');
    await page.keyboard.press('Control+z');
    // Whatever the browser's text undo did, the scenario stack was not popped.
    const after = await pg(() => playground.undoState());
    assert.ok(after.redo === 0, `a scenario edit was undone from inside the name field: ${JSON.stringify(after)}`);
    assert.equal((await pg(() => playground.scenario())).t_max, 250);
    assert.ok(after.undo >= before.undo);
    await ctx.close();
  });

  it('preset load, import and setScenario are undoable replacements', async () => {
    const { page, ctx, log, pg } = await fresh();
    await pg(() => playground.setScenario({ ...playground.scenario(), t_max: 123, name: 'mine' }));
    const mine = await pg(() => playground.scenario());
    assert.equal(mine.name, 'mine');
    await page.selectOption('#preset-select', 'paper-dynamic');
    assert.equal((await pg(() => playground.scenario())).name, 'paper-dynamic');
    await page.locator('#scene').focus();
    await page.keyboard.press('Control+z');
    assert.deepEqual(await pg(() => playground.scenario()), mine, 'undo of a preset load');
    assert.equal(await pg(() => playground.time()), 0, 'a replacement undoes to a fresh run');
    const text = JSON.stringify({ ...(await pg(() => playground.wasm.preset('blind-spot'))), name: 'imported one' });
    await page.setInputFiles('#file-import', { name: 'one.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => playground.scenario().name === 'imported one');
    assert.equal(await pg(() => playground.undo()), true);
    assert.deepEqual(await pg(() => playground.scenario()), mine, 'undo of an import');
    assert.equal(await pg(() => playground.undo()), true);
    assert.equal((await pg(() => playground.scenario())).name, 'paper-static', 'undo of setScenario');
    assert.equal(await pg(() => playground.redo()), true);
    assert.equal(await pg(() => playground.redo()), true);
    assert.equal((await pg(() => playground.scenario())).name, 'imported one', 'redo of the import');
    // A refused edit is no step.
    const n = (await pg(() => playground.undoState())).undo;
    await assert.rejects(pg(() => playground.setScenario({ dt: -1 })));
    assert.equal((await pg(() => playground.undoState())).undo, n);
    // Undo is persisted like any edit: the link and localStorage follow.
    await pg(() => playground.undo());
    await pg(() => playground.flush());
    const saved = await pg(() => JSON.parse(localStorage.getItem('fuzzynav.scenario.v1')));
    assert.deepEqual(saved, mine);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
