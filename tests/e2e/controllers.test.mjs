// Named controllers edited on the page (spec §12): the Controllers list adds,
// duplicates, renames and removes robots through the undo stack and the wasm
// validator; the fuzzy editor edits the fuzzy controller the user picks; the
// tuner tunes the one it is told to and Apply writes it back where it came
// from; a batch episode opens as the scenario on screen; the batch runs the
// user's fields file. Each compares with the CLI where the CLI has the answer.
// Needs release builds of the page and the CLI:
//   cargo build --release -p fuzzynav-cli && trunk build --release
//   node --test tests/e2e/controllers.test.mjs

import { describe, it, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, cli, cliResult, requireCli, useTempDir } from './helpers.mjs';

const web = useBrowser();
const tmp = useTempDir('fuzzynav-ctl-');

before(() => {
  requireCli();
});

function cliJson(args) {
  const { fuzzynav: _b, scenario_sha256: _s, ...rest } = JSON.parse(cli(args, { cwd: tmp() }));
  return rest;
}

/** Writes the page's scenario as the page exports it, returns the file. */
async function exportDoc(page, name) {
  const file = path.join(tmp(), name);
  fs.writeFileSync(file, await page.evaluate(() => window.playground.wasm.scenarioToJson(window.playground.scenario())));
  return file;
}

/** Runs the page's scenario to its end; the metrics of every robot. */
async function runToEnd(page) {
  return page.evaluate(() => {
    const pg = window.playground;
    pg.reset();
    while (pg.step(2000)) { /* until every robot stops */ }
    return pg.metrics();
  });
}

