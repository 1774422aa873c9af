// Shared helpers of the end-to-end tests: a static file server over dist/ on
// an ephemeral loopback port (node:http, correct MIME types incl.
// application/wasm), Debian's headless Chromium through playwright-core, and
// the release build of the CLI that many tests compare the page with.

import { spawnSync } from 'node:child_process';
import http from 'node:http';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { before, after } from 'node:test';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const DIST = path.join(ROOT, 'dist');

/** The `fuzzynav` binary the tests compare with: the release build
 *  (scripts/test.sh builds it), or the one FUZZYNAV_CLI names. */
export const CLI = process.env.FUZZYNAV_CLI
  || path.join(ROOT, 'target', 'release', process.platform === 'win32' ? 'fuzzynav.exe' : 'fuzzynav');

/** Throws, saying how to build it, when the CLI is not there. */
export function requireCli() {
  if (!fs.existsSync(CLI)) throw new Error(`${CLI} is missing: run \`cargo build --release -p fuzzynav-cli\` first`);
}

/**
 * Runs the CLI with `args` (strings) and returns `{status, stdout, stderr}`
 * whatever its exit status, for tests of its errors. `cwd` is where it runs.
 * @param {string[]} args
 * @param {{cwd?: string}} [options]
 */
export function cliResult(args, { cwd } = {}) {
  requireCli();
  // Figures and traces can be megabytes; spawnSync's default buffer is 1 MiB.
  const r = spawnSync(CLI, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 64 << 20 });
  if (r.error) throw r.error;
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/**
 * Runs the CLI with `args` and returns its standard output; throws with its
 * standard error when it fails.
 * @param {string[]} args
 * @param {{cwd?: string}} [options]
 */
export function cli(args, options = {}) {
  const r = cliResult(args, options);
  if (r.status !== 0) throw new Error(`fuzzynav ${args.join(' ')} exited with ${r.status}: ${r.stderr.trim()}`);
  return r.stdout;
}

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};

/** Serves dist/ on 127.0.0.1:<ephemeral>. Returns {url, close}. */
export async function startServer(dir = DIST) {
  if (!fs.existsSync(path.join(dir, 'index.html'))) {
    throw new Error(`${dir}/index.html is missing: run \`trunk build --release\` first`);
  }
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.normalize(path.join(dir, rel));
    if (!file.startsWith(dir + path.sep) && file !== dir) {
      res.writeHead(403).end();
      return;
    }
    fs.readFile(file, (err, body) => {
      if (err) {
        res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
        return;
      }
      res.writeHead(200, {
        'content-type': MIME[path.extname(file)] ?? 'application/octet-stream',
        'cache-control': 'no-store',
      });
      res.end(body);
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise((resolve) => { server.closeAllConnections?.(); server.close(resolve); }),
  };
}

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync',
];

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: CHROMIUM_ARGS,
    headless: true,
  });
}

/**
 * The set-up every test file shares: registers node:test hooks that start
 * the dist/ server and Chromium before the file's tests and close both after
 * them. Call it once, at the top level; the object it returns has `server`
 * and `browser` set by the time any test runs:
 *
 *   const web = useBrowser();
 *   it('…', async () => {
 *     const { page, ctx } = await openPage(web.browser, web.server.url);
 *   });
 *
 * Set-up that needs them (a page shared by the file's tests) goes in `then`,
 * which runs in the same hook once both are up: Node 20 runs a file's
 * top-level `before` hooks concurrently, so another hook cannot wait for
 * this one.
 */
export function useBrowser(then = null) {
  const web = { server: null, browser: null };
  before(async () => {
    web.server = await startServer();
    web.browser = await launch();
    if (then) await then(web);
  });
  after(async () => {
    await web.browser?.close();
    await web.server?.close();
  });
  return web;
}

/**
 * A temporary folder for a test file's files (documents handed to the CLI,
 * traces, downloads): registers node:test hooks that make it before the
 * file's tests (`fs.mkdtempSync`, its name starting with `prefix`) and
 * remove it, with all it holds, after them. Call it once, at the top level;
 * it returns a getter of the folder's path, for use inside the tests:
 *
 *   const tmp = useTempDir('fuzzynav-files-');
 *   it('…', () => { fs.writeFileSync(path.join(tmp(), 'doc.json'), …); });
 *
 * `under`: the folder it is made in (default: the system's temporary one).
 * @param {string} prefix
 * @param {{under?: string}} [options]
 * @returns {() => string}
 */
export function useTempDir(prefix, { under = os.tmpdir() } = {}) {
  let dir = null;
  before(() => {
    dir = fs.mkdtempSync(path.join(under, prefix));
  });
  after(() => {
    if (dir) fs.rmSync(dir, { recursive: true, force: true });
  });
  return () => {
    if (!dir) throw new Error(`useTempDir('${prefix}'): the folder is made before the file's tests; read it inside one`);
    return dir;
  };
}

/** Writes `doc` as JSON to `DIR/NAME.json` (e.g. for the CLI) and returns the file's path. */
export function writeDoc(dir, doc, name) {
  const file = path.join(dir, `${name}.json`);
  fs.writeFileSync(file, JSON.stringify(doc));
  return file;
}

