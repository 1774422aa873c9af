// Screenshots of the timeline for the notes (not a test):
//   node tests/e2e/shots-replay.mjs OUTDIR
import { shotsAtBothSizes } from './helpers.mjs';

const out = process.argv[2] ?? '.';
await shotsAtBothSizes(undefined, async (page, name) => {
  await page.evaluate(() => { const pg = window.playground; pg.setScenario(pg.wasm.preset('paper-dynamic')); pg.seek(40); pg.seek(18.5); });
  await page.locator('#scene').focus();
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/replay-${name}.png` });
  await page.locator('.timeline').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${out}/replay-${name}-timeline.png` });
  await page.locator('.plots-panel').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${out}/replay-${name}-plots.png` });
});