describe('the Controllers list', () => {
  it('add, rename, duplicate and remove: the expected document, refusals said next to the field, undo and redo', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const start = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(start.controllers, ['fuzzy', 'sign', 'saturation']);
    // The kinds come from the core, through the façade: the Add menu and the on/off boxes.
    const kinds = await page.evaluate(() => window.playground.wasm.limits().controller_kinds);
    assert.deepEqual(kinds, ['fuzzy', 'sign', 'saturation']);
    assert.deepEqual(await page.$$eval('#ctl-add-kind option', (os) => os.map((o) => o.value)), kinds);
    assert.deepEqual(await page.$$eval('.controllers input[type="checkbox"]', (els) => els.map((e) => e.id)), kinds.map((k) => `chk-${k}`));

    // Add a second fuzzy controller with the keyboard.
    await page.focus('#ctl-add-kind');
    await page.selectOption('#ctl-add-kind', 'fuzzy');
    await page.focus('#ctl-add');
    await page.keyboard.press('Enter');
    let doc = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(doc.controllers, ['fuzzy', 'sign', 'saturation', { name: 'fuzzy-2', kind: 'fuzzy' }]);
    assert.equal(doc.version, 3);
    // The focus went to the new row's name field.
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'ctl-name-3');

    // A bad name: refused with the validator's line naming the field; the
    // text stays as typed and nothing changes.
    await page.fill('#ctl-name-3', 'Fuzzy Wide');
    await page.press('#ctl-name-3', 'Enter');
    const note = page.locator('.field-note', { hasText: 'controllers[3].name must be 1 to 40 characters of a-z 0-9 - _ ., got "Fuzzy Wide"' });
    await note.waitFor();
    assert.equal(await page.inputValue('#ctl-name-3'), 'Fuzzy Wide');
    assert.deepEqual((await page.evaluate(() => window.playground.scenario())).controllers, doc.controllers);
    // A name in use: refused too.
    await page.fill('#ctl-name-3', 'sign');
    await page.press('#ctl-name-3', 'Enter');
    await page.locator('.field-note', { hasText: 'controllers[3].name must be unique, got "sign", the name of controllers[1]' }).waitFor();
    assert.deepEqual((await page.evaluate(() => window.playground.scenario())).controllers, doc.controllers);

    // Escape puts the name back.
    await page.press('#ctl-name-3', 'Escape');
    assert.equal(await page.inputValue('#ctl-name-3'), 'fuzzy-2');
    // A good name.
    await page.fill('#ctl-name-3', 'wide');
    await page.press('#ctl-name-3', 'Enter');
    // Rename a string entry: it becomes the object {name, kind}.
    await page.fill('#ctl-name-2', 'sat');
    await page.press('#ctl-name-2', 'Enter');
    // Duplicate "wide" and remove "sign", with real clicks.
    await page.click('#ctl-dup-3');
    await page.click('#ctl-remove-1');
    doc = await page.evaluate(() => window.playground.scenario());
    const want = ['fuzzy', { name: 'sat', kind: 'saturation' }, { name: 'wide', kind: 'fuzzy' }, { name: 'wide-2', kind: 'fuzzy' }];
    assert.deepEqual(doc.controllers, want);
    assert.equal(doc.version, 3);
    // Everything else is the document it was.
    assert.deepEqual({ ...doc, controllers: null, version: null }, { ...start, controllers: null, version: null });
    // The page shows one robot per entry, named.
    assert.deepEqual(await page.$$eval('#legend .chip-name', (els) => els.map((e) => e.textContent)), ['fuzzy', 'sat', 'wide', 'wide-2']);
    assert.deepEqual(await page.evaluate(() => window.playground.state().robots.map((r) => r.name)), ['fuzzy', 'sat', 'wide', 'wide-2']);
    // The on/off boxes are off limits for a named list.
    assert.deepEqual(await page.$$eval('.controllers input[type="checkbox"]', (els) => els.map((e) => e.disabled)), [true, true, true]);

    // The page runs it as the CLI does.
    const file = await exportDoc(page, 'edited.json');
    assert.deepEqual(await runToEnd(page), cliJson(['run', file]).robots);

    // Five edits (add, two renames, duplicate, remove), each one undo step.
    for (let k = 0; k < 5; k++) assert.equal(await page.evaluate(() => window.playground.undo()), true);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), start);
    for (let k = 0; k < 5; k++) await page.click('#btn-redo');
    assert.deepEqual((await page.evaluate(() => window.playground.scenario())).controllers, want);

    // The last controller cannot be removed; at 8 nothing more can be added.
    await page.evaluate((d) => window.playground.setScenario({ ...d, controllers: ['sign'] }), start);
    assert.equal(await page.isDisabled('#ctl-remove-0'), true);
    await page.selectOption('#ctl-add-kind', 'sign');
    for (let k = 0; k < 7; k++) await page.click('#ctl-add');
    const eight = (await page.evaluate(() => window.playground.scenario())).controllers;
    assert.deepEqual(eight, ['sign', ...[2, 3, 4, 5, 6, 7, 8].map((n) => ({ name: `sign-${n}`, kind: 'sign' }))]);
    assert.equal(await page.isDisabled('#ctl-add'), true);
    assert.equal(await page.isDisabled('#ctl-dup-0'), true);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a saturation object\'s own boundary is edited in its row', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const start = await page.evaluate(() => window.playground.scenario());
    await page.evaluate((d) => window.playground.setScenario({ ...d, version: 3, controllers: ['saturation', { name: 'sat-wide', kind: 'saturation' }] }), start);
    assert.equal(await page.locator('#ctl-boundary-0').count(), 0, 'a string entry runs the top-level boundary (the field above)');
    await page.fill('#ctl-boundary-1', '45');
    await page.press('#ctl-boundary-1', 'Enter');
    const doc = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(doc.controllers[1], { name: 'sat-wide', kind: 'saturation', boundary: Math.PI / 4 });
    assert.equal(doc.saturation.boundary, start.saturation.boundary);
    await page.fill('#ctl-boundary-1', '0');
    await page.press('#ctl-boundary-1', 'Enter');
    await page.locator('.field-note', { hasText: 'controllers[1].boundary must be > 0, got 0' }).waitFor();
    assert.deepEqual((await page.evaluate(() => window.playground.scenario())).controllers[1].boundary, Math.PI / 4);
    await ctx.close();
  });
});

