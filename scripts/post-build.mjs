// Trunk's post_build hook (Trunk.toml): makes the staged build smaller and
// the first frame lighter, without changing what any code does.
//
//   node scripts/post-build.mjs [STAGING_DIR]   (default: $TRUNK_STAGING_DIR)
//
// 1. Lean first-frame wasm. Trunk has built the whole façade
//    (crates/fuzzynav-web, default features). This builds it again without
//    the `lazy` feature (batch mode and the other after-the-first-frame
//    functions), binds it with wasm-bindgen, stages it as
//    fuzzynav-web-lean-<hash>.{js,_bg.wasm} and points the page at it: the
//    boot script's data-bindings/data-wasm and Trunk's preload links. The
//    whole module stays in the build for what loads later, named by the boot
//    script's data-full-bindings/data-full-wasm (web/js/wasm-full.js).
//    The same Rust code is compiled with the same profile, so the functions
//    both modules have behave identically (traces stay bit-identical).
// 2. Custom sections: the `name` and `producers` sections are dropped from
//    every .wasm (scripts/strip-wasm.mjs; a third of the module's bytes).
// 3. JavaScript: esbuild (tools/package.json) bundles web/js from js/main.js
//    and every js/**/*worker.js (a worker is started by URL, so it must stay
//    an entry point of its own), ES modules with code splitting, minified.
//    Dynamic imports stay dynamic, so what main.js loads after the first
//    frame still loads after it; modules shared by several entries go to
//    js/chunk-<hash>.js. The page's <link rel="modulepreload"> list is
//    rewritten to the bundles that contain the modules it named.
//    CSS files are minified in place.
// 4. Subresource integrity: every integrity="…" in index.html is recomputed
//    for the file it names, since steps 1–3 change files Trunk had hashed.
//
// Switches (environment): FUZZYNAV_LEAN=0 skips step 1, FUZZYNAV_BUNDLE=0
// skips step 3 (readable JavaScript for debugging). Without the npm tools
// (bash scripts/setup.sh installs them into tools/node_modules) step 3 is
// skipped with a warning: the page works, only heavier.
//
// The page's CSP is untouched: bundles are files from 'self', no inline
// script is added.
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { stripDir } from './strip-wasm.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const STAGING = path.resolve(process.argv[2] || process.env.TRUNK_STAGING_DIR || '');
const HTML = path.join(STAGING, 'index.html');
const say = (msg) => console.log(`post-build: ${msg}`);

if (!process.argv[2] && !process.env.TRUNK_STAGING_DIR) {
  console.error('usage: node scripts/post-build.mjs STAGING_DIR');
  process.exit(2);
}
let html = fs.readFileSync(HTML, 'utf8');

/** Value of attribute `name` in the tag with id `id`. */
function attrOf(id, name) {
  const tag = html.match(new RegExp(`<[^>]*\\bid="${id}"[^>]*>`));
  const m = tag && tag[0].match(new RegExp(`\\b${name}="([^"]*)"`));
  return m ? m[1] : null;
}

