// Collects every figure of `scripts/bench.sh` and writes the report.
//
//   node crates/fuzzynav-bench/web/driver.mjs --root REPO --pkg DIR --dist DIR --out FILE
//
// - native: reads criterion's point estimates (target/criterion/<id>/new/
//   estimates.json, the median) and the hand-timed batch figures that
//   benches/batch.rs wrote (target/bench/native_batch.json);
// - wasm: serves the wasm-bindgen output (--pkg) on 127.0.0.1, loads it in
//   headless Chromium through playwright-core, and calls the exports, each of
//   which runs and times its loop inside wasm (src/wasm.rs);
// - size: gzips (level 9) every file of the Trunk build (--dist) separately;
// - page: loads that build at 1280x800 with a 100-obstacle, three-controller
//   scene in the URL hash and times it from outside: a wrapper installed with
//   addInitScript times every requestAnimationFrame callback.
//
// Prints one `name: value unit` line per figure (or `name: missing (why)`) and
// writes {"name": {"value": v, "unit": "u"}} to --out, a missing figure having
// value null and a "missing" reason; context (thread count, scene details,
// load average, methods) goes to context.json beside it. Figures only: nothing
// here compares a figure with a target.

import { createServer } from 'node:http';
import { readFile, readdir, stat, writeFile, mkdir } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { join, extname, resolve, dirname, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { loadavg } from 'node:os';
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []),
);
const ROOT = resolve(args.root ?? '.');
const PKG = resolve(ROOT, args.pkg ?? 'target/bench/pkg');
const DIST = resolve(ROOT, args.dist ?? 'target/bench/dist');
const OUT = resolve(ROOT, args.out ?? 'target/bench/report.json');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync',
];
/** Fresh page loads averaged (median) for first_frame_ms. */
const FIRST_FRAME_LOADS = 5;
/** Wall time of playing recorded for the frame figures, ms. */
const PLAY_MS = 6000;
/** Simulated seconds stepped before recording, so the plots hold this much history. */
const HISTORY_S = 120;

const figures = new Map();
const context = { load_average_at_start: loadavg(), git: gitState() };

/** The commit measured, and which measured sources differ from it (the work
 * tree is shared, so a run may include someone's uncommitted edits). */
function gitState() {
  const git = (...a) => execFileSync('git', ['-C', ROOT, ...a], { encoding: 'utf8' }).trim();
  try {
    const dirty = git('status', '--porcelain', '--', 'crates', 'web', 'Cargo.toml', 'Cargo.lock', 'Trunk.toml');
    return { head: git('rev-parse', 'HEAD'), uncommitted: dirty ? dirty.split('\n') : [] };
  } catch (e) {
    return { error: errorText(e) };
  }
}

/** Records a figure; `value` null means missing, with `why`. */
function figure(name, value, unit, why) {
  const ok = typeof value === 'number' && Number.isFinite(value);
  figures.set(name, ok ? { value: round(value), unit } : { value: null, unit, missing: why ?? 'not measured' });
}

/** Four significant digits: more would be noise on any of these figures. */
function round(v) {
  if (v === 0) return 0;
  const digits = Math.max(0, 3 - Math.floor(Math.log10(Math.abs(v))));
  return Number(v.toFixed(Math.min(digits, 12)));
}

const errorText = (e) => String(e?.message ?? e).split('\n')[0];

// ---- native ----------------------------------------------------------------

const CRITERION = [
  ['fuzzy_eval_ns', 'fuzzy_eval', 1, 'ns'],
  ['plan_ns_5', 'plan_5', 1, 'ns'],
  ['plan_ns_50', 'plan_50', 1, 'ns'],
  ['plan_ns_500', 'plan_500', 1, 'ns'],
  ['world_step_ns', 'world_step', 1, 'ns'],
  ['paper_static_run_ms', 'paper_static_run', 1e-6, 'ms'],
];

