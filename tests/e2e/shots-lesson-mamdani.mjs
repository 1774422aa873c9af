// Screenshots of the lesson's optional Mamdani step (docs/lesson.md), for
// the notes (not a test): the card, the scene and the highlighted heat map
// at 1280x800 and on a 390x844 phone, before and after the answer.
//   node tests/e2e/shots-lesson-mamdani.mjs OUTDIR [DIST]
import { shotsAtBothSizes } from './helpers.mjs';

const out = process.argv[2] ?? '.';
await shotsAtBothSizes(process.argv[3], async (page, name) => {
  await page.evaluate(() => window.playground.lessonOpen(4));
  // The host step, its task done (the ✓ badge beside the dots), offering the side step.
  await page.evaluate(() => window.playground._app.edit((d) => { d.fuzzy.sets[3].width += 0.1; }));
  await page.waitForFunction(() => window.playground.lesson().done);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/lesson-mamdani-${name}-host.png` });
  await page.click('#lesson .lesson-optional-go');
  await page.waitForFunction(() => window.playground.lesson().optional === true);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/lesson-mamdani-${name}.png` });
  await page.fill('#lesson .lesson-answer', '0.2');
  await page.click('#lesson .lesson-actions button:has-text("Check")');
  await page.waitForTimeout(200);
  await page.screenshot({ path: `${out}/lesson-mamdani-${name}-wrong.png` });
  await page.fill('#lesson .lesson-answer', '0.3');
  await page.press('#lesson .lesson-answer', 'Enter');
  await page.waitForFunction(() => window.playground.lesson().done);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/lesson-mamdani-${name}-done.png` });
  console.log(name, JSON.stringify((await page.evaluate(() => window.playground.lesson())).figures.map((f) => [f.source, f.text])));
});
