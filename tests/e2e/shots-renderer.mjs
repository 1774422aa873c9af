// Screenshots of what the renderer draws on the page, for the notes (not a
// test): the scene and the time plots at 1280x800 and on a 390x844 phone.
//   node tests/e2e/shots-renderer.mjs OUTDIR [DIST]
import { shotsAtBothSizes } from './helpers.mjs';

const out = process.argv[2] ?? '.';
await shotsAtBothSizes(process.argv[3], async (page, name) => {
  await page.evaluate(() => { const pg = window.playground; pg.setScenario(pg.wasm.preset('paper-dynamic')); pg.seek(60); pg.seek(21.5); });
  await page.locator('#scene').focus();
  await page.keyboard.press('1');
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/renderer-${name}.png` });
  await page.evaluate(() => { const pg = window.playground; pg.seek(200); });
  await page.keyboard.press('Escape');
  await page.waitForTimeout(300);
  await page.locator('#scene').screenshot({ path: `${out}/renderer-${name}-end.png` });
  await page.locator('.plots-panel').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${out}/renderer-${name}-plots.png` });
});
