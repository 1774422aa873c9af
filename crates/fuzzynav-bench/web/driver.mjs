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
import { execFileSync, spawn } from 'node:child_process';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []),
);
const ROOT = resolve(args.root ?? '.');
const PKG = resolve(ROOT, args.pkg ?? 'target/bench/pkg');
const DIST = resolve(ROOT, args.dist ?? 'target/bench/dist');
const OUT = resolve(ROOT, args.out ?? 'target/bench/report.json');
// The native round server (src/bin/rounds.rs), for the paired ratios.
const ROUNDS_EXE = resolve(ROOT, args.rounds ?? 'target/release/rounds');
// `--only ratios`: the wasm figures and the paired ratios alone (the second
// form of scripts/bench.sh), nothing from criterion, no page.
const ONLY_RATIOS = args.only === 'ratios';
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
  // tune_default_s: timed by scripts/bench.sh around the release binary.
  const tuneFile = join(ROOT, 'target', 'bench', 'native_tune.json');
  try {
    const doc = JSON.parse(await readFile(tuneFile, 'utf8'));
    for (const [name, f] of Object.entries(doc.figures)) figure(name, f.value, f.unit);
    context.native_tune = doc.context;
  } catch (e) {
    figure('tune_default_s', null, 's', `no tune figure at ${relative(ROOT, tuneFile)}: ${errorText(e)}`);
  }
  // ratio_batch_per_episode: timed by scripts/bench.sh around the release binary.
  const perEpisodeFile = join(ROOT, 'target', 'bench', 'native_per_episode.json');
  try {
    const doc = JSON.parse(await readFile(perEpisodeFile, 'utf8'));
    for (const [name, f] of Object.entries(doc.figures)) figure(name, f.value, f.unit);
    context.native_per_episode = doc.context;
  } catch (e) {
    figure('ratio_batch_per_episode', null, 'x', `no per-episode figure at ${relative(ROOT, perEpisodeFile)}: ${errorText(e)}`);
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

// Per-file gzip sizes of the build; split into first-frame and lazy by
// splitSizes() once the page loads have said which files the first frame
// fetched.
let distFiles = null;
async function sizes() {
  if (!existsSync(join(DIST, 'index.html'))) {
    const why = `no Trunk build at ${relative(ROOT, DIST)} (trunk build failed or was skipped)`;
    for (const n of ['dist_gzip_bytes', 'lazy_gzip_bytes', 'total_gzip_bytes', 'wasm_gzip_bytes']) figure(n, null, 'bytes', why);
    return false;
  }
  distFiles = {};
  for (const f of await filesUnder(DIST)) {
    const raw = await readFile(f);
    distFiles[relative(DIST, f).split('\\').join('/')] = { bytes: raw.length, gzip_bytes: gzipSync(raw, { level: 9 }).length };
  }
  context.dist_files = distFiles;
  return true;
}

// dist_gzip_bytes: the files the first frame needs, i.e. every file of the
// build the page requested before its first frame was drawn (the document and
// its resource-timing entries, over all the first-frame loads);
// lazy_gzip_bytes: every other file (batch panel, workers, what loads on
// demand); wasm_gzip_bytes: the first frame's .wasm files.
function splitSizes(firstFrameFiles) {
  if (!distFiles) return;
  const all = Object.entries(distFiles);
  figure('total_gzip_bytes', all.reduce((t, [, f]) => t + f.gzip_bytes, 0), 'bytes');
  if (!firstFrameFiles) {
    const why = 'the page loads did not run, so which files the first frame needs is unknown';
    for (const n of ['dist_gzip_bytes', 'lazy_gzip_bytes', 'wasm_gzip_bytes']) figure(n, null, 'bytes', why);
    return;
  }
  let first = 0;
  let lazy = 0;
  let wasm = 0;
  for (const [name, f] of all) {
    if (firstFrameFiles.has(name)) {
      first += f.gzip_bytes;
      if (name.endsWith('.wasm')) wasm += f.gzip_bytes;
    } else {
      lazy += f.gzip_bytes;
    }
  }
  figure('dist_gzip_bytes', first, 'bytes');
  figure('lazy_gzip_bytes', lazy, 'bytes');
  figure('wasm_gzip_bytes', wasm || null, 'bytes', 'the first frame fetched no .wasm file');
  context.first_frame_files = [...firstFrameFiles].filter((n) => distFiles[n]).sort();
  context.lazy_files = all.map(([n]) => n).filter((n) => !firstFrameFiles.has(n)).sort();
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

// The wasm figures and the wasm ÷ native ratios come from paired rounds: in
// each of ROUNDS rounds every figure is taken once natively (by the round
// server, src/bin/rounds.rs) and once in wasm (src/wasm.rs), back to back,
// alternating which goes first. Both sides prepare the same workload with the
// same code (src/timing.rs: build, calibrate, warm up) and then run the same
// number of calls SAMPLES times; a run is timed by the CPU time of the thread
// that ran it (natively CLOCK_THREAD_CPUTIME_ID; in Chromium the renderer
// main thread's ThreadTime from the DevTools protocol, less the cost of an
// empty call), so the time the scheduler gives to other processes on a shared
// machine is not counted. A side's figure in a round is the median of its
// samples. The runs of the two sides alternate, and each wasm run is divided
// by the native run next to it; the ratio is the median of all these pairs
// (ROUNDS × SAMPLES), and `ratio_*_spread` is the range, max − min, of the
// rounds' own medians in % of it.
const ROUNDS = 5;
const SAMPLES = 4;
/** CPU time of one run, natively, that the iteration count aims at, ms. */
const RUN_MS = 40;
/** Episodes of one batch call (crates/fuzzynav-bench/src/lib.rs, BATCH_EPISODES). */
const BATCH_EPISODES = 1000;
// [figure, unit, value from ns per call]
const OPS = [
  ['fuzzy_eval_ns', 'ns', (ns) => ns], ['plan_ns_5', 'ns', (ns) => ns], ['plan_ns_50', 'ns', (ns) => ns],
  ['plan_ns_500', 'ns', (ns) => ns], ['world_step_ns', 'ns', (ns) => ns], ['paper_static_run_ms', 'ms', (ns) => ns / 1e6],
];
const BATCH = ['batch_episodes_per_s', 'episodes/s', (ns) => BATCH_EPISODES / (ns / 1e9)];
const WASM = [...OPS, BATCH].map(([n, u]) => [`wasm_${n}`, u]);
const RATIO_NAMES = [
  ...OPS.map(([n]) => [`ratio_${n}`, 'x']), ...OPS.map(([n]) => [`ratio_${n}_spread`, '%']),
  ['ratio_batch_episodes_per_s', 'x'], ['ratio_batch_episodes_per_s_1thread', 'x'], ['ratio_batch_episodes_per_s_1thread_spread', '%'],
];

/** The native round server: one request line in, one number out. */
function roundServer(exe) {
  const child = spawn(exe, [], { stdio: ['pipe', 'pipe', 'inherit'] });
  const waiting = [];
  let buffer = '';
  child.stdout.setEncoding('utf8');
  child.stdout.on('data', (chunk) => {
    buffer += chunk;
    let nl;
    while ((nl = buffer.indexOf('\n')) >= 0) {
      const line = buffer.slice(0, nl);
      buffer = buffer.slice(nl + 1);
      waiting.shift()?.resolve(Number(line));
    }
  });
  const failAll = (e) => { while (waiting.length) waiting.shift().reject(e); };
  child.on('error', failAll);
  child.on('exit', (code) => failAll(new Error(`the round server exited (${code})`)));
  return {
    ask: (line) => new Promise((resolve, reject) => {
      waiting.push({ resolve, reject });
      child.stdin.write(line + '\n');
    }),
    close: () => child.stdin.end(),
  };
}

/** Range of `v` in % of `mid`. */
const spread = (v, mid) => (v.length > 1 && mid ? ((Math.max(...v) - Math.min(...v)) / mid) * 100 : null);

/** A function of the bench module that takes no argument, called in a page of its own. */
async function benchModuleCall(browser, base, name) {
  const ctx = await browser.newContext();
  const page = await ctx.newPage();
  await page.goto(`${base}/bench/`);
  const out = await page.evaluate(async (n) => {
    const m = await import('/bench/pkg/fuzzynav_bench.js');
    await m.default();
    return m[n]();
  }, name);
  await ctx.close();
  return out;
}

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
  const cdp = await ctx.newCDPSession(page);
  await cdp.send('Performance.enable');
  const threadMs = async () => (await cdp.send('Performance.getMetrics')).metrics.find((x) => x.name === 'ThreadTime').value * 1e3;
  context.wasm = {
    where: 'main thread of a blank page, one thread (batch: the core\'s serial run_batch)',
    method: `${ROUNDS} paired rounds; per figure and round, each side (native src/bin/rounds.rs, wasm src/wasm.rs; the order alternates) prepares the workload (src/timing.rs) and runs the same number of calls (about ${RUN_MS} ms of native CPU) ${SAMPLES} times, the two sides' runs alternating, each run timed by its thread's CPU time (native CLOCK_THREAD_CPUTIME_ID, Chromium renderer main thread ThreadTime via the DevTools protocol, minus an empty call); side figure = median of its samples; wasm figure = median of its rounds; ratio = median over all rounds of each wasm run / the native run next to it (throughputs: wasm/native of episodes/s); spread = (max - min) of the rounds' median ratios / the ratio`,
    user_agent: await page.evaluate(() => navigator.userAgent),
    load_average_before: loadavg(),
    plan_sensed_share: {},
  };
  for (const n of [5, 50, 500]) {
    context.wasm.plan_sensed_share[n] = await page.evaluate((k) => window.fb.plan_sensed_share(k), n);
  }
  // CPU ms of one run of `iters` calls in the page, less an empty call's.
  const emptyCall = async () => { const t0 = await threadMs(); await page.evaluate(() => 0); return (await threadMs()) - t0; };
  const wasmSide = {
    prepare: (name) => page.evaluate((n) => window.fb.bench_prepare(n), name),
    run: async (iters, overhead) => {
      const t0 = await threadMs();
      await page.evaluate((k) => window.fb.bench_run(k), iters);
      return (await threadMs()) - t0 - overhead;
    },
  };
  let native = null;
  if (ROUNDS_EXE && existsSync(ROUNDS_EXE)) native = roundServer(ROUNDS_EXE);
  else context.wasm.native_rounds_missing = `no round server at ${ROUNDS_EXE} (cargo build --release -p fuzzynav-bench --bin rounds)`;
  const nativeSide = native && {
    prepare: (name) => native.ask(`prepare ${name}`),
    run: (iters) => native.ask(`run ${iters}`),
  };
  // One round of a figure: both sides prepare the workload, then their runs
  // alternate (native, wasm, native, … or the other way round), and each
  // wasm run is divided by the native run next to it, so a pair shares the
  // machine's state of the same second or so. Returns ns per call on each
  // side (medians of the runs) and the pairs' ratios of times.
  const pairedRound = async (name, iters, overhead, nativeFirst) => {
    for (const s of nativeSide ? [nativeSide, wasmSide] : [wasmSide]) {
      if (!Number.isFinite(await s.prepare(name))) throw new Error(`unknown workload ${name}`);
    }
    const w = [];
    const n = [];
    const pairs = [];
    for (let i = 0; i < SAMPLES; i += 1) {
      let a;
      let b = null;
      if (nativeSide && (nativeFirst !== (i % 2 === 1))) {
        b = await nativeSide.run(iters);
        a = await wasmSide.run(iters, overhead);
      } else {
        a = await wasmSide.run(iters, overhead);
        if (nativeSide) b = await nativeSide.run(iters);
      }
      w.push((a * 1e6) / iters);
      if (b !== null) {
        n.push((b * 1e6) / iters);
        pairs.push(a / b);
      }
    }
    return { w: median(w), n: n.length ? median(n) : null, pairs };
  };
  const all = [...OPS, BATCH];
  const rounds = Object.fromEntries(all.map(([n]) => [n, { iters: null, wasm: [], native: [], ratio: [], pairs: [] }]));
  const failed = {};
  try {
    for (let r = 0; r < ROUNDS; r += 1) {
      const e = [await emptyCall(), await emptyCall(), await emptyCall()];
      const overhead = median(e);
      (context.wasm.empty_call_cpu_ms ??= []).push(round(overhead));
      for (const [name, , conv] of all) {
        if (failed[name]) continue;
        const rec = rounds[name];
        try {
          if (rec.iters === null) {
            // The same count on both sides, from the native estimate if any.
            const est = await (nativeSide ?? wasmSide).prepare(name);
            rec.iters = Math.max(1, Math.round((RUN_MS * 1e6) / est));
          }
          const { w, n, pairs } = await pairedRound(name, rec.iters, overhead, r % 2 === 1);
          rec.wasm.push(conv(w));
          if (n !== null) {
            rec.native.push(conv(n));
            // Times: wasm / native (> 1: wasm slower); the batch throughput
            // wasm / native of episodes per second (< 1: wasm slower).
            const q = pairs.map((x) => (name === BATCH[0] ? 1 / x : x));
            rec.pairs.push(...q);
            rec.ratio.push(median(q));
          }
        } catch (err) {
          failed[name] = `round ${r + 1} failed: ${errorText(err)}`;
        }
      }
    }
  } finally {
    native?.close();
  }
  const noNative = native ? undefined : context.wasm.native_rounds_missing;
  for (const [name, unit] of all) {
    const rec = rounds[name];
    const why = failed[name];
    figure(`wasm_${name}`, why ? null : median(rec.wasm), unit, why);
    const rname = name === BATCH[0] ? 'ratio_batch_episodes_per_s_1thread' : `ratio_${name}`;
    const mid = rec.pairs.length ? median(rec.pairs) : null;
    figure(rname, why || noNative ? null : mid, 'x', why ?? noNative);
    figure(`${rname}_spread`, why || noNative ? null : spread(rec.ratio, mid), '%', why ?? noNative);
  }
  context.wasm.rounds = Object.fromEntries(Object.entries(rounds).map(([k, v]) => [k, {
    iters: v.iters, wasm: v.wasm.map(round), native: v.native.map(round), round_ratios: v.ratio.map(round), pairs: v.pairs.map(round),
  }]));
  context.wasm.load_average_after = loadavg();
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
  const probe = { frames: [], stamps: [], first: null, recording: false, wasm: null, ready: null };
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
          probe.stamps.push(ts);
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

/**
 * first_frame_ms over FIRST_FRAME_LOADS cold loads of `url` (each in a fresh
 * browser context, so nothing is saved), the build files fetched before
 * each first frame (into firstFrameFiles) and the milestones; `check(page)`
 * runs on the first load's page.
 */
async function firstFrameLoads(browser, url, check) {
  firstFrameFiles = new Set();
  const firsts = [];
  const milestones = [];
  for (let i = 0; i < FIRST_FRAME_LOADS; i += 1) {
    const { ctx, page } = await openPage(browser, url);
    await page.waitForFunction(() => window.__fbProbe.first !== null, null, { timeout: 10000 });
    const m = await page.evaluate(() => {
      const p = window.__fbProbe;
      const nav = performance.getEntriesByType('navigation')[0];
      // Files of the build requested before the first frame ended.
      const fetched = performance.getEntriesByType('resource')
        .filter((e) => e.startTime <= p.first).map((e) => e.name);
      return { first: p.first, wasm: p.wasm, ready: p.ready, dcl: nav?.domContentLoadedEventEnd ?? null, fetched };
    });
    firstFrameFiles.add('index.html');
    for (const u of m.fetched) {
      const path = new URL(u).pathname;
      if (path.startsWith('/page/')) firstFrameFiles.add(decodeURIComponent(path.slice('/page/'.length)));
    }
    delete m.fetched;
    firsts.push(m.first);
    milestones.push(m);
    if (i === 0) await check(page);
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
}

/**
 * `--only first-visit`: the first load of a first visit (no URL hash,
 * nothing saved: the default preset), which the page boots on the
 * first-frame module (web/js/boot/first-frame.js): first_frame_ms and the
 * first frame's files for dist_gzip_bytes / wasm_gzip_bytes.
 */
async function firstVisitFigures(browser, base) {
  context.page = {
    viewport: '1280x800',
    scene: 'a first visit: no URL hash, nothing saved (the default preset, paper-static)',
    first_frame: `end of the first requestAnimationFrame callback after main.js set body[data-ready], on the navigation clock (performance.now()); median of ${FIRST_FRAME_LOADS} loads, each in a fresh browser context (cold cache, empty storage)`,
  };
  await firstFrameLoads(browser, `${base}/page/index.html`, async () => {});
}

/** Build files the first frame requested (filled by pageFigures). */
let firstFrameFiles = null;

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
  await firstFrameLoads(browser, url, async (page) => {
    const doc = await page.evaluate(() => window.playground.scenario());
    if (doc.obstacles.length !== expected.obstacles.length || doc.controllers.length !== expected.controllers.length) {
      throw new Error(`the page did not load the scene from the hash (it has ${doc.obstacles.length} obstacles, ${doc.controllers.length} controllers)`);
    }
  });

  // frame_ms_*: 120 s of history, then play.
  const result = await playFrames(browser, url);
  figure('frame_ms_median', median(result.frames), 'ms');
  figure('frame_ms_p95', quantile(result.frames, 0.95), 'ms');
  Object.assign(context.page, result.context);
  await largeFigures(browser, base);
}

/**
 * Plays a scene given in the URL for PLAY_MS of wall time after
 * HISTORY_S s of history, recording each animation frame's script time and
 * timestamp.
 */
async function playFrames(browser, url) {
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
    return { frames: window.__fbProbe.frames, stamps: window.__fbProbe.stamps, t: window.playground.time() };
  });
  await ctx.close();
  if (result.frames.length < 10) throw new Error(`only ${result.frames.length} frames recorded; ${errors.join('; ')}`);
  const gaps = result.stamps.slice(1).map((v, i) => v - result.stamps[i]);
  return {
    frames: result.frames,
    fps: gaps.length ? 1000 / median(gaps) : null,
    context: {
      history_t_s: setup.t,
      robots_running_at_history_end: setup.running,
      speed: setup.speed,
      frames_recorded: result.frames.length,
      frames_per_s: round(result.frames.length / (PLAY_MS / 1000)),
      frame_ms_max: round(Math.max(...result.frames)),
      sim_t_after_play_s: result.t,
      page_errors: errors,
    },
  };
}

