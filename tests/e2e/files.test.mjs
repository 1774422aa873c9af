// Controller files in the page (spec §10): Export FIS/FLL and
// playground.exportController give the CLI's bytes; Import (button, drop,
// playground.importController) gives the CLI's scenario, or the CLI's error
// message with nothing changed.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does both):
//   trunk build --release && cargo build --release -p fuzzynav-cli

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, useBrowser, openPage, cliResult, useTempDir } from './helpers.mjs';

const DATA = path.join(ROOT, 'crates', 'fuzzynav-formats', 'tests', 'data');

const dataFiles = () => [
  ...fs.readdirSync(DATA).filter((f) => /\.f(is|ll)$/.test(f)).map((f) => path.join(DATA, f)),
  ...fs.readdirSync(path.join(DATA, 'golden')).map((f) => path.join(DATA, 'golden', f)),
];

let page, log;
const tmp = useTempDir('fuzzynav-files-');

useBrowser(async ({ browser, server }) => {
  ({ page, log } = await openPage(browser, server.url, { viewport: { width: 1400, height: 900 } }));
});

async function setPreset(name) {
  const doc = JSON.parse(cliResult(['show', name]).stdout);
  await page.evaluate((d) => playground.setScenario(d), doc);
  return doc;
}

test('exportController gives the bytes of `fuzzynav export` for every preset and both formats', async () => {
  // The page's lean first frame lists the presets it can run; the CLI lists
  // those and, after them, the ones that need the general engine (spec §16).
  const presets = await page.evaluate(() => window.playground.wasm.presets().map((p) => p.name));
  const all = cliResult(['presets']).stdout.split('\n').filter(Boolean);
  assert.deepEqual(all.slice(0, presets.length), presets);
  for (const name of all.slice(presets.length)) {
    const doc = JSON.parse(cliResult(['show', name]).stdout);
    assert.ok(doc.controllers.some((c) => typeof c === 'object' && c.fll), `${name} needs the general engine`);
  }
  for (const name of presets) {
    await setPreset(name);
    for (const format of ['fis', 'fll']) {
      const want = cliResult(['export', name, '--format', format]).stdout;
      const got = await page.evaluate((f) => playground.exportController(f), format);
      assert.equal(got, want, `${name} as ${format}`);
    }
  }
  await assert.rejects(page.evaluate(() => playground.exportController('xml')), /format must be "fis" or "fll"/);
});

test('importController gives the scenario of `fuzzynav import`, or its error message and no change', async () => {
  let accepted = 0;
  for (const file of dataFiles()) {
    const name = path.basename(file);
    const before = await setPreset('paper-static');
    const text = fs.readFileSync(file, 'utf8');
    const r = cliResult(['import', file]);
    if (r.status === 0) {
      const warnings = await page.evaluate(({ text, name }) => playground.importController(text, name), { text, name });
      assert.deepEqual(await page.evaluate(() => playground.scenario()), JSON.parse(r.stdout), name);
      assert.deepEqual(warnings, r.stderr.split('\n').filter(Boolean).map((l) => l.replace(/^warning: /, '')), name);
      accepted += 1;
    } else {
      assert.equal(r.status, 1, name);
      const msg = await page.evaluate(async ({ text, name }) => {
        try { await playground.importController(text, name); return null; } catch (e) { return e.message; }
      }, { text, name });
      assert.equal(`error: ${msg}\n`, r.stderr, name);
      assert.deepEqual(await page.evaluate(() => playground.scenario()), before, `${name} changed nothing`);
    }
  }
  assert.ok(accepted >= 4, `${accepted} files imported`);
});

