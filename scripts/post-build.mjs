// Trunk's post_build hook (Trunk.toml): makes the staged build smaller and
// the first frame lighter, without changing what any code does.
//
//   node scripts/post-build.mjs [STAGING_DIR]   (default: $TRUNK_STAGING_DIR)
//
// 1. Lean and first-frame wasm. Trunk has built the whole façade
//    (crates/fuzzynav-web, default features). This builds it twice more,
//    binds each with wasm-bindgen and stages it: without the `lazy` feature
//    (batch mode and the other after-the-first-frame functions) as
//    fuzzynav-web-lean-<hash>.{js,_bg.wasm}, named by the boot script's
//    data-bindings/data-wasm; and with `first-frame-only` as
//    fuzzynav-web-first-<hash>.{js,_bg.wasm} (serialises only, no document
//    reader: the first frame of an unedited preset, web/js/boot/first-frame.js),
//    named by data-first-bindings/data-first-wasm. The whole module stays in
//    the build for what loads later, named by data-full-bindings/
//    data-full-wasm (web/js/wasm-full.js). Trunk's preload links of the
//    wasm go; a classic script at the end of <head>, js/boot/preload.js,
//    preloads the one main.js will choose. The same Rust
//    code is compiled with the same profile, so the functions the modules
//    share behave identically (traces stay bit-identical).
// 1b. TypeScript: wasm-bindgen's own .d.ts of the three modules (Trunk writes
//    the whole module's, web/index.html's data-typescript; step 1 the lean
//    and first-frame ones') are moved out of the build into
//    target/web-types/wasm.d.ts, wasm-lean.d.ts and wasm-first.d.ts, where
//    scripts/test.sh compares them with the copies the page's type check
//    reads (web/js/types/).
// 2. Custom sections: the `name` and `producers` sections are dropped from
//    every .wasm (scripts/strip-wasm.mjs; a third of the module's bytes).
// 2b. wasm-opt (binaryen 132 from tools/package.json, run under node), on by
//    by default (FUZZYNAV_WASM_OPT=0 skips it). Plain `-Oz`
//    made the module smaller raw but *larger* gzipped; the pass set below
//    (`-Oz` without inlining) measured on this round's modules: lean
//    154.6 → 149.7 KB gzipped, whole 280.7 → 273.8 KB, for ~15 s of CPU per
//    build. Its output passes every e2e suite, traces included (binaryen
//    108's broke wasm-bindgen's externref table).
// 3. JavaScript: esbuild (tools/package.json) bundles web/js, ES modules with
//    code splitting, minified. Entry points keep their paths: js/main.js,
//    js/boot/preload.js (a classic script), every js/**/*worker.js (a worker is started by URL) and every module
//    imported dynamically by a literal path. Dynamic imports stay dynamic, so
//    what main.js loads after the first frame still loads after it; modules
//    shared by several entries go to js/chunk-<hash>.js. The page's <link rel="modulepreload"> list is
//    rewritten to the bundles that contain the modules it named.
//    wasm-bindgen's glue and the CSS files are minified in place.
// 4. Subresource integrity: every integrity="…" in index.html is recomputed
//    for the file it names, since steps 1–3 change files Trunk had hashed.
//
// Switches (environment): FUZZYNAV_LEAN=0 skips step 1 (no lean and no
// first-frame module: the page boots on the whole one), FUZZYNAV_WASM_OPT=0
// step 2b, FUZZYNAV_BUNDLE=0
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
/** Where wasm-bindgen's declarations of the two modules go (step 1b). */
const TYPES_OUT = path.join(ROOT, 'target', 'web-types');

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

// ---- 1. lean and first-frame wasm -------------------------------------------

/** Builds crates/fuzzynav-web with `features` (after --no-default-features)
 *  into a target directory of its own, binds it with wasm-bindgen and stages
 *  it as fuzzynav-web-<label>-<hash>.{js,_bg.wasm}; returns the base name. */