// fps_1000 and frame_ms_p95_1000: the page playing the bench's large scene
// (1,000 moving obstacles, all controllers, the default speed ×4) at
// 1280x800: the median animation frame rate (1000 / the median interval
// between frames) and the 95th percentile of the script time per frame.
async function largeFigures(browser, base) {
  const json = await benchModuleCall(browser, base, 'page_scenario_large_json');
  const url = `${base}/page/index.html#s=${base64url(json)}`;
  const r = await playFrames(browser, url);
  figure('fps_1000', r.fps, 'fps');
  figure('frame_ms_median_1000', median(r.frames), 'ms');
  figure('frame_ms_p95_1000', quantile(r.frames, 0.95), 'ms');
  context.page_1000 = {
    scene: `${JSON.parse(json).obstacles.length} moving obstacles, all controllers, given in the URL hash`,
    ...r.context,
  };
}

// ---- seek ---------------------------------------------------------------------

/** Seeks timed for seek_ms_p95, at times drawn uniformly over the run. */
const SEEKS = 200;
/** Length of the run seeked in, simulated seconds. */
const SEEK_RUN_S = 300;
/** Steps of the long run of seek_ms_p95_30k (scrubbing a long recording). */
const LONG_SEEK_STEPS = 30000;

// seek_ms_p95: the page's playground.seek(t) from a click to everything
// drawn for that step (wasm rebuilds the world from the recording's nearest
// checkpoint; the scene, plots, rule viewer and tables redraw synchronously),
// at SEEKS times drawn from a fixed seed over a 300 s run of the page scene.
// seek_ms_p95_30k: the same over a run of 30,000 steps, where the trails and
// the plots' data are a hundred times longer: scrubbing such a run once took
// 83–173 ms a frame, which the short run alone does not show.
async function seekFigures(browser, base, scenarioJson) {
  const doc = JSON.parse(scenarioJson);
  const long = LONG_SEEK_STEPS * doc.dt;
  await seekRun(browser, base, doc, SEEK_RUN_S, 'seek_ms_p95', 'seek');
  await seekRun(browser, base, doc, long, 'seek_ms_p95_30k', 'seek_30k');
}