async function native() {
  for (const [name, id, scale, unit] of CRITERION) {
    const file = join(ROOT, 'target', 'criterion', id, 'new', 'estimates.json');
    try {
      const est = JSON.parse(await readFile(file, 'utf8'));
      figure(name, est.median.point_estimate * scale, unit);
    } catch (e) {
      figure(name, null, unit, `no criterion estimate at ${relative(ROOT, file)}: ${errorText(e)}`);
    }
  }
  const file = join(ROOT, 'target', 'bench', 'native_batch.json');
  try {
    const doc = JSON.parse(await readFile(file, 'utf8'));
    for (const [name, f] of Object.entries(doc.figures)) figure(name, f.value, f.unit);
    context.native = doc.context;
    const one = doc.context.batch_seconds_one_thread;
    figure('batch_episodes_per_s_1thread', doc.context.batch_episodes / one, 'episodes/s');
  } catch (e) {
    for (const [n, u] of [['batch_episodes_per_s', 'episodes/s'], ['batch_speedup', 'x'], ['batch_episodes_per_s_1thread', 'episodes/s']]) {
      figure(n, null, u, `no batch figures at ${relative(ROOT, file)}: ${errorText(e)}`);
    }
  }
}

// ---- sizes -----------------------------------------------------------------

async function filesUnder(dir) {
  const out = [];
  for (const entry of await readdir(dir, { withFileTypes: true })) {
    const p = join(dir, entry.name);
    if (entry.isDirectory()) out.push(...(await filesUnder(p)));
    else if (entry.isFile()) out.push(p);
  }
  return out.sort();
}

async function sizes() {
  if (!existsSync(join(DIST, 'index.html'))) {
    const why = `no Trunk build at ${relative(ROOT, DIST)} (trunk build failed or was skipped)`;
    figure('dist_gzip_bytes', null, 'bytes', why);
    figure('wasm_gzip_bytes', null, 'bytes', why);
    return false;
  }
  let total = 0;
  let wasm = 0;
  const files = {};
  for (const f of await filesUnder(DIST)) {
    const raw = await readFile(f);
    const gz = gzipSync(raw, { level: 9 }).length;
    files[relative(DIST, f)] = { bytes: raw.length, gzip_bytes: gz };
    total += gz;
    if (f.endsWith('.wasm')) wasm += gz;
  }
  figure('dist_gzip_bytes', total, 'bytes');
  figure('wasm_gzip_bytes', wasm || null, 'bytes', 'no .wasm file in the Trunk build');
  context.dist_files = files;
  return true;
}

// ---- a static server ---------------------------------------------------------

const MIME = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.wasm': 'application/wasm', '.json': 'application/json', '.svg': 'image/svg+xml',
  '.png': 'image/png', '.ico': 'image/x-icon', '.txt': 'text/plain; charset=utf-8', '.map': 'application/json',
};

// A blank page for the wasm figures: nothing runs on it but the benchmarks.
const BENCH_HTML = '<!doctype html><meta charset="utf-8"><title>fuzzynav wasm bench</title><body>bench</body>';

function serve() {
  const mounts = [['/bench/pkg/', PKG], ['/page/', DIST]];
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    const send = (code, body, type = 'text/plain; charset=utf-8') => {
      res.writeHead(code, { 'content-type': type, 'cache-control': 'no-store' });
      res.end(body);
    };
    if (path === '/bench/' || path === '/bench/index.html') return send(200, BENCH_HTML, MIME['.html']);
    for (const [prefix, dir] of mounts) {
      if (!path.startsWith(prefix)) continue;
      let file = resolve(dir, '.' + path.slice(prefix.length - 1));
      if (!file.startsWith(dir)) return send(403, 'forbidden');
      try {
        if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
        return send(200, await readFile(file), MIME[extname(file)] ?? 'application/octet-stream');
      } catch {
        return send(404, 'not found');
      }
    }
    return send(404, 'not found');
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(server)));
}

// ---- wasm ------------------------------------------------------------------

// Per-operation figures are taken in ROUNDS rounds over all of them, each call
// timing SAMPLES batches of >= 50 ms (src/wasm.rs); the figure is the median
// of its calls' medians, so a disturbance of a second or two (another process
// on the shared machine) spoils one round of some figures, not a whole figure.
const ROUNDS = 3;
const SAMPLES = 7;
const WASM_OPS = [
  ['wasm_fuzzy_eval_ns', 'ns', (m, k) => m.fuzzy_eval_ns(k)],
  ['wasm_plan_ns_5', 'ns', (m, k) => m.plan_ns(5, k)],
  ['wasm_plan_ns_50', 'ns', (m, k) => m.plan_ns(50, k)],
  ['wasm_plan_ns_500', 'ns', (m, k) => m.plan_ns(500, k)],
  ['wasm_world_step_ns', 'ns', (m, k) => m.world_step_ns(k)],
  ['wasm_paper_static_run_ms', 'ms', (m, k) => m.paper_static_run_ms(k)],
];
// Batch throughput: one call, the median of 3 batches of 1,000 episodes.
const WASM_BATCH = ['wasm_batch_episodes_per_s', 'episodes/s', (m) => m.batch_episodes_per_s(3)];
const WASM = [...WASM_OPS, WASM_BATCH];