function buildModule(label, features) {
  const release = (process.env.TRUNK_PROFILE ?? 'release') === 'release';
  // The profiles Trunk uses for the whole module (web/index.html's
  // data-cargo-profile-release="web"; dev for a debug build).
  const profile = release ? 'web' : 'dev';
  const out = execFileSync('cargo', [
    'build', '--profile', profile, '--target', 'wasm32-unknown-unknown', '-p', 'fuzzynav-web',
    '--no-default-features', ...(features.length ? ['--features', features.join(',')] : []),
    '--message-format=json-render-diagnostics',
    // A target directory of its own: a cdylib's file name carries no hash of
    // its features, so in Trunk's target directory the builds would
    // overwrite each other's .wasm and cargo would take one for the other.
    '--target-dir', path.join(ROOT, 'target', label),
  ], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 64 << 20 });
  let wasmFile = null;
  for (const line of out.split('\n')) {
    if (!line.startsWith('{')) continue;
    const msg = JSON.parse(line);
    if (msg.reason === 'compiler-artifact' && msg.target?.name?.replace(/-/g, '_') === 'fuzzynav_web') {
      wasmFile = msg.filenames.find((f) => f.endsWith('.wasm')) ?? wasmFile;
    }
  }
  if (!wasmFile) throw new Error(`cargo built no fuzzynav-web .wasm for the ${label} module`);
  const tmp = fs.mkdtempSync(path.join(STAGING, `.${label}-`));
  try {
    execFileSync('wasm-bindgen', ['--target', 'web', '--out-dir', tmp, '--out-name', label, wasmFile], { stdio: 'inherit' });
    fs.mkdirSync(TYPES_OUT, { recursive: true });
    fs.copyFileSync(path.join(tmp, `${label}.d.ts`), path.join(TYPES_OUT, `wasm-${label}.d.ts`));
    const wasmBytes = fs.readFileSync(path.join(tmp, `${label}_bg.wasm`));
    const jsText = fs.readFileSync(path.join(tmp, `${label}.js`));
    const base = `fuzzynav-web-${label}-${hash16(Buffer.concat([wasmBytes, jsText]))}`;
    fs.writeFileSync(path.join(STAGING, `${base}_bg.wasm`), wasmBytes);
    fs.writeFileSync(path.join(STAGING, `${base}.js`), jsText);
    say(`${label} module: ${base}_bg.wasm (${wasmBytes.length} bytes before stripping)`);
    return base;
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

function leanWasm() {
  if (process.env.FUZZYNAV_LEAN === '0') return say('FUZZYNAV_LEAN=0: the first frame loads the whole module');
  const fullJs = attrOf('fz-boot', 'data-bindings');
  const fullWasm = attrOf('fz-boot', 'data-wasm');
  if (!fullJs || !fullWasm) throw new Error('index.html has no <script id="fz-boot" data-bindings data-wasm> (Trunk.toml pattern_script)');
  const lean = buildModule('lean', []);
  const first = buildModule('first', ['first-frame-only']);
  const fullJsFile = fileOf(fullJs);
  const fullWasmFile = fileOf(fullWasm);
  // Trunk's preload links of the whole module go: which module the first
  // frame needs (the first-frame one or the lean one) is only known once
  // main.js has looked at the link and the saved scenario, and a preload of
  // the wrong one would be fetched for nothing before the first frame.
  html = html.replace(/<link rel="(?:module)?preload" href="[^"]*"[^>]*>/g, (tag) => (tag.includes(fullJsFile) || tag.includes(fullWasmFile) ? '' : tag));
  // The boot attributes now name the lean module (data-bindings/data-wasm)
  // and get two pairs of their own: the whole module and the first-frame one.
  html = html.split(fullJsFile).join(`${lean}.js`).split(fullWasmFile).join(`${lean}_bg.wasm`);
  html = html.replace(/(<script[^>]*\bid="fz-boot")/, `$1 data-full-bindings="${fullJs}" data-full-wasm="${fullWasm}" data-first-bindings="./${first}.js" data-first-wasm="./${first}_bg.wasm"`);
  // A classic script preloads the module main.js will choose
  // (web/js/boot/preload.js), so that its fetch starts during parsing. It
  // comes first after the CSP, so that it is the first file requested and
  // the wasm right after it: at the end of <head> it waited behind the
  // style sheets and scripts for one of HTTP/1.1's six connections, and the
  // wasm started 250 ms after Trunk's static preload used to (measured).
  const preload = `<script src="./js/boot/preload.js" data-first-wasm="./${first}_bg.wasm" data-first-bindings="./${first}.js" data-lean-wasm="./${lean}_bg.wasm" data-lean-bindings="./${lean}.js"></script>`;
  const csp = /(<meta http-equiv="Content-Security-Policy"[^>]*>)/;
  html = csp.test(html) ? html.replace(csp, `$1\n  ${preload}`) : html.replace('</head>', `${preload}\n</head>`);
  say(`boot: ${first} or ${lean}; later: ${fullWasmFile}`);
}

// ---- 1b. TypeScript declarations -----------------------------------------

/** Moves Trunk's .d.ts of the whole module out of the build (the page never
 *  loads them) to target/web-types/wasm.d.ts. */
function wholeTypes() {
  const fullJs = fileOf(attrOf('fz-boot', 'data-full-bindings') ?? attrOf('fz-boot', 'data-bindings') ?? '');
  const dts = fullJs.replace(/\.js$/, '.d.ts');
  for (const f of fs.readdirSync(STAGING).filter((n) => n.endsWith('.d.ts'))) {
    if (f === dts) {
      fs.mkdirSync(TYPES_OUT, { recursive: true });
      fs.copyFileSync(path.join(STAGING, f), path.join(TYPES_OUT, 'wasm.d.ts'));
    }
    fs.rmSync(path.join(STAGING, f));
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
  const sources = filesUnder(jsDir).filter((f) => f.endsWith('.js'));
  // Entry points keep their paths: main.js, workers (started by URL), and
  // every module imported dynamically by a literal path (loaded on demand;
  // as entries they stay at their own URLs, so what they resolve against
  // import.meta.url still resolves where it did).
  // boot/preload.js is a classic script of its own (post-build step 1).
  const entries = new Set([path.join(jsDir, 'main.js'), path.join(jsDir, 'boot', 'preload.js'), ...sources.filter((f) => /worker\.js$/.test(f))]);
  for (const f of sources) {
    for (const m of fs.readFileSync(f, 'utf8').matchAll(/\bimport\(\s*['"](\.\.?\/[^'"]+)['"]\s*\)/g)) {
      const target = path.resolve(path.dirname(f), m[1]);
      if (fs.existsSync(target)) entries.add(target);
    }
  }
  const outDir = path.join(STAGING, '.js-bundle');
  const result = await esbuild.build({
    entryPoints: [...entries],
    absWorkingDir: STAGING,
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
  // import.meta.url)) must end up in a file in its own directory.
  const bundled = (out) => path.join(jsDir, path.relative(outDir, path.resolve(STAGING, out)));
  for (const [out, info] of Object.entries(result.metafile.outputs)) {
    for (const input of Object.keys(info.inputs)) {
      const src = path.resolve(STAGING, input);
      if (!fs.readFileSync(src, 'utf8').includes('import.meta.url')) continue;
      if (path.dirname(src) !== path.dirname(bundled(out))) {
        throw new Error(`${path.relative(STAGING, src)} resolves URLs against import.meta.url but was bundled into ${path.relative(STAGING, bundled(out))}; import it from one entry in its own directory only`);
      }
    }
  }
  // Which bundle holds each source module, for the modulepreload list.
  const holder = new Map();
  const relOut = (out) => path.relative(STAGING, bundled(out)).split(path.sep).join('/');
  for (const [out, info] of Object.entries(result.metafile.outputs)) {
    for (const input of Object.keys(info.inputs)) holder.set(path.resolve(STAGING, input), relOut(out));
  }
  const staticDeps = new Map(Object.entries(result.metafile.outputs).map(([out, info]) => [
    relOut(out),
    info.imports.filter((i) => i.kind === 'import-statement').map((i) => relOut(i.path)),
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

  // wasm-bindgen's glue, minified in place (it is one self-contained ES
  // module; names it exports stay, the wasm imports are looked up by string).
  for (const f of fs.readdirSync(STAGING).filter((n) => n.endsWith('.js'))) {
    const p = path.join(STAGING, f);
    const code = fs.readFileSync(p, 'utf8');
    fs.writeFileSync(p, (await esbuild.transform(code, { loader: 'js', format: 'esm', minify: true, legalComments: 'none' })).code);
  }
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

// ---- 2b. wasm-opt ---------------------------------------------------------

function wasmOpt() {
  if (process.env.FUZZYNAV_WASM_OPT === '0') return say('FUZZYNAV_WASM_OPT=0: wasm-opt skipped');
  const bin = path.join(ROOT, 'tools', 'node_modules', 'binaryen', 'bin', 'wasm-opt');
  if (!fs.existsSync(bin)) return say('WARNING: binaryen is not installed (bash scripts/setup.sh): the wasm is not optimised, only heavier');
  const features = ['reference-types', 'bulk-memory', 'nontrapping-float-to-int', 'sign-ext', 'mutable-globals', 'multivalue'].map((f) => `--enable-${f}`);
  for (const f of fs.readdirSync(STAGING).filter((n) => n.endsWith('.wasm'))) {
    const p = path.join(STAGING, f);
    const before = fs.statSync(p).size;
    execFileSync(process.execPath, [bin, ...features, '-Oz', '--inlining-optimizing=0', '-fimfs=0', '-aimfs=0',
      '--one-caller-inline-max-function-size=0', '--strip-debug', '--strip-producers', p, '-o', p], { stdio: 'inherit' });
    say(`wasm-opt: ${f}: ${before} → ${fs.statSync(p).size} bytes`);
  }
}

leanWasm();
wholeTypes();
stripDir(STAGING);
wasmOpt();
await bundle();
integrity();
fs.writeFileSync(HTML, html);