async function seekRun(browser, base, baseDoc, runS, name, key) {
  // Its goal out of reach, so that the run lasts the whole t_max.
  const doc = { ...baseDoc, t_max: runS, goal: { x: baseDoc.goal.x, y: baseDoc.goal.y + 1000 } };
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
    }, { runS, seeks: SEEKS });
    if (Math.abs(r.end - runS) > 1e-6) throw new Error(`the run ended at ${r.end} s, not ${runS} s`);
    figure(name, quantile(r.times, 0.95), 'ms');
    context[key] = {
      method: `playground.seek(t) timed with performance.now() in the page (wasm rebuild from the nearest checkpoint + synchronous redraw of scene, plots, rule viewer, tables) at ${SEEKS} times drawn uniformly (fixed seed) over a ${runS} s run (${Math.round(runS / doc.dt)} steps) of the page scene (${doc.obstacles.length} obstacles, controllers ${doc.controllers.join('/')}, goal moved out of reach), 1280x800`,
      seek_ms_median: round(median(r.times)),
      seek_ms_max: round(Math.max(...r.times)),
      page_errors: errors,
    };
  } finally {
    await ctx.close();
  }
}

// The page's batch worker pool: 1,000 episodes (seed 7, all three
// controllers) through playground.batch, with the page's default pool
// (navigator.hardwareConcurrency workers) and with one worker. The first run
// of a pool size includes starting its workers (fetching and compiling the
// wasm in each), the second reuses them. These figures are measured here,
// not in an e2e test, because a test that only prints timings asserts nothing.
const POOL_EPISODES = 1000;
const POOL_NAMES = [
  ['page_batch_ms_pool_cold', 'ms'], ['page_batch_ms_pool_warm', 'ms'],
  ['page_batch_ms_1worker_cold', 'ms'], ['page_batch_ms_1worker_warm', 'ms'],
];

