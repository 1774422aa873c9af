// Screenshots of the fuzzy editor showing a general controller (the
// `mamdani` preset's), for the notes (not a test): at 1280x800 and on a
// 390x844 phone.
//   node tests/e2e/shots-general-editor.mjs OUTDIR [DIST]
import path from 'node:path';
import { startServer, launch, openPage } from './helpers.mjs';

const out = process.argv[2] ?? '.';
const server = await startServer(process.argv[3] ? path.resolve(process.argv[3]) : undefined);
const browser = await launch();
try {
  for (const [w, h, name] of [[1280, 800, 'desktop'], [390, 844, 'phone']]) {
    const { page, ctx, log } = await openPage(browser, server.url, { viewport: { width: w, height: h } });
    await page.evaluate(async () => { const pg = window.playground; await pg.useWholeModule(); await pg.setScenario(pg.wasm.preset('mamdani')); pg.step(120); });
    await page.selectOption('#fuzzy-target', '3');
    await page.selectOption('#gen-var', '1');
    await page.waitForTimeout(300);
    await page.locator('#general-editor').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${out}/general-${name}.png` });
    await page.locator('#gen-rule-table').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${out}/general-${name}-rules.png` });
    await page.locator('.fuzzy-panel').screenshot({ path: `${out}/general-${name}-panel.png` });
    if (log.errors.length || log.consoleErrors.length) console.error(name, log);
    await ctx.close();
  }
} finally {
  await browser.close();
  await server.close();
}