describe('the fuzzy editor and the tuner on a named controller', () => {
  it('the picked controller is the one edited; its robot runs as the CLI runs it', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const start = await page.evaluate(() => window.playground.scenario());
    await page.evaluate((d) => window.playground.setScenario({ ...d, version: 3, controllers: ['fuzzy', 'sign', { name: 'fz-b', kind: 'fuzzy' }] }), start);
    assert.equal(await page.isVisible('#fuzzy-target'), true);
    assert.deepEqual(await page.$$eval('#fuzzy-target option', (os) => os.map((o) => o.textContent)), ['fuzzy (the top-level sets)', 'fz-b (the top-level sets until edited)']);
    await page.selectOption('#fuzzy-target', '2');
    // Type a consequent of the picked controller.
    const y = '#rules tbody tr[data-index="0"] input[data-field="y"]';
    await page.fill(y, '1.5');
    await page.press(y, 'Enter');
    const doc = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(doc.fuzzy, start.fuzzy, 'the top-level controller is untouched');
    const own = structuredClone(start.fuzzy);
    own.consequents[0] = 1.5;
    assert.deepEqual(doc.controllers, ['fuzzy', 'sign', { name: 'fz-b', kind: 'fuzzy', fuzzy: own }]);
    assert.match(await page.textContent('#fuzzy-target option:checked'), /fz-b \(its own sets\)/);
    // The robot runs it: the page's metrics are the CLI's `run` of the same
    // document, and fz-b's differ from fuzzy's.
    const file = await exportDoc(page, 'picked.json');
    const got = await runToEnd(page);
    assert.deepEqual(got, cliJson(['run', file]).robots);
    assert.notEqual(got[2].omega_total_variation, got[0].omega_total_variation);
    // Export FIS: the picked controller's file, as the CLI writes it for a
    // document whose top-level controller is that one.
    const alone = path.join(tmp(), 'alone.json');
    fs.writeFileSync(alone, JSON.stringify({ ...doc, fuzzy: own, controllers: ['fuzzy'] }));
    const fisWant = cli(['export', alone, '--format', 'fis']);
    assert.equal(await page.evaluate(() => window.playground.exportController('fis')), fisWant);
    assert.notEqual(fisWant, cli(['export', file, '--format', 'fis']), 'the top-level controller exports otherwise');
    // Importing a file goes into the picked controller too.
    const topFis = cli(['export', file, '--format', 'fis']);
    await page.evaluate((t) => window.playground.importController(t, 'top.fis'), topFis);
    const imported = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(imported.fuzzy, start.fuzzy);
    assert.deepEqual(imported.controllers[2].fuzzy, start.fuzzy);
    await page.evaluate(() => window.playground.undo());
    assert.deepEqual(await page.evaluate(() => window.playground.scenario().controllers[2].fuzzy), own);
    // Picking "fuzzy" edits the top-level controller again.
    await page.selectOption('#fuzzy-target', '0');
    await page.fill(y, '1.25');
    await page.press(y, 'Enter');
    const after = await page.evaluate(() => window.playground.scenario());
    assert.equal(after.fuzzy.consequents[0], 1.25);
    assert.deepEqual(after.controllers[2].fuzzy, own);
    // The pick follows a rename of the picked controller.
    await page.selectOption('#fuzzy-target', '2');
    await page.fill('#ctl-name-2', 'fz-c');
    await page.press('#ctl-name-2', 'Enter');
    assert.equal(await page.textContent('#fuzzy-target option:checked'), 'fz-c (its own sets)');
    assert.equal(await page.inputValue(y), '1.5');
    // Undo takes the rename and the two edits back, one each.
    await page.evaluate(() => { window.playground.undo(); window.playground.undo(); window.playground.undo(); });
    assert.deepEqual(await page.evaluate(() => window.playground.scenario().controllers), ['fuzzy', 'sign', { name: 'fz-b', kind: 'fuzzy' }]);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('tune --controller NAME: the CLI\'s report, and Apply writes the object\'s own fuzzy', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
    const start = await page.evaluate(() => window.playground.scenario());
    const wide = { ...start.fuzzy, sets: start.fuzzy.sets.map((s) => ({ ...s, width: s.width * 1.5 })) };
    await page.evaluate((d) => window.playground.setScenario(d), { ...start, version: 3, controllers: ['fuzzy', { name: 'wide', kind: 'fuzzy', fuzzy: wide }] });
    const file = await exportDoc(page, 'tune.json');
    const out = path.join(tmp(), 'tuned.json');
    const want = cliJson(['tune', file, '--controller', 'wide', '--seed', '3', '--episodes', '8', '--budget', '4', '--threads', '2', '--out', out]);
    assert.equal(want.controller, 'wide');
    const got = await page.evaluate(() => window.playground.tune({ controller: 'wide', seed: 3, episodes: 8, budget: 4, workers: 2 }));
    assert.deepEqual(got, want);
    assert.equal(await page.inputValue('#tune-controller'), 'wide');
    // Bad names: the CLI's rule, one line naming the field.
    const reject = (o) => page.evaluate((o) => window.playground.tune(o).then(() => null, (e) => e.message), o);
    assert.equal(await reject({ controller: 'nope', budget: 1 }), 'controller must name one of the scenario\'s controllers (fuzzy, wide), got "nope"');
    // Apply: into wide's own fuzzy; the top-level one is untouched.
    assert.equal(await page.evaluate(() => window.playground.tuneApply('best')), true);
    const doc = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(doc.fuzzy, start.fuzzy);
    // What Apply wrote is the CLI's --out (which also renames the scenario).
    const cliOut = JSON.parse(fs.readFileSync(out, 'utf8'));
    assert.deepEqual(doc.controllers, cliOut.controllers);
    assert.deepEqual(doc.fuzzy, cliOut.fuzzy);
    await ctx.close();
  });
});