async function poolFigures(browser, base) {
  const { ctx, page, errors } = await openPage(browser, `${base}/page/index.html`);
  try {
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    const workers = await page.evaluate(() => navigator.hardwareConcurrency);
    context.page_batch = {
      episodes: POOL_EPISODES,
      seed: 7,
      controllers: 'fuzzy, sign, saturation',
      pool_workers: workers,
      method: 'playground.batch on the page\'s scenario; time from the call to the summary (batchState().ms), cold = the first run of that pool size',
    };
    for (const [label, n] of [['pool', undefined], ['1worker', 1]]) {
      for (const run of ['cold', 'warm']) {
        const ms = await page.evaluate(async ({ n, episodes }) => {
          await window.playground.batch({ seed: 7, episodes, workers: n, controllers: ['fuzzy', 'sign', 'saturation'] });
          return window.playground.batchState().ms;
        }, { n, episodes: POOL_EPISODES });
        figure(`page_batch_ms_${label}_${run}`, ms, 'ms');
      }
    }
    if (errors.length) context.page_batch.page_errors = errors;
  } finally {
    await ctx.close();
  }
}

// The page's tuner against the CLI's: playground.tune with the
// arguments of tune_default_s (seed 11 and every default: episodes, budget,
// fields, selection) on 2 workers, timed by the panel (tuneState().ms: from the call
// to the validated report). The first run starts the panel's workers (cold),
// the second reuses them (warm). ratio_tune_page_native = cold ÷
// tune_default_s, the run a user's first click makes.
const TUNE_NAMES = [['page_tune_s_cold', 's'], ['page_tune_s_warm', 's'], ['ratio_tune_page_native', 'x']];

