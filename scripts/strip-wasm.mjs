// Removes the `name` and `producers` custom sections from the .wasm files in a
// directory (Trunk's staging dist; scripts/post-build.mjs, Trunk's post_build
// hook, calls stripDir).
//
// Why by hand: the function-name section is a third of the page's wasm, and
// the binaryen on these machines (108) corrupts wasm-bindgen's externref table
// whenever it rewrites a module, even for --strip-debug alone. Dropping whole
// custom sections leaves every other byte as the linker wrote it, so nothing
// can be renumbered. Custom sections carry no semantics; engines ignore them.
//
// Usage: node scripts/strip-wasm.mjs DIR   (default: $TRUNK_STAGING_DIR)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const DROP = new Set(['name', 'producers']);

/** Reads an unsigned LEB128 at `pos`; returns [value, next position]. */
function leb(buf, pos) {
  let value = 0;
  let shift = 0;
  for (;;) {
    const byte = buf[pos++];
    value += (byte & 0x7f) * 2 ** shift;
    if ((byte & 0x80) === 0) return [value, pos];
    shift += 7;
  }
}

function strip(buf) {
  if (buf.readUInt32LE(0) !== 0x6d736100) throw new Error('not a wasm module');
  const keep = [buf.subarray(0, 8)];
  let pos = 8;
  let dropped = 0;
  while (pos < buf.length) {
    const start = pos;
    const id = buf[pos++];
    const [size, body] = leb(buf, pos);
    const end = body + size;
    if (end > buf.length) throw new Error('truncated section');
    let drop = false;
    if (id === 0) {
      const [len, at] = leb(buf, body);
      drop = DROP.has(buf.subarray(at, at + len).toString('utf8'));
    }
    if (drop) dropped += end - start;
    else keep.push(buf.subarray(start, end));
    pos = end;
  }
  return [Buffer.concat(keep), dropped];
}

/** Strips every .wasm file directly in `dir`; logs what it removed. */
export function stripDir(dir) {
  for (const file of fs.readdirSync(dir)) {
    if (!file.endsWith('.wasm')) continue;
    const p = path.join(dir, file);
    const [out, dropped] = strip(fs.readFileSync(p));
    fs.writeFileSync(p, out);
    console.log(`strip-wasm: ${file}: removed ${dropped} bytes of name/producers sections, ${out.length} left`);
  }
}

// Run as a script (scripts/post-build.mjs imports stripDir instead).
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] || process.env.TRUNK_STAGING_DIR;
  if (!dir) {
    console.error('usage: node scripts/strip-wasm.mjs DIR');
    process.exit(2);
  }
  stripDir(dir);
}