/** File name of a staged URL as the page writes it (public_url "./"). */
const fileOf = (href) => decodeURIComponent(href.replace(/^\.?\//, '').split(/[?#]/)[0]);

const hash16 = (buf) => crypto.createHash('sha256').update(buf).digest('hex').slice(0, 16);

// ---- 1. lean first-frame wasm ---------------------------------------------

function leanWasm() {
  if (process.env.FUZZYNAV_LEAN === '0') return say('FUZZYNAV_LEAN=0: the first frame loads the whole module');
  const fullJs = attrOf('fz-boot', 'data-bindings');
  const fullWasm = attrOf('fz-boot', 'data-wasm');
  if (!fullJs || !fullWasm) throw new Error('index.html has no <script id="fz-boot" data-bindings data-wasm> (Trunk.toml pattern_script)');
  const release = (process.env.TRUNK_PROFILE ?? 'release') === 'release';
  // The profiles Trunk uses for the whole module (web/index.html's
  // data-cargo-profile-release="web"; dev for a debug build).
  const profile = release ? 'web' : 'dev';
  const out = execFileSync('cargo', [
    'build', '--profile', profile, '--target', 'wasm32-unknown-unknown', '-p', 'fuzzynav-web',
    '--no-default-features', '--message-format=json-render-diagnostics',
  ], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 64 << 20 });
  let wasmFile = null;
  for (const line of out.split('\n')) {
    if (!line.startsWith('{')) continue;
    const msg = JSON.parse(line);
    if (msg.reason === 'compiler-artifact' && msg.target?.name === 'fuzzynav-web') {
      wasmFile = msg.filenames.find((f) => f.endsWith('.wasm')) ?? wasmFile;
    }
  }
  if (!wasmFile) throw new Error('cargo built no fuzzynav-web .wasm for the lean module');
  const tmp = fs.mkdtempSync(path.join(STAGING, '.lean-'));
  try {
    execFileSync('wasm-bindgen', ['--target', 'web', '--no-typescript', '--out-dir', tmp, '--out-name', 'lean', wasmFile], { stdio: 'inherit' });
    const wasmBytes = fs.readFileSync(path.join(tmp, 'lean_bg.wasm'));
    const jsText = fs.readFileSync(path.join(tmp, 'lean.js'));
    const base = `fuzzynav-web-lean-${hash16(Buffer.concat([wasmBytes, jsText]))}`;
    fs.writeFileSync(path.join(STAGING, `${base}_bg.wasm`), wasmBytes);
    fs.writeFileSync(path.join(STAGING, `${base}.js`), jsText);
    // Every reference to the whole module (boot attributes, Trunk's preload
    // links) now names the lean one; the whole one gets attributes of its own.
    const fullJsFile = fileOf(fullJs);
    const fullWasmFile = fileOf(fullWasm);
    html = html.split(fullJsFile).join(`${base}.js`).split(fullWasmFile).join(`${base}_bg.wasm`);
    html = html.replace(/(<script[^>]*\bid="fz-boot")/, `$1 data-full-bindings="${fullJs}" data-full-wasm="${fullWasm}"`);
    say(`first frame: ${base}_bg.wasm (${wasmBytes.length} bytes before stripping); later: ${fullWasmFile}`);
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

// ---- 3. JavaScript and CSS -----------------------------------------------

function loadEsbuild() {
  try {
    return createRequire(path.join(ROOT, 'tools', 'package.json'))('esbuild');
  } catch {
    return null;
  }
}

function filesUnder(dir) {
  const out = [];
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) out.push(...filesUnder(p));
    else out.push(p);
  }
  return out;
}

async function bundle() {
  if (process.env.FUZZYNAV_BUNDLE === '0') return say('FUZZYNAV_BUNDLE=0: JavaScript left as written');
  const esbuild = loadEsbuild();
  if (!esbuild) {
    return say('WARNING: esbuild is not installed (bash scripts/setup.sh installs tools/); JavaScript and CSS left unminified');
  }
  const jsDir = path.join(STAGING, 'js');
  const entries = [path.join(jsDir, 'main.js'), ...filesUnder(jsDir).filter((f) => /worker\.js$/.test(f))];
  const outDir = path.join(STAGING, '.js-bundle');
  const result = await esbuild.build({
    entryPoints: entries,
    outbase: jsDir,
    outdir: outDir,
    bundle: true,
    splitting: true,
    format: 'esm',
    target: 'es2022',
    minify: true,
    metafile: true,
    chunkNames: 'chunk-[hash]',
    logLevel: 'warning',
    legalComments: 'none',
  });
  // A module that resolves a URL against its own location (new URL('./x',
  // import.meta.url)) must stay where it was; in a shared chunk it would not.
  for (const [out, info] of Object.entries(result.metafile.outputs)) {
    if (info.entryPoint || !out.endsWith('.js')) continue;
    if (fs.readFileSync(out, 'utf8').includes('import.meta.url')) {
      throw new Error(`${path.basename(out)} (modules ${Object.keys(info.inputs).join(', ')}) resolves a URL against import.meta.url from a shared chunk; import such a module from one entry only`);
    }
  }
  // Which bundle holds each source module, for the modulepreload list.
  const holder = new Map();
  const relOut = (out) => path.relative(STAGING, path.resolve(ROOT, out)).split(path.sep).join('/');
  for (const [out, info] of Object.entries(result.metafile.outputs)) {
    for (const input of Object.keys(info.inputs)) holder.set(path.resolve(ROOT, input), relOut(out).replace(/^\.js-bundle\//, 'js/'));
  }
  const staticDeps = new Map(Object.entries(result.metafile.outputs).map(([out, info]) => [
    relOut(out).replace(/^\.js-bundle\//, 'js/'),
    info.imports.filter((i) => i.kind === 'import-statement').map((i) => relOut(i.path).replace(/^\.js-bundle\//, 'js/')),
  ]));
  const before = filesUnder(jsDir).reduce((t, f) => t + fs.statSync(f).size, 0);
  fs.rmSync(jsDir, { recursive: true });
  fs.renameSync(outDir, jsDir);
  const after = filesUnder(jsDir).reduce((t, f) => t + fs.statSync(f).size, 0);

  // <link rel="modulepreload" href="js/…">: each named module becomes the
  // bundle that holds it, plus that bundle's static imports; duplicates go.
  const seen = new Set();
  html = html.replace(/[ \t]*<link rel="modulepreload" href="(js\/[^"]+)">\n?/g, (tag, href) => {
    const bundleFile = holder.get(path.join(jsDir, href.slice(3)));
    if (!bundleFile) return '';
    const want = [bundleFile];
    for (let i = 0; i < want.length; i += 1) for (const d of staticDeps.get(want[i]) ?? []) if (!want.includes(d)) want.push(d);
    const indent = tag.match(/^[ \t]*/)[0];
    return want.filter((f) => !seen.has(f) && seen.add(f)).map((f) => `${indent}<link rel="modulepreload" href="${f}">\n`).join('');
  });
  say(`JavaScript bundled and minified: ${before} → ${after} bytes in ${filesUnder(jsDir).length} files`);

  for (const f of fs.readdirSync(STAGING).filter((n) => n.endsWith('.css'))) {
    const p = path.join(STAGING, f);
    const css = fs.readFileSync(p, 'utf8');
    const min = (await esbuild.transform(css, { loader: 'css', minify: true, legalComments: 'none' })).code;
    fs.writeFileSync(p, min);
  }
}

// ---- 4. integrity --------------------------------------------------------

function integrity() {
  html = html.replace(/<(link|script)\b[^>]*>/g, (tag) => {
    const sri = tag.match(/\bintegrity="(sha256|sha384|sha512)-[^"]*"/);
    const ref = tag.match(/\b(?:href|src)="([^"]+)"/);
    if (!sri || !ref) return tag;
    const file = path.join(STAGING, fileOf(ref[1]));
    if (!fs.existsSync(file)) return tag;
    const digest = crypto.createHash(sri[1]).update(fs.readFileSync(file)).digest('base64');
    return tag.replace(sri[0], `integrity="${sri[1]}-${digest}"`);
  });
}

leanWasm();
stripDir(STAGING);
await bundle();
integrity();
fs.writeFileSync(HTML, html);