describe('batch episodes and fields', () => {
  it('an episode opens as the scenario on screen, and runs as the CLI ran it in its batch', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    const start = await page.evaluate(() => window.playground.scenario());
    await page.evaluate((d) => window.playground.setScenario(d), { ...start, version: 3, controllers: ['fuzzy', 'sign', { name: 'sat-45', kind: 'saturation', boundary: Math.PI / 4 }] });
    const base = await page.evaluate(() => window.playground.scenario());
    const file = await exportDoc(page, 'base.json');
    const csv = path.join(tmp(), 'episodes.csv');
    cli(['batch', '--scenario', file, '--seed', '7', '--episodes', '40', '--per-episode', csv], { cwd: tmp() });
    const [head, ...lines] = fs.readFileSync(csv, 'utf8').trim().split('\n');
    const cols = head.split(',');
    const rows = lines.map((l) => Object.fromEntries(l.split(',').map((v, i) => [cols[i], v])));

    await page.fill('#batch-seed', '7');
    await page.fill('#batch-episodes', '40');
    await page.click('#batch-run');
    await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 60000 });
    // The episodes where a robot collided are listed, each a button; else open episode 5.
    const hit = await page.locator('#batch-collided button').first().getAttribute('data-episode').catch(() => null);
    const k = hit === null ? 5 : Number(hit);
    await page.fill('#batch-episode', String(k));
    await page.click('#batch-open');
    const opened = await page.evaluate(() => window.playground.scenario());
    assert.equal(opened.name, `batch seed 7 episode ${k}`);
    assert.deepEqual(opened.controllers, base.controllers);
    // Its run is the CLI's row for that episode, robot by robot.
    const got = await runToEnd(page);
    const mine = rows.filter((r) => Number(r.episode) === k);
    assert.equal(mine.length, 3, JSON.stringify(cols));
    for (const m of got) {
      const r = mine.find((x) => x.controller === m.controller);
      assert.ok(r, m.controller);
      assert.equal(Number(r.path_length), m.path_length, `${m.controller} path_length`);
      assert.equal(r.collided, m.collided ? '1' : '0', `${m.controller} collided`);
      assert.equal(Number(r.omega_total_variation), m.omega_total_variation, `${m.controller} ω TV`);
    }
    if (hit !== null) assert.ok(got.some((m) => m.collided), 'the listed episode is one with a collision');
    // One undo step brings the base back.
    await page.evaluate(() => window.playground.undo());
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), base);
    // A bad index: one line naming the field, nothing opened.
    await page.fill('#batch-episode', '40');
    await page.click('#batch-open');
    await page.locator('.field-note', { hasText: 'episode must be a whole number from 0 to 39, got 40' }).waitFor();
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), base);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a fields file: the CLI\'s summary, and a bad line refused as FILE:LINE', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    const file = await exportDoc(page, 'fields-base.json');
    const fields = [
      { obstacles: [{ x: 3, y: 0.3, radius: 0.6, heading: 0, speed: 0 }] },
      { obstacles: [{ x: 4, y: -0.2, radius: 0.8, heading: 1.2, speed: 0.3 }, { x: 6, y: 0.5, radius: 0.4, heading: 0, speed: 0 }] },
      { obstacles: [], goal: { x: 8, y: 1 } },
    ];
    const good = path.join(tmp(), 'mine.jsonl');
    fs.writeFileSync(good, fields.map((f) => JSON.stringify(f)).join('\n') + '\n');
    const want = cliJson(['batch', '--scenario', file, '--fields', 'mine.jsonl']).summary;
    await page.setInputFiles('#batch-fields-file', { name: 'mine.jsonl', mimeType: 'application/jsonl', buffer: fs.readFileSync(good) });
    await page.waitForFunction(() => window.playground.batchState().fields?.episodes === 3);
    assert.match(await page.textContent('#batch-fields-status'), /Fields: mine\.jsonl, 3 lines/);
    await page.click('#batch-run');
    await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 60000 });
    assert.deepEqual(await page.evaluate(() => window.playground.batchState().summary), want);
    // The file's lines are the episodes: a seed cannot be given too (the CLI refuses --seed with --fields).
    assert.equal(await page.evaluate(() => window.playground.batch({ seed: 3 }).then(() => null, (e) => e.message)),
      'a fields file cannot be combined with seed: the file\'s lines are the episodes (batchFields(null) goes back to random fields)');
    // Episode 2 opens as the third line laid onto the scenario.
    const ep = await page.evaluate(() => window.playground.batchEpisode(2));
    assert.deepEqual(ep.goal, { x: 8, y: 1 });
    assert.deepEqual(ep.obstacles, []);

    // A bad second line: the CLI's message, FILE:LINE, on the page too.
    const bad = path.join(tmp(), 'bad.jsonl');
    const badLines = [fields[0], { obstacles: [{ x: 3, y: 0, radius: -1, heading: 0, speed: 0 }] }];
    fs.writeFileSync(bad, badLines.map((f) => JSON.stringify(f)).join('\n') + '\n');
    const r = cliResult(['batch', '--scenario', file, '--fields', 'bad.jsonl'], { cwd: tmp() });
    assert.notEqual(r.status, 0);
    const cliMsg = r.stderr.trim().replace(/^error: /, '');
    assert.match(cliMsg, /^bad\.jsonl:2: obstacles\[0\]\.radius/);
    await page.setInputFiles('#batch-fields-file', { name: 'bad.jsonl', mimeType: 'application/jsonl', buffer: fs.readFileSync(bad) });
    await page.waitForFunction(() => /Refused/.test(document.querySelector('#batch-fields-status').textContent));
    assert.equal(await page.textContent('#batch-fields-status'), `Refused: ${cliMsg} (still using mine.jsonl)`);
    assert.equal(await page.evaluate(() => window.playground.batchState().fields.file), 'mine.jsonl');
    const msg = await page.evaluate(() => window.playground.batchFields('{"obstacles": []}\n\n{"obstacles": []}\n', 'gap.jsonl').then(() => null, (e) => e.message));
    assert.equal(msg, 'gap.jsonl:2: is empty (episode i is line i + 1, so every line up to the last must be a field)');
    // Back to random fields.
    await page.click('#batch-fields-clear');
    assert.equal(await page.evaluate(() => window.playground.batchState().fields), null);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
