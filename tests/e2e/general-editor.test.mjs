// The fuzzy editor and rule viewer of a general fuzzy controller (spec §16):
// the variable menu, the term parameter fields and the
// rules with their firing, driven by real input (the menus, typing into the
// fields, Enter, ↑/↓, the toolbar's Undo) and compared with the CLI.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does both):
//   cargo build --release -p fuzzynav-cli && trunk build --release

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { CLI, useBrowser, openPage, cli, base64url, nextFrames, drag, twoSteps, retype } from './helpers.mjs';

const web = useBrowser();
let tmp;

before(() => {
  tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'fuzzynav-general-editor-'));
});

after(() => {
  if (tmp) fs.rmSync(tmp, { recursive: true, force: true });
});

/** Writes `text` to a file of the temporary folder and returns its path. */
function save(text, name) {
  const file = path.join(tmp, name);
  fs.writeFileSync(file, text);
  return file;
}

/** `fuzzynav eval FILE` of one CSV row: the outputs, as numbers. */
function cliEval(file, header, row) {
  const r = spawnSync(CLI, ['eval', file], { input: `${header}\n${row.join(',')}\n`, encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return r.stdout.trim().split('\n')[1].split(',').map(Number);
}

/** The lines of `b` that differ from those of `a`, as [a's, b's]. */
function changedLines(a, b) {
  const x = a.split('\n'), y = b.split('\n');
  assert.equal(x.length, y.length, 'the same number of lines');
  return x.flatMap((l, i) => (l === y[i] ? [] : [[l, y[i]]]));
}

/** Types `text` into the field labelled `label` as a user does: click,
 *  select what is there, type, Enter. */
async function typeInto(page, label, text) {
  const field = page.getByLabel(label, { exact: true });
  await retype(page, field, text, 'Enter');
  await nextFrames(page);
  return field;
}

const fll = (page) => page.evaluate(() => window.playground.scenario().controllers[3].fll);
const hooks = (page) => page.evaluate(() => window.playground.fuzzyEditor().general);

/** Opens the mamdani preset (by link) with its general controller picked in the editor. */
async function openMamdani() {
  const doc = JSON.parse(cli(['show', 'mamdani']));
  const opened = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}`, { viewport: { width: 1400, height: 900 } });
  const { page } = opened;
  assert.equal(await page.isVisible('#general-editor'), false, 'no general editor for the paper\'s controller');
  await page.selectOption('#fuzzy-target', '3');
  await page.waitForSelector('#general-editor', { state: 'visible', timeout: 10000 });
  assert.equal(await page.isVisible('#mf-canvas'), false, 'the paper-shaped set editor is hidden');
  return { ...opened, doc };
}

test('a term of ė and a Mamdani output term are edited by typing: only those numbers of the FLL change, the robot runs the edit as the CLI does, ω is `fuzzynav eval`\'s, Undo restores it', async () => {
  const { page, ctx, log, doc } = await openMamdani();
  const original = doc.controllers[3].fll;
  const options = await page.$$eval('#gen-var option', (os) => os.map((o) => o.textContent));
  assert.deepEqual(options, ['input e (5 terms)', 'input de (3 terms)', 'output omega (Mamdani, 5 terms) = ω']);

  // The second input, ė: its term N (ZShape -0.6 0), end → 0.125.
  await page.selectOption('#gen-var', '1');
  await nextFrames(page);
  let h = await hooks(page);
  assert.deepEqual(h.desc.inputs[1].terms.map((t) => `${t.name} ${t.class}`), ['N ZShape', 'Z Triangle', 'P SShape']);
  assert.equal(h.samples.mu.length, 3, 'every term of ė is plotted');
  assert.equal(await page.getByLabel('end of term N of de', { exact: true }).inputValue(), '0');
  await typeInto(page, 'end of term N of de', '0.125');
  assert.deepEqual(changedLines(original, await fll(page)), [['  term: N ZShape -0.6 0', '  term: N ZShape -0.6 0.125']]);

  // The Mamdani output ω: term PB's top b, typed with a decimal comma, and
  // its right foot c one step down with ↓.
  await page.selectOption('#gen-var', '2');
  await nextFrames(page);
  await typeInto(page, 'b of term PB of omega', '0,25');
  assert.equal(await page.getByLabel('b of term PB of omega', { exact: true }).inputValue(), '0.25');
  await page.getByLabel('c of term PB of omega', { exact: true }).focus();
  await page.keyboard.press('ArrowDown');
  await nextFrames(page);
  const edited = await fll(page);
  assert.deepEqual(changedLines(original, edited), [
    ['  term: N ZShape -0.6 0', '  term: N ZShape -0.6 0.125'],
    ['  term: PB Triangle 0.15 0.3 0.45', '  term: PB Triangle 0.15 0.25 0.44'],
  ]);
  assert.ok(edited.startsWith('# The `mamdani` preset\'s controller'), 'the file\'s comments stay');
  assert.deepEqual(await page.evaluate(() => window.playground.undoState()), { undo: 3, redo: 0 }, 'one undo step per edit');
  // The plot is the edited term's: PB is now the triangle 0.15 0.25 0.44.
  h = await hooks(page);
  const pb = h.samples.mu[4];
  h.samples.x.forEach((x, j) => {
    const want = x <= 0.15 || x >= 0.44 ? 0 : x <= 0.25 ? (x - 0.15) / 0.1 : (0.44 - x) / 0.19;
    assert.ok(Math.abs(pb[j] - want) < 1e-9, `PB at ${x}: ${pb[j]} vs ${want}`);
  });

  // The robots run the edited controller: the page's run is `fuzzynav run --trace` of the edited document.
  const docEdited = await page.evaluate(() => window.playground.scenario());
  const file = save(JSON.stringify(docEdited), 'edited.json');
  cli(['run', file, '--trace', `${file}.csv`]);
  const trace = await page.evaluate(() => { for (let i = 0; i < 60; i += 1) window.playground.step(13); return window.playground.runTraceCsv(); });
  assert.equal(trace, fs.readFileSync(`${file}.csv`, 'utf8'));

  // ω for the signals the robot read: at step k+1 it read e = e_k and
  // ė = (e_k − e_{k−1})/dt; the rule viewer's ω is `fuzzynav eval` of the
  // exported controller at them.
  await page.evaluate(() => window.playground.reset());
  const { ea, eb } = await twoSteps(page, 3);
  h = await hooks(page);
  assert.deepEqual(h.fired.inputs, [eb, (eb - ea) / doc.dt]);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export-fll')]);
  const out = path.join(tmp, 'edited.fll');
  await download.saveAs(out);
  assert.equal(fs.readFileSync(out, 'utf8'), edited, 'Export FLL writes the edited text');
  const [omega] = cliEval(out, 'e,de', h.fired.inputs);
  assert.equal(h.fired.outputs[0], omega);
  assert.ok(omega !== 0, 'a point where the controller turns');
  assert.match(await page.textContent('.gen-rules-at'), new RegExp(`omega = ${Number(omega.toFixed(4))}`.replace('.', '\\.')));

  // Undo (the toolbar's button) takes the three edits back, one by one.
  for (let i = 0; i < 3; i += 1) await page.click('#btn-undo');
  assert.equal(await fll(page), original);
  await nextFrames(page);
  assert.equal(await page.getByLabel('c of term PB of omega', { exact: true }).inputValue(), '0.45');
  assert.deepEqual(log.errors, []);
  assert.deepEqual(log.consoleErrors, []);
  await ctx.close();
});

test('a value that is not a number or that the engine refuses is answered in one line naming the field; the document is unchanged', async () => {
  const { page, ctx, log, doc } = await openMamdani();
  const original = doc.controllers[3].fll;
  await page.selectOption('#gen-var', '1');
  await nextFrames(page);
  const notes = () => page.$$eval('.field-note', (ns) => ns.filter((n) => !n.hidden).map((n) => n.textContent));
  const field = await typeInto(page, 'end of term N of de', 'abc');
  assert.deepEqual(await notes(), ['Refused: term N of de: end must be a number, got "abc"']);
  assert.equal(await field.getAttribute('aria-invalid'), 'true');
  assert.equal(await field.inputValue(), '0', 'the field shows the document\'s value again');
  assert.equal(await fll(page), original);

  await typeInto(page, 'end of term N of de', '-0.7');
  assert.deepEqual(await notes(), ['Refused: term N of de: end must be at least start = -0.6, so the term\'s points stay in order; got -0.7']);
  assert.equal(await fll(page), original);
  assert.deepEqual(await page.evaluate(() => window.playground.undoState()), { undo: 0, redo: 0 }, 'a refusal is no edit');

  // A value the field takes clears the note.
  await typeInto(page, 'end of term N of de', '0.5');
  assert.deepEqual(await notes(), []);
  assert.deepEqual(changedLines(original, await fll(page)), [['  term: N ZShape -0.6 0', '  term: N ZShape -0.6 0.5']]);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});

// A two-input controller whose rules use `and`, `or`, the hedges `not` and
// `very` and a weight; every term a triangle, so the test can compute each
// rule's degree itself.
const RULES_FLL = `Engine: connectives
InputVariable: e
  range: -1.5707963267948966 1.5707963267948966
  lock-range: true
  term: N Triangle -2 -1 1
  term: P Triangle -1 1 2
InputVariable: de
  range: -2 2
  lock-range: true
  term: N Triangle -4 -2 2
  term: P Triangle -2 2 4
OutputVariable: omega
  range: -0.3 0.3
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  term: R Triangle -0.3 -0.15 0
  term: L Triangle 0 0.15 0.3
RuleBlock: b
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if e is N and de is N then omega is R
  rule: if e is P or de is not N then omega is L with 0.5
  rule: if (e is very P and de is P) or e is N then omega is L
`;

test('the rule viewer shows each rule with its and/or, hedges and weight, and its firing degree at the robot\'s signals as the engine computes it', async () => {
  const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: 1400, height: 900 } });
  await page.setInputFiles('#file-import-controller', save(RULES_FLL, 'connectives.fll'));
  await page.waitForFunction(() => window.playground.scenario().controllers.length === 4, null, { timeout: 20000 });
  await page.waitForSelector('#general-editor', { state: 'visible', timeout: 10000 });
  await page.evaluate(() => window.playground.step(25));
  await nextFrames(page);
  const h = await hooks(page);
  assert.deepEqual(h.rows.map((r) => r.text), [
    'if e is N and de is N then omega is R',
    'if e is P or de is not N then omega is L with 0.5',
    'if (e is very P and de is P) or e is N then omega is L',
  ]);
  assert.deepEqual(h.rows.map((r) => r.connectives), [['and'], ['or'], ['and', 'or']]);
  assert.deepEqual(h.rows.map((r) => r.hedges), [[], ['not'], ['very']]);
  assert.deepEqual(h.rows.map((r) => r.weight), ['1', '0.5', '1']);
  // Each degree from the triangles by hand: and = min, or = max, not = 1 − μ,
  // very = μ², times the weight.
  const tri = (a, b, c) => (x) => (x <= a || x >= c ? 0 : x <= b ? (x - a) / (b - a) : (c - x) / (c - b));
  const [e, de] = h.fired.inputs;
  const eN = tri(-2, -1, 1)(e), eP = tri(-1, 1, 2)(e), dN = tri(-4, -2, 2)(de), dP = tri(-2, 2, 4)(de);
  const want = [Math.min(eN, dN), 0.5 * Math.max(eP, 1 - dN), Math.max(Math.min(eP * eP, dP), eN)];
  h.rows.forEach((r, k) => {
    assert.ok(Math.abs(r.degree - want[k]) < 1e-12, `rule ${k + 1}: ${r.degree} vs ${want[k]}`);
    assert.equal(r.shown, r.degree.toFixed(3));
  });
  assert.ok(want.every((d) => d > 0 && d < 1), `partial degrees: ${want}`);
  // The robot read what the trace says: e of the step before, and ė.
  const st = await page.evaluate(() => window.playground.state().robots[3]);
  assert.ok(Math.abs(e) > 0 && Number.isFinite(de), JSON.stringify(st));
  // ω is the engine's at those inputs.
  const [omega] = cliEval(save(RULES_FLL, 'again.fll'), 'e,de', h.fired.inputs);
  assert.equal(h.fired.outputs[0], omega);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});

test('on the plot, a handle drags that point of a term and ←/→ move the selected term: each changes only that term\'s line, one undo step each', async () => {
  const { page, ctx, log, doc } = await openMamdani();
  const original = doc.controllers[3].fll;
  await page.selectOption('#gen-var', '1');
  await page.locator('#gen-canvas').scrollIntoViewIfNeeded();
  await nextFrames(page);
  let h = await hooks(page);
  // de's Z is Triangle -0.4 0 0.4: its three vertices are handles.
  const z = h.handles.filter((hd) => hd.term === 1);
  assert.deepEqual(z.map((hd) => [hd.param, hd.x, Number(hd.mu.toFixed(9))]), [[0, -0.4, 0], [1, 0, 1], [2, 0.4, 0]]);
  // Drag its top to where 0.3 is on the axis (the vertices' pixels are linear in x).
  const [a, , c] = z.map((hd) => hd.client);
  const top = z[1].client;
  await drag(page, top, { x: a.x + ((0.3 + 0.4) / 0.8) * (c.x - a.x), y: top.y });
  await nextFrames(page);
  assert.deepEqual(changedLines(original, await fll(page)), [['  term: Z Triangle -0.4 0 0.4', '  term: Z Triangle -0.4 0.3 0.4']]);
  assert.deepEqual(await page.evaluate(() => window.playground.undoState()), { undo: 1, redo: 0 }, 'a drag is one undo step');
  h = await hooks(page);
  assert.equal(h.selected, 1, 'the dragged term is selected');
  // → moves every point of the selected term by a hundredth of the range.
  await page.keyboard.press('ArrowRight');
  await nextFrames(page);
  assert.deepEqual(changedLines(original, await fll(page)), [['  term: Z Triangle -0.4 0 0.4', '  term: Z Triangle -0.39 0.31 0.41']]);
  assert.equal(await page.getByLabel('a of term Z of de', { exact: true }).inputValue(), '-0.39');
  // Points closer together than the move: ⇧→ moves the last point first,
  // so every point can move and the term stays in order.
  const b = page.getByLabel('b of term Z of de', { exact: true });
  await b.fill('0.38');
  await b.press('Enter');
  await page.locator('#gen-canvas').focus();
  await page.keyboard.press('Shift+ArrowRight');
  await nextFrames(page);
  assert.deepEqual(changedLines(original, await fll(page)), [['  term: Z Triangle -0.4 0 0.4', '  term: Z Triangle -0.29 0.48 0.51']]);
  for (let k = 0; k < 4; k += 1) await page.click('#btn-undo');
  assert.equal(await fll(page), original);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});