async function tuneFigures(browser, base) {
  const { ctx, page, errors } = await openPage(browser, `${base}/page/index.html`);
  try {
    await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 60000 });
    const runs = [];
    for (const run of ['cold', 'warm']) {
      const r = await page.evaluate(async () => {
        const report = await window.playground.tune({ seed: 11, workers: 2 });
        const st = window.playground.tuneState();
        return { ms: st.ms, evaluations: st.done, budget: st.budget, best_objective: report?.training?.best?.objective ?? null };
      });
      runs.push({ run, ...r });
      figure(`page_tune_s_${run}`, r.ms / 1000, 's');
    }
    const native = figures.get('tune_default_s')?.value;
    if (native) figure('ratio_tune_page_native', figures.get('page_tune_s_cold').value / native, 'x');
    else figure('ratio_tune_page_native', null, 'x', 'needs tune_default_s (scripts/bench.sh times the CLI first)');
    context.page_tune = {
      method: 'playground.tune({seed: 11, episodes: 200, workers: 2}) in the page (default budget and parameters, as `fuzzynav tune paper-static --seed 11 --episodes 200`), timed by tuneState().ms; cold = the first run, which starts the workers',
      runs,
      page_errors: errors.length ? errors : undefined,
    };
  } finally {
    await ctx.close();
  }
}