/** The user's run as the page shows it now, for the lesson tests' "leaving
 *  puts it back": the document's and localStorage's bytes, the URL hash,
 *  the time shown and simulated, the run's state and metrics, and the view
 *  settings a lesson's steps change (speed, planner overlay, explained robot). */
export function userRunNow(page) {
  return page.evaluate((key) => ({
    json: JSON.stringify(window.playground.scenario()),
    stored: localStorage.getItem(key),
    hash: location.hash,
    t: window.playground.time(),
    head: window.playground.headTime(),
    state: window.playground.state(),
    metrics: window.playground.metrics(),
    speed: document.getElementById('speed-select').value,
    overlay: document.getElementById('chk-overlay').checked,
    explain: document.querySelector('input[name="explain-robot"]:checked')?.value,
  }), 'fuzzynav.scenario.v1');
}

/**
 * Opens the page in a fresh context and waits for window.playground.ready.
 * Collects console errors, page errors and dialogs in `log`.
 */
export async function openPage(browser, url, { viewport = { width: 1280, height: 800 }, init = null, context = null } = {}) {
  const ctx = context ?? await browser.newContext({ viewport, deviceScaleFactor: 1 });
  if (init) await ctx.addInitScript(init);
  const page = await ctx.newPage();
  const log = { errors: [], dialogs: [], consoleErrors: [] };
  page.on('console', (m) => { if (m.type() === 'error') log.consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => log.errors.push(String(e)));
  page.on('dialog', async (d) => { log.dialogs.push(d.message()); await d.dismiss(); });
  await page.goto(url);
  await page.waitForFunction(() => window.playground && window.playground.ready, null, { timeout: 20000 });
  await page.evaluate(() => window.playground.ready);
  return { page, ctx, log };
}

/** A real mouse drag in small steps, like a hand would. */
export async function drag(page, from, to, steps = 12) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i += 1) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
  }
  await page.mouse.up();
}

/** Waits for two animation frames: the page draws in requestAnimationFrame,
 *  so what an edit changes is on screen after them. */
export function nextFrames(page) {
  return page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** How the element with the keyboard focus looks: `{id, tag, text, w, h,
 *  outline (its style), outlineWidth (px), visible (:focus-visible)}`. */
export function focusedLook(page) {
  return page.evaluate(() => {
    const el = document.activeElement;
    const r = el.getBoundingClientRect();
    const cs = getComputedStyle(el);
    return {
      id: el.id, tag: el.tagName, text: el.textContent.trim(), w: r.width, h: r.height,
      outline: cs.outlineStyle, outlineWidth: parseFloat(cs.outlineWidth), visible: el.matches(':focus-visible'),
    };
  });
}

/** base64url of UTF-8 text, as the page writes #s=… */
export function base64url(text) {
  return Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The sets of a fuzzy controller with every set shape (spec §8): a Gaussian
 *  at each end, a bell, a triangle and a trapezoid between. */
export const MIXED_SETS = [
  { label: 'NL', center: -1.2, width: 0.3 },
  { label: 'NS', shape: 'bell', center: -0.5, width: 0.2, slope: 2 },
  { label: 'Z', shape: 'triangle', a: -0.3, b: 0, c: 0.3 },
  { label: 'PS', shape: 'trapezoid', a: 0.2, b: 0.45, c: 0.7, d: 1 },
  { label: 'PL', center: 1.3, width: 0.3 },
];

/** Plays 40 steps, then two more with the Step button (real clicks), and
 *  returns robot `robot`'s heading error after each of those two: what its
 *  controller read at the second, e = eb and ė = (eb − ea)/dt, the point
 *  the heat map marks and the general rule viewer fires at. */
export async function twoSteps(page, robot) {
  await page.evaluate(() => window.playground.step(40));
  const ea = await page.evaluate((i) => window.playground.state().robots[i].e, robot);
  await page.click('#btn-step');
  const eb = await page.evaluate((i) => window.playground.state().robots[i].e, robot);
  await page.click('#btn-step');
  await nextFrames(page);
  return { ea, eb };
}

/** For the screenshot scripts (tests/e2e/shots-*.mjs, for the notes, not
 *  tests): serves `dist` (or the build), opens the page at 1280×800 and on a
 *  390×844 phone in turn and hands each to `shoot(page, name, log)` (`name`
 *  is 'desktop' or 'phone'); reports page errors; closes everything.
 * @param {string | undefined} dist
 * @param {(page: import('playwright-core').Page, name: string, log: any) => Promise<void>} shoot
 */
export async function shotsAtBothSizes(dist, shoot) {
  const server = await startServer(dist ? path.resolve(dist) : undefined);
  const browser = await launch();
  try {
    for (const [w, h, name] of [[1280, 800, 'desktop'], [390, 844, 'phone']]) {
      const { page, ctx, log } = await openPage(browser, server.url, { viewport: { width: w, height: h } });
      await shoot(page, name, log);
      if (log.errors.length || log.consoleErrors.length) console.error(name, log);
      await ctx.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
}

/** Types `text` into a field as a user would replace its value: click it,
 *  select all, type, then press `key` (Enter, Tab) if given.
 * @param {import('playwright-core').Page} page
 * @param {import('playwright-core').Locator} field
 * @param {string} text
 * @param {string | null} [key]
 */
export async function retype(page, field, text, key = null) {
  await field.scrollIntoViewIfNeeded();
  await field.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  if (key) await page.keyboard.press(key);
}
