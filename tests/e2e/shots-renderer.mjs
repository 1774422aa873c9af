// Screenshots of what the renderer draws on the page, for the notes (not a
// test): the scene and the time plots at 1280x800 and on a 390x844 phone.
//   node tests/e2e/shots-renderer.mjs OUTDIR [DIST]
import path from 'node:path';
import { startServer, launch, openPage } from './helpers.mjs';

const out = process.argv[2] ?? '.';
const server = await startServer(process.argv[3] ? path.resolve(process.argv[3]) : undefined);
const browser = await launch();
try {
  for (const [w, h, name] of [[1280, 800, 'desktop'], [390, 844, 'phone']]) {
    const { page, ctx } = await openPage(browser, server.url, { viewport: { width: w, height: h } });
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
    await ctx.close();
  }
} finally {
  await browser.close();
  await server.close();
}