test('hostile files: the page throws the CLI message and changes nothing', async () => {
  const cases = {
    'empty.fis': '',
    'mamdani.fis': fs.readFileSync(path.join(DATA, 'fuzzylite-export.fis'), 'utf8').replace("Type='sugeno'", "Type='mamdani'"),
    'nan.fll': fs.readFileSync(path.join(DATA, 'fuzzylite6.fll'), 'utf8').replace('Gaussian -1.047', 'Gaussian nan'),
    'two-inputs.fll': fs.readFileSync(path.join(DATA, 'fuzzylite6.fll'), 'utf8').replace('OutputVariable: omega', 'InputVariable: e2\nOutputVariable: omega'),
    'linear.fis': fs.readFileSync(path.join(DATA, 'fuzzylite-export.fis'), 'utf8').replace("'constant',[0.000]", "'linear',[1 0]"),
    'noext': 'hello\n',
  };
  const before = await setPreset('paper-dynamic');
  for (const [name, text] of Object.entries(cases)) {
    const file = path.join(tmp(), name);
    fs.writeFileSync(file, text);
    const r = cliResult(['import', file]);
    assert.equal(r.status, 1, name);
    const msg = await page.evaluate(async ({ text, name }) => {
      try { await playground.importController(text, name); return null; } catch (e) { return e.message; }
    }, { text, name });
    // Not the paper's shape: the page imports any engine the general one
    // reads as a general controller (spec §16), as `import --as NAME`
    // does, and refuses with the validator's line when that refuses it
    // (tests/e2e/general.test.mjs); otherwise the reader's line stands.
    const into = path.join(tmp(), 'into.json');
    fs.writeFileSync(into, JSON.stringify(before));
    if (msg === null) {
      const now = await page.evaluate(() => playground.scenario());
      const added = now.controllers[now.controllers.length - 1];
      const general = cliResult(['import', file, '--as', added.name, '--into', into]);
      assert.equal(general.status, 0, `${name}: the CLI imports it --as ${added.name}: ${general.stderr}`);
      assert.deepEqual(now, JSON.parse(general.stdout), name);
      await setPreset('paper-dynamic');
      continue;
    }
    const general = cliResult(['import', file, '--as', 'general', '--into', into]);
    const bound = /^error: controllers\[\d+\]/.test(general.stderr);
    assert.equal(`error: ${msg}\n`, bound ? general.stderr : r.stderr, name);
    if (!bound) assert.match(msg, /^\d+: /, name);
  }
  assert.deepEqual(await page.evaluate(() => playground.scenario()), before);
});

test('the Import button and a dropped file import; the Export buttons download the CLI bytes', async () => {
  const file = path.join(DATA, 'matlab-style.fis');
  const want = JSON.parse(cliResult(['import', file]).stdout);
  await setPreset('paper-static');
  await page.setInputFiles('#file-import-controller', file);
  await page.waitForFunction((w) => JSON.stringify(playground.scenario().fuzzy) === w, JSON.stringify(want.fuzzy));

  // A file that is not UTF-8, through the button: the CLI's message, shown.
  const bad = path.join(tmp(), 'latin1.fis');
  fs.writeFileSync(bad, Buffer.from('[System]\nName=\'caf\xe9\'\n', 'latin1'));
  const badMsg = cliResult(['import', bad]).stderr.replace(/^error: /, '').trim();
  const keep = await page.evaluate(() => playground.scenario());
  await page.setInputFiles('#file-import-controller', bad);
  // Said under the panel's file buttons, where the user is, not in the notices at the top.
  await page.waitForFunction((m) => [...document.querySelectorAll('.field-note')].some((n) => n.textContent.endsWith(`: ${m}`)), badMsg);
  assert.deepEqual(await page.evaluate(() => playground.scenario()), keep);

  await setPreset('paper-static');
  const fll = fs.readFileSync(path.join(DATA, 'fuzzylite5.fll'), 'utf8');
  const wantDrop = JSON.parse(cliResult(['import', path.join(DATA, 'fuzzylite5.fll')]).stdout);
  await page.evaluate((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'fuzzylite5.fll', { type: 'text/plain' }));
    document.querySelector('#scene').dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    document.querySelector('#scene').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, fll);
  await page.waitForFunction((w) => JSON.stringify(playground.scenario().fuzzy) === w, JSON.stringify(wantDrop.fuzzy));

  for (const format of ['fis', 'fll']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#btn-export-${format}`)]);
    const saved = path.join(tmp(), `out.${format}`);
    await download.saveAs(saved);
    const doc = path.join(tmp(), 'doc.json');
    fs.writeFileSync(doc, JSON.stringify(await page.evaluate(() => playground.scenario())));
    assert.equal(fs.readFileSync(saved, 'utf8'), cliResult(['export', doc, '--format', format]).stdout, format);
    assert.equal(download.suggestedFilename(), `paper-static.${format}`);
  }
  assert.deepEqual(log.errors, []);
});