// ---- main ------------------------------------------------------------------

// Figures of the paired rounds, missing together if the rounds cannot run
// (ratio_batch_episodes_per_s is derived afterwards, by ratios()).
const WASM_NAMES = [...WASM, ...RATIO_NAMES.filter(([n]) => n !== 'ratio_batch_episodes_per_s')];
const PAGE_NAMES = [['first_frame_ms', 'ms'], ['frame_ms_median', 'ms'], ['frame_ms_p95', 'ms'], ['fps_1000', 'fps'], ['frame_ms_median_1000', 'ms'], ['frame_ms_p95_1000', 'ms'], ['seek_ms_p95', 'ms'], ['seek_ms_p95_30k', 'ms']];
// `--only seek` measures seek_ms_p95 alone (needs --pkg and --dist); `--only ratios` the paired rounds;
// `--only tune` the page's tuner against the CLI's; `--only frames` the frame
// figures of both page scenes (needs --pkg and --dist); `--only first-visit`
// first_frame_ms and the first frame's sizes of a first visit (no hash,
// nothing saved: the first-frame module's boot; needs --dist only).
const ONLY = args.only ?? null;

async function browserFigures(haveDist) {
  // The browser is launched as the e2e tests launch it (tests/e2e/helpers.mjs:
  // Debian's Chromium, the same flags, playwright-core from tests/).
  let launch;
  try {
    ({ launch } = await import('../../../tests/e2e/helpers.mjs'));
  } catch (e) {
    const why = `the e2e helpers or playwright-core are not installed (npm ci in tests/): ${errorText(e)}`;
    for (const [n, u] of [...WASM_NAMES, ...PAGE_NAMES]) figure(n, null, u, why);
    return;
  }
  const server = await serve();
  const base = `http://127.0.0.1:${server.address().port}`;
  let browser;
  try {
    browser = await launch();
    if (ONLY === 'tune') {
      await tuneFigures(browser, base);
      return;
    }
    if (ONLY === 'first-visit') {
      await firstVisitFigures(browser, base);
      return;
    }
    if (ONLY === 'page') {
      // The page's figures alone: first frame, its size, frames of both scenes.
      await pageFigures(browser, base, await pageScenarioOnly(browser, base));
      return;
    }
    if (ONLY === 'frames') {
      // frame_ms_median/p95 (100 obstacles), fps_1000, frame_ms_*_1000 alone.
      context.page = {};
      const json = await pageScenarioOnly(browser, base);
      const r = await playFrames(browser, `${base}/page/index.html#s=${base64url(json)}`);
      figure('frame_ms_median', median(r.frames), 'ms');
      figure('frame_ms_p95', quantile(r.frames, 0.95), 'ms');
      Object.assign(context.page, r.context);
      await largeFigures(browser, base);
      return;
    }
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
    if (ONLY_RATIOS) {
      // The ratio part alone: no page figures at all.
    } else if (!haveDist) {
      for (const [n, u] of PAGE_NAMES) figure(n, null, u, 'no Trunk build of the page');
    } else if (scenarioJson === null) {
      for (const [n, u] of PAGE_NAMES) figure(n, null, u, 'the page scene comes from the bench wasm module, which did not load');
    } else {
      try {
        if (ONLY !== 'seek') await pageFigures(browser, base, scenarioJson);
      } catch (e) {
        for (const [n, u] of PAGE_NAMES) if (!figures.has(n) && !n.startsWith('seek_ms_p95')) figure(n, null, u, `page measurement failed: ${errorText(e)}`);
      }
      try {
        await seekFigures(browser, base, scenarioJson);
      } catch (e) {
        for (const n of ['seek_ms_p95', 'seek_ms_p95_30k']) if (!figures.has(n)) figure(n, null, 'ms', `seek measurement failed: ${errorText(e)}`);
      }
    }
    if (ONLY_RATIOS) {
      // No page figures in the ratio part.
    } else if (!haveDist) {
      for (const [n, u] of [...POOL_NAMES, ...TUNE_NAMES]) figure(n, null, u, 'no Trunk build of the page');
    } else {
      try {
        await tuneFigures(browser, base);
      } catch (e) {
        for (const [n, u] of TUNE_NAMES) if (!figures.has(n)) figure(n, null, u, `page tune measurement failed: ${errorText(e)}`);
      }
      try {
        await poolFigures(browser, base);
      } catch (e) {
        for (const [n, u] of POOL_NAMES) if (!figures.has(n)) figure(n, null, u, `page batch measurement failed: ${errorText(e)}`);
      }
    }
  } catch (e) {
    for (const [n, u] of [...WASM_NAMES, ...PAGE_NAMES, ...POOL_NAMES, ...TUNE_NAMES]) if (!figures.has(n)) figure(n, null, u, `headless Chromium failed: ${errorText(e)}`);
  } finally {
    await browser?.close();
    server.close();
  }
}

