// Screenshots of the fuzzy editor showing a general controller (the
// `mamdani` preset's), for the notes (not a test): at 1280x800 and on a
// 390x844 phone.
//   node tests/e2e/shots-general-editor.mjs OUTDIR [DIST]
import { shotsAtBothSizes } from './helpers.mjs';

const out = process.argv[2] ?? '.';
await shotsAtBothSizes(process.argv[3], async (page, name) => {
  await page.evaluate(async () => { const pg = window.playground; await pg.useWholeModule(); await pg.setScenario(pg.wasm.preset('mamdani')); pg.step(120); });
  await page.selectOption('#fuzzy-target', '3');
  await page.selectOption('#gen-var', '1');
  await page.waitForTimeout(300);
  await page.locator('#general-editor').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${out}/general-${name}.png` });
  await page.locator('#gen-rule-table').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${out}/general-${name}-rules.png` });
  await page.locator('.fuzzy-panel').screenshot({ path: `${out}/general-${name}-panel.png` });
});
