// Cross-target determinism: the page's wasm build and the native CLI produce
// the same trace, character for character (the traces print f64s with Rust's
// shortest round-trip formatting, so equal text means equal bits).
// Needs the CLI built first: cargo build --release -p fuzzynav-cli

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, CLI, cli, useTempDir, MIXED_SETS } from './helpers.mjs';

let page;
const tmp = useTempDir('fuzzynav-e2e-');

useBrowser(async ({ browser, server }) => {
  ({ page } = await openPage(browser, server.url));
});

/** A small seeded generator (mulberry32), so the "random" edits are the same every run. */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Random-ish but valid edits of a preset, as a student might make them. */
function edited(doc, seed) {
  const r = rng(seed);
  const d = structuredClone(doc);
  d.name = `${d.name}-edit-${seed}`;
  for (const o of d.obstacles) {
    o.x += (r() - 0.5) * 0.8;
    o.y += (r() - 0.5) * 0.8;
    o.radius = Math.max(0.1, o.radius * (0.7 + 0.6 * r()));
  }
  d.obstacles.push({ x: (r() - 0.5) * 3, y: 3 + r() * 6, radius: 0.2 + r() * 0.4, heading: r() * 2 * Math.PI, speed: r() * 0.1 });
  d.fuzzy.sets.forEach((s) => { s.width *= 0.6 + 0.8 * r(); s.center += (r() - 0.5) * 0.1; });
  d.fuzzy.consequents = d.fuzzy.consequents.map((y) => y * (0.8 + 0.4 * r()));
  d.planner.mode = r() < 0.5 ? 'paper' : 'extent';
  d.planner.disc_radius = 0.3 + r();
  d.planner.safety_margin = r() * 0.2;
  d.saturation.boundary = 0.2 + r();
  d.dt = [0.05, 0.1, 0.2][Math.floor(r() * 3)];
  d.t_max = 120;
  return d;
}

describe('native CLI and wasm agree', () => {
  // This depends on the core calling the `libm` crate for atan2/sin/cos/exp on
  // every target: the platform libm (native) and musl's port (wasm) differ in
  // the last bit, which shows up at the first step of paper-static.
  it('traceCsv in the page equals `fuzzynav run --trace` for presets and edited scenarios', async (t) => {
    if (!fs.existsSync(CLI)) {
      t.skip(`${CLI} is missing: run \`cargo build --release -p fuzzynav-cli\` first`);
      return;
    }
    const names = await page.evaluate(() => window.playground.wasm.presets().map((p) => p.name));
    assert.ok(names.length >= 3);
    const docs = [];
    for (const name of names) docs.push(await page.evaluate((n) => window.playground.wasm.preset(n), name));
    const base = await page.evaluate(() => window.playground.wasm.preset('paper-static'));
    const dyn = await page.evaluate(() => window.playground.wasm.preset('paper-dynamic'));
    docs.push(edited(base, 1), edited(dyn, 2), edited(base, 3));
    // Every set shape and explicit weighted rules (spec §8): the rules path.
    docs.push({ ...structuredClone(base), name: 'mixed-shapes', fuzzy: {
      sets: structuredClone(MIXED_SETS),
      consequents: [-0.3, -0.1, 0, 0.1, 0.3, 0.2],
      rules: [{ if: 0, then: 0 }, { if: 1, then: 1, weight: 0.8 }, { if: 2, then: 2 }, { if: 3, then: 3, weight: 0.7 },
        { if: 3, then: 5, weight: 0.3 }, { if: 4, then: 4 }],
    } });
    for (const doc of docs) {
      // The edited document must be valid (the page's own validator says so).
      const valid = await page.evaluate((d) => window.playground.wasm.validate(d), doc);
      const file = path.join(tmp(), `${doc.name}.json`);
      const csv = path.join(tmp(), `${doc.name}.csv`);
      fs.writeFileSync(file, JSON.stringify(valid));
      cli(['run', file, '--trace', csv]);
      const native = fs.readFileSync(csv, 'utf8');
      const wasm = await page.evaluate((d) => window.playground.wasm.traceCsv(d), valid);
      assert.ok(native.split('\n').length > 10, `${doc.name}: native trace is too short`);
      if (wasm !== native) {
        const a = wasm.split('\n'), b = native.split('\n');
        const k = a.findIndex((line, i) => line !== b[i]);
        assert.fail(`${doc.name}: traces differ first at line ${k + 1}:\n  wasm:   ${a[k]}\n  native: ${b[k]}`);
      }
      // The metrics agree too (the CLI's JSON vs. runMetrics in the page).
      const out = JSON.parse(cli(['run', file]));
      const pageMetrics = await page.evaluate((d) => window.playground.wasm.runMetrics(d), valid);
      assert.deepEqual(pageMetrics, out.robots, `${doc.name}: metrics differ`);
    }
  });

  it('the live, frame-by-frame Sim gives the same metrics as a run to the end', async () => {
    const result = await page.evaluate(() => {
      const pgd = window.playground;
      pgd.setScenario(pgd.wasm.preset('paper-dynamic'));
      for (let i = 0; i < 400; i += 1) pgd.step(7); // uneven chunks, like frames
      return { live: pgd.metrics(), batch: pgd.wasm.runMetrics(pgd.scenario()) };
    });
    assert.deepEqual(result.live, result.batch);
  });
});