/** The page scene from the bench module, without timing anything. */
async function pageScenarioOnly(browser, base) {
  const ctx = await browser.newContext();
  const page = await ctx.newPage();
  await page.goto(`${base}/bench/`);
  const json = await page.evaluate(async () => {
    const m = await import('/bench/pkg/fuzzynav_bench.js');
    await m.default();
    return m.page_scenario_json();
  });
  await ctx.close();
  return json;
}

async function wasmFigures(browser, base) {
  const ctx = await browser.newContext();
  const page = await ctx.newPage();
  await page.goto(`${base}/bench/`);
  await page.evaluate(async () => {
    const m = await import('/bench/pkg/fuzzynav_bench.js');
    await m.default();
    window.fb = m;
  });
  context.wasm = {
    where: 'main thread of a blank page, one thread (batch: the core\'s serial run_batch)',
    method: `${ROUNDS} rounds over the per-operation figures, each call the median of ${SAMPLES} batches of >= 50 ms; figure = median of the rounds`,
    user_agent: await page.evaluate(() => navigator.userAgent),
    plan_sensed_share: {},
  };
  for (const n of [5, 50, 500]) {
    context.wasm.plan_sensed_share[n] = await page.evaluate((k) => window.fb.plan_sensed_share(k), n);
  }
  // The function's source runs in the page, where `window.fb` is the module.
  const call = (fn, arg) => page.evaluate(`(${fn.toString()})(window.fb, ${JSON.stringify(arg)})`);
  const rounds = Object.fromEntries(WASM_OPS.map(([name]) => [name, []]));
  const failed = {};
  for (let r = 0; r < ROUNDS; r += 1) {
    for (const [name, , fn] of WASM_OPS) {
      if (failed[name]) continue;
      try {
        rounds[name].push(await call(fn, SAMPLES));
      } catch (e) {
        failed[name] = `wasm call failed: ${errorText(e)}`;
      }
    }
  }
  for (const [name, unit] of WASM_OPS) {
    figure(name, failed[name] ? null : median(rounds[name]), unit, failed[name]);
  }
  context.wasm.rounds = Object.fromEntries(Object.entries(rounds).map(([k, v]) => [k, v.map(round)]));
  try {
    figure(WASM_BATCH[0], await call(WASM_BATCH[2], null), WASM_BATCH[1]);
  } catch (e) {
    figure(WASM_BATCH[0], null, WASM_BATCH[1], `wasm call failed: ${errorText(e)}`);
  }
  const json = await page.evaluate(() => window.fb.page_scenario_json());
  await ctx.close();
  return json;
}

// ---- page ------------------------------------------------------------------

// Installed before any page script: every requestAnimationFrame callback is
// timed with performance.now(); callbacks of one frame share its timestamp,
// so their durations add up to the frame's script time. The first callback
// that ends after the app has started (body[data-ready], set by main.js right
// after App.start() requested its first frame) is the first drawn frame; its
// end, on the navigation's clock, is first_frame_ms.
function rafProbe() {
  const orig = window.requestAnimationFrame.bind(window);
  const probe = { frames: [], first: null, recording: false, wasm: null, ready: null };
  window.__fbProbe = probe;
  // Milestones on the way to the first frame, for the breakdown in context.json.
  for (const name of ['instantiate', 'instantiateStreaming']) {
    const f = WebAssembly[name];
    WebAssembly[name] = function (...a) {
      return f.apply(this, a).then((r) => { probe.wasm ??= performance.now(); return r; });
    };
  }
  new MutationObserver(() => {
    if (probe.ready === null && document.body?.dataset.ready === 'true') probe.ready = performance.now();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  let currentTs = null;
  let current = 0;
  window.requestAnimationFrame = (cb) => orig((ts) => {
    const t0 = performance.now();
    try {
      return cb(ts);
    } finally {
      const t1 = performance.now();
      if (probe.first === null && document.body && document.body.dataset.ready === 'true') probe.first = t1;
      if (probe.recording) {
        if (ts !== currentTs) {
          if (currentTs !== null) probe.frames.push(current);
          currentTs = ts;
          current = 0;
        }
        current += t1 - t0;
      }
    }
  });
  probe.stop = () => {
    probe.recording = false;
    if (currentTs !== null) probe.frames.push(current);
    currentTs = null;
    current = 0;
  };
}

function base64url(text) {
  return Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const quantile = (v, q) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))]; };