// The one ratio not taken in the paired rounds: wasm on one thread against
// native on every core (rayon, benches/batch.rs), which has no wasm twin.
function ratios() {
  const a = figures.get(`wasm_${BATCH[0]}`)?.value;
  const b = figures.get(BATCH[0])?.value;
  if (a != null && b != null && b !== 0) figure('ratio_batch_episodes_per_s', a / b, 'x');
  else figure('ratio_batch_episodes_per_s', null, 'x', `needs wasm_${BATCH[0]} and ${BATCH[0]}`);
}

// Growth of the planner's cost from 50 to 500 obstacles: the exponent k in
// cost ∝ n^k (n log n would give 1 + log10(log 500 / log 50) ≈ 1.20).
function growth() {
  for (const prefix of ONLY_RATIOS ? ['wasm_'] : ['', 'wasm_']) {
    const a = figures.get(`${prefix}plan_ns_50`)?.value;
    const b = figures.get(`${prefix}plan_ns_500`)?.value;
    const name = `${prefix}plan_growth_exponent`;
    if (a && b) figure(name, Math.log10(b / a), 'x');
    else figure(name, null, 'x', `needs ${prefix}plan_ns_50 and ${prefix}plan_ns_500`);
  }
}

// `--only tune`: ratio_tune_page_native alone (the CLI's time from
// target/bench/native_tune.json, the page's from --dist).
const SEEK_ONLY = ONLY === 'seek' || ONLY === 'tune' || ONLY === 'frames';
const PAGE_ONLY = ONLY === 'page' || ONLY === 'first-visit';
if (!ONLY_RATIOS && !SEEK_ONLY && !PAGE_ONLY) await native();
if (ONLY === 'tune') await native();
const haveDist = SEEK_ONLY ? existsSync(join(DIST, 'index.html')) : ONLY_RATIOS ? false : await sizes();
await browserFigures(haveDist);
if (PAGE_ONLY) splitSizes(firstFrameFiles);
if (!ONLY_RATIOS && !SEEK_ONLY && !PAGE_ONLY) {
  splitSizes(firstFrameFiles);
  ratios();
}
if (!SEEK_ONLY && !PAGE_ONLY) growth();