async function openPage(browser, url) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(errorText(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.addInitScript(rafProbe);
  await page.goto(url);
  const ok = await page.waitForFunction(() => window.playground?.ready, null, { timeout: 30000 })
    .then(() => page.evaluate(async () => { await window.playground.ready; return true; }))
    .catch((e) => `the page did not become ready: ${errorText(e)}; ${errors.join('; ')}`);
  if (ok !== true) throw new Error(ok);
  return { ctx, page, errors };
}

async function pageFigures(browser, base, scenarioJson) {
  const url = `${base}/page/index.html#s=${base64url(scenarioJson)}`;
  const expected = JSON.parse(scenarioJson);
  context.page = {
    viewport: '1280x800',
    scene: `${expected.obstacles.length} obstacles, controllers ${expected.controllers.join('/')}, goal (${expected.goal.x}, ${expected.goal.y}), given in the URL hash`,
    first_frame: `end of the first requestAnimationFrame callback after main.js set body[data-ready], on the navigation clock (performance.now()); median of ${FIRST_FRAME_LOADS} loads, each in a fresh browser context (cold cache)`,
    frames: `sum of the requestAnimationFrame callbacks' durations per frame while playing for ${PLAY_MS / 1000} s of wall time at the page's default speed, after playground.step() to t = ${HISTORY_S} s`,
  };

  // first_frame_ms: cold loads.
  const firsts = [];
  const milestones = [];
  for (let i = 0; i < FIRST_FRAME_LOADS; i += 1) {
    const { ctx, page } = await openPage(browser, url);
    await page.waitForFunction(() => window.__fbProbe.first !== null, null, { timeout: 10000 });
    const m = await page.evaluate(() => {
      const p = window.__fbProbe;
      const nav = performance.getEntriesByType('navigation')[0];
      return { first: p.first, wasm: p.wasm, ready: p.ready, dcl: nav?.domContentLoadedEventEnd ?? null };
    });
    firsts.push(m.first);
    milestones.push(m);
    if (i === 0) {
      const doc = await page.evaluate(() => window.playground.scenario());
      if (doc.obstacles.length !== expected.obstacles.length || doc.controllers.length !== expected.controllers.length) {
        throw new Error(`the page did not load the scene from the hash (it has ${doc.obstacles.length} obstacles, ${doc.controllers.length} controllers)`);
      }
    }
    await ctx.close();
  }
  figure('first_frame_ms', median(firsts), 'ms');
  context.page.first_frame_samples_ms = firsts.map(round);
  // Medians of the milestones: DOMContentLoaded, wasm instantiated, App
  // started (body[data-ready]), first frame drawn.
  context.page.first_frame_breakdown_ms = Object.fromEntries(
    ['dcl', 'wasm', 'ready', 'first'].map((k) => {
      const v = milestones.map((m) => m[k]).filter((x) => typeof x === 'number');
      return [k, v.length ? round(median(v)) : null];
    }),
  );

  // frame_ms_*: 120 s of history, then play.
  const { ctx, page, errors } = await openPage(browser, url);
  const setup = await page.evaluate(async (historyS) => {
    const pg = window.playground;
    const dt = pg.scenario().dt;
    pg.step(Math.round(historyS / dt));
    const t = pg.time();
    const running = pg.metrics().filter((m) => !m.reached).length;
    const speed = document.getElementById('speed-select')?.value ?? null;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    window.__fbProbe.recording = true;
    pg.play();
    return { t, running, speed };
  }, HISTORY_S);
  await page.waitForTimeout(PLAY_MS);
  const result = await page.evaluate(() => {
    window.playground.pause();
    window.__fbProbe.stop();
    return { frames: window.__fbProbe.frames, t: window.playground.time() };
  });
  await ctx.close();
  if (result.frames.length < 10) throw new Error(`only ${result.frames.length} frames recorded; ${errors.join('; ')}`);
  figure('frame_ms_median', median(result.frames), 'ms');
  figure('frame_ms_p95', quantile(result.frames, 0.95), 'ms');
  Object.assign(context.page, {
    history_t_s: setup.t,
    robots_running_at_history_end: setup.running,
    speed: setup.speed,
    frames_recorded: result.frames.length,
    frames_per_s: round(result.frames.length / (PLAY_MS / 1000)),
    frame_ms_max: round(Math.max(...result.frames)),
    sim_t_after_play_s: result.t,
    page_errors: errors,
  });
}

// ---- seek (issue 10) ----------------------------------------------------------

/** Seeks timed for seek_ms_p95, at times drawn uniformly over the run. */
const SEEKS = 200;
/** Length of the run seeked in, simulated seconds. */
const SEEK_RUN_S = 300;

// seek_ms_p95: the page's playground.seek(t) from a click to everything
// drawn for that step (wasm rebuilds the world from the recording's nearest
// checkpoint; the scene, plots, rule viewer and tables redraw synchronously),
// at SEEKS times drawn from a fixed seed over a 300 s run of the page scene.
async function seekFigures(browser, base, scenarioJson) {
  const doc = JSON.parse(scenarioJson);
  // Its goal out of reach, so that the run lasts the whole t_max.
  doc.t_max = SEEK_RUN_S;
  doc.goal = { x: doc.goal.x, y: doc.goal.y + 1000 };
  const url = `${base}/page/index.html#s=${base64url(JSON.stringify(doc))}`;
  const { ctx, page, errors } = await openPage(browser, url);
  try {
    const r = await page.evaluate(async ({ runS, seeks }) => {
      const pg = window.playground;
      pg.pause();
      const end = pg.seek(runS);
      let seed = 0x9e3779b9;
      const rand = () => { seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0; return seed / 2 ** 32; };
      const times = [];
      for (let i = 0; i < seeks; i += 1) {
        const t = rand() * end;
        const t0 = performance.now();
        pg.seek(t);
        times.push(performance.now() - t0);
        // Let the browser paint between seeks, as between two drag events.
        await new Promise((ok) => requestAnimationFrame(() => ok()));
      }
      return { end, times };
    }, { runS: SEEK_RUN_S, seeks: SEEKS });
    if (Math.abs(r.end - SEEK_RUN_S) > 1e-6) throw new Error(`the run ended at ${r.end} s, not ${SEEK_RUN_S} s`);
    figure('seek_ms_p95', quantile(r.times, 0.95), 'ms');
    context.seek = {
      method: `playground.seek(t) timed with performance.now() in the page (wasm rebuild from the nearest checkpoint + synchronous redraw of scene, plots, rule viewer, tables) at ${SEEKS} times drawn uniformly (fixed seed) over a ${SEEK_RUN_S} s run of the page scene (${doc.obstacles.length} obstacles, controllers ${doc.controllers.join('/')}, goal moved out of reach), 1280x800`,
      seek_ms_median: round(median(r.times)),
      seek_ms_max: round(Math.max(...r.times)),
      page_errors: errors,
    };
  } finally {
    await ctx.close();
  }
}

// ---- main ------------------------------------------------------------------

const WASM_NAMES = WASM.map(([n, u]) => [n, u]);
const PAGE_NAMES = [['first_frame_ms', 'ms'], ['frame_ms_median', 'ms'], ['frame_ms_p95', 'ms'], ['seek_ms_p95', 'ms']];
// `--only seek` measures seek_ms_p95 alone (needs --pkg and --dist).
const ONLY = args.only ?? null;

async function browserFigures(haveDist) {
  let chromium;
  try {
    const require = createRequire(import.meta.url);
    ({ chromium } = require('playwright-core'));
  } catch (e) {
    const why = `playwright-core is not installed: ${errorText(e)}`;
    for (const [n, u] of [...WASM_NAMES, ...PAGE_NAMES]) figure(n, null, u, why);
    return;
  }
  const server = await serve();
  const base = `http://127.0.0.1:${server.address().port}`;
  let browser;
  try {
    browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
    let scenarioJson = null;
    if (existsSync(join(PKG, 'fuzzynav_bench.js'))) {
      try {
        scenarioJson = ONLY === 'seek' ? await pageScenarioOnly(browser, base) : await wasmFigures(browser, base);
      } catch (e) {
        for (const [n, u] of WASM_NAMES) if (!figures.has(n)) figure(n, null, u, `wasm benchmarks failed: ${errorText(e)}`);
      }
    } else {
      for (const [n, u] of WASM_NAMES) figure(n, null, u, `no wasm-bindgen output at ${relative(ROOT, PKG)}`);
    }
    if (!haveDist) {
      for (const [n, u] of PAGE_NAMES) figure(n, null, u, 'no Trunk build of the page');
    } else if (scenarioJson === null) {
      for (const [n, u] of PAGE_NAMES) figure(n, null, u, 'the page scene comes from the bench wasm module, which did not load');
    } else {
      try {
        if (ONLY !== 'seek') await pageFigures(browser, base, scenarioJson);
      } catch (e) {
        for (const [n, u] of PAGE_NAMES) if (!figures.has(n) && n !== 'seek_ms_p95') figure(n, null, u, `page measurement failed: ${errorText(e)}`);
      }
      try {
        await seekFigures(browser, base, scenarioJson);
      } catch (e) {
        figure('seek_ms_p95', null, 'ms', `seek measurement failed: ${errorText(e)}`);
      }
    }
  } catch (e) {
    for (const [n, u] of [...WASM_NAMES, ...PAGE_NAMES]) if (!figures.has(n)) figure(n, null, u, `headless Chromium failed: ${errorText(e)}`);
  } finally {
    await browser?.close();
    server.close();
  }
}

function ratios() {
  const pairs = [
    ...CRITERION.map(([n]) => [`ratio_${n}`, `wasm_${n}`, n]),
    ['ratio_batch_episodes_per_s', 'wasm_batch_episodes_per_s', 'batch_episodes_per_s'],
    ['ratio_batch_episodes_per_s_1thread', 'wasm_batch_episodes_per_s', 'batch_episodes_per_s_1thread'],
  ];
  for (const [name, w, n] of pairs) {
    const a = figures.get(w)?.value;
    const b = figures.get(n)?.value;
    if (a != null && b != null && b !== 0) figure(name, a / b, 'x');
    else figure(name, null, 'x', `needs ${w} and ${n}`);
  }
}

// Growth of the planner's cost from 50 to 500 obstacles: the exponent k in
// cost ∝ n^k (n log n would give 1 + log10(log 500 / log 50) ≈ 1.20).
function growth() {
  for (const prefix of ['', 'wasm_']) {
    const a = figures.get(`${prefix}plan_ns_50`)?.value;
    const b = figures.get(`${prefix}plan_ns_500`)?.value;
    const name = `${prefix}plan_growth_exponent`;
    if (a && b) figure(name, Math.log10(b / a), 'x');
    else figure(name, null, 'x', `needs ${prefix}plan_ns_50 and ${prefix}plan_ns_500`);
  }
}

if (ONLY !== 'seek') await native();
const haveDist = ONLY === 'seek' ? existsSync(join(DIST, 'index.html')) : await sizes();
await browserFigures(haveDist);
if (ONLY !== 'seek') {
  ratios();
  growth();
}

const ORDER = [
  'fuzzy_eval_ns', 'plan_ns_5', 'plan_ns_50', 'plan_ns_500', 'world_step_ns', 'paper_static_run_ms',
  'plan_growth_exponent', 'batch_episodes_per_s', 'batch_episodes_per_s_1thread', 'batch_speedup',
  ...WASM_NAMES.map(([n]) => n), 'wasm_plan_growth_exponent',
  ...[...CRITERION.map(([n]) => n), 'batch_episodes_per_s', 'batch_episodes_per_s_1thread'].map((n) => `ratio_${n}`),
  'dist_gzip_bytes', 'wasm_gzip_bytes',
  ...PAGE_NAMES.map(([n]) => n),
];
const names = [...ORDER.filter((n) => figures.has(n)), ...[...figures.keys()].filter((n) => !ORDER.includes(n))];
const report = {};
for (const n of names) {
  const f = figures.get(n);
  report[n] = f;
  console.log(f.value === null ? `${n}: missing (${f.missing})` : `${n}: ${f.value} ${f.unit}`);
}
await mkdir(dirname(OUT), { recursive: true });
await writeFile(OUT, JSON.stringify(report, null, 2) + '\n');
await writeFile(join(dirname(OUT), 'context.json'), JSON.stringify(context, null, 2) + '\n');