const ORDER = [
  'fuzzy_eval_ns', 'plan_ns_5', 'plan_ns_50', 'plan_ns_500', 'world_step_ns', 'paper_static_run_ms',
  'plan_growth_exponent', 'batch_episodes_per_s', 'batch_episodes_per_s_1thread', 'batch_speedup', 'ratio_batch_per_episode',
  ...WASM.map(([n]) => n), 'wasm_plan_growth_exponent',
  ...RATIO_NAMES.map(([n]) => n),
  'dist_gzip_bytes', 'wasm_gzip_bytes', 'lazy_gzip_bytes', 'total_gzip_bytes',
  ...PAGE_NAMES.map(([n]) => n),
  ...POOL_NAMES.map(([n]) => n),
  'tune_default_s', ...TUNE_NAMES.map(([n]) => n),
];
const names = [...new Set(ORDER)].filter((n) => figures.has(n));
names.push(...[...figures.keys()].filter((n) => !ORDER.includes(n)));
const report = {};
for (const n of names) {
  const f = figures.get(n);
  report[n] = f;
  console.log(f.value === null ? `${n}: missing (${f.missing})` : `${n}: ${f.value} ${f.unit}`);
}
await mkdir(dirname(OUT), { recursive: true });
await writeFile(OUT, JSON.stringify(report, null, 2) + '\n');
await writeFile(join(dirname(OUT), ONLY_RATIOS ? 'ratios-context.json' : 'context.json'), JSON.stringify(context, null, 2) + '\n');
