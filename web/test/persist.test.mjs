// Unit tests of web/js/shared/persist.js (the scenario in the URL hash and in
// localStorage), without a browser: the functions that read the page's hash
// and storage take a `{hash, storage}` of the test's own.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  STORAGE_KEY, CORRUPT_KEY, base64urlEncode, base64urlDecode, hashScenarioParam, hashFor,
  readStorage, writeStorage, keepUnreadable, loadInitial,
} from '../js/shared/persist.js';
import { memoryStorage } from './memory-storage.mjs';


/** A page whose storage is disabled: reading `storage` throws, as the
 *  browser's localStorage getter does then. */
const noStorage = (hash = '') => ({ hash, get storage() { throw new Error('SecurityError'); } });

/** The two wasm functions loadInitial uses: the validator accepts JSON
 *  objects with a string `name`. */
const wasm = {
  parseScenario(text) {
    const doc = JSON.parse(text);
    if (typeof doc?.name !== 'string') throw new Error('name: missing');
    return { ...doc, checked: true };
  },
  preset: (name) => ({ name, preset: true }),
};

describe('base64url', () => {
  const texts = ['', 'a', 'ab', 'abc', 'abcd', '{"name":"x"}', 'Grüße, ω ≥ 0 🚗', '\u0000\uffff', '?>>?~~~'];
  it('round-trips text of every length mod 3 and any Unicode', () => {
    for (const t of texts) assert.equal(base64urlDecode(base64urlEncode(t)), t, JSON.stringify(t));
  });

  it('round-trips text longer than one 32 KiB chunk', () => {
    const t = Array.from({ length: 50_000 }, (_, i) => String.fromCharCode(32 + (i * 7919) % 5000)).join('');
    assert.ok(new TextEncoder().encode(t).length > 0x8000 * 2);
    assert.equal(base64urlDecode(base64urlEncode(t)), t);
  });

  it('uses only the URL-safe alphabet and no padding', () => {
    for (const t of [...texts, '\u00fb\u00ff\u00fe', '>>>???']) assert.match(base64urlEncode(t), /^[A-Za-z0-9_-]*$/);
    assert.equal(base64urlEncode('>>>???'), 'Pj4-Pz8_');
    assert.equal(base64urlEncode('a'), 'YQ');
  });

  it('decodes unpadded and padding-free input of any valid length', () => {
    assert.equal(base64urlDecode('YQ'), 'a');
    assert.equal(base64urlDecode('YWI'), 'ab');
    assert.equal(base64urlDecode('YWJj'), 'abc');
    assert.equal(base64urlDecode('Pj4-Pz8_'), '>>>???');
  });

  it('refuses characters outside base64url, padding included', () => {
    for (const s of ['YQ==', 'Pj4+Pz8/', 'Y Q', 'YQ%3D', 'ä']) {
      assert.throws(() => base64urlDecode(s), /not valid base64url/, s);
    }
  });

  it('refuses an impossible length', () => {
    assert.throws(() => base64urlDecode('A'), /not valid base64url/);
    assert.throws(() => base64urlDecode('YWJjZ'), /not valid base64url/);
  });

  it('refuses bytes that are not UTF-8', () => {
    // 0xff 0xfe: never valid UTF-8.
    assert.throws(() => base64urlDecode('__4'), TypeError);
  });
});

describe('hashScenarioParam', () => {
  it('finds the s parameter', () => {
    assert.equal(hashScenarioParam('#s=abc'), 'abc');
    assert.equal(hashScenarioParam('s=abc'), 'abc');
    assert.equal(hashScenarioParam('#x=1&s=abc&y=2'), 'abc');
    assert.equal(hashScenarioParam('#s=a=b'), 'a=b', 'only the first = separates');
    assert.equal(hashScenarioParam('#s='), '', 'an empty scenario is still a scenario parameter');
    assert.equal(hashScenarioParam('#s=first&s=second'), 'first');
  });

  it('is null when the hash holds no scenario', () => {
    for (const h of ['', '#', '#s', '#=abc', '#ss=abc', '#x=1&y=2', '#S=abc']) assert.equal(hashScenarioParam(h), null, h);
  });

  it('reads back what hashFor wrote', () => {
    const json = '{"name":"ω & ü"}';
    const h = hashFor(json);
    assert.match(h, /^#s=[A-Za-z0-9_-]+$/);
    assert.equal(base64urlDecode(hashScenarioParam(h)), json);
  });
});

describe('storage', () => {
  it('writes and reads the scenario under its key', () => {
    const storage = memoryStorage();
    assert.equal(readStorage({ hash: '', storage }), null);
    assert.equal(writeStorage('{"a":1}', { hash: '', storage }), true);
    assert.equal(storage.map.get(STORAGE_KEY), '{"a":1}');
    assert.equal(readStorage({ hash: '', storage }), '{"a":1}');
  });

  it('a disabled storage reads as empty and refuses writes, without throwing', () => {
    assert.equal(readStorage(noStorage()), null);
    assert.equal(writeStorage('x', noStorage()), false);
    assert.doesNotThrow(() => keepUnreadable('x', noStorage()));
  });

  it('a full storage refuses the write', () => {
    const storage = { getItem: () => null, setItem: () => { throw new Error('QuotaExceededError'); } };
    assert.equal(writeStorage('x', { hash: '', storage }), false);
  });

  it('keepUnreadable moves the text aside, not over the scenario', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: 'kept' });
    keepUnreadable('broken', { hash: '', storage });
    assert.equal(storage.map.get(CORRUPT_KEY), 'broken');
    assert.equal(storage.map.get(STORAGE_KEY), 'kept');
  });
});

describe('loadInitial', () => {
  const good = '{"name":"from-link"}';
  const stored = '{"name":"from-storage"}';

  it('starts from the link first', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: stored });
    const r = loadInitial(wasm, 'basic', { hash: hashFor(good), storage });
    assert.deepEqual(r, { doc: { name: 'from-link', checked: true }, source: 'link', problems: [] });
  });

  it('decodes a percent-encoded link', () => {
    // Some apps escape every character they pass on: %65 is "e".
    const b = base64urlEncode(good);
    assert.equal(b[0], 'e');
    const r = loadInitial(wasm, 'basic', { hash: '#s=%65' + b.slice(1), storage: memoryStorage() });
    assert.deepEqual(r, { doc: { name: 'from-link', checked: true }, source: 'link', problems: [] });
  });

  it('then from storage, then the default preset', () => {
    const r = loadInitial(wasm, 'basic', { hash: '#other=1', storage: memoryStorage({ [STORAGE_KEY]: stored }) });
    assert.deepEqual(r, { doc: { name: 'from-storage', checked: true }, source: 'storage', problems: [] });
    const d = loadInitial(wasm, 'basic', { hash: '', storage: memoryStorage() });
    assert.deepEqual(d, { doc: { name: 'basic', preset: true }, source: 'default', problems: [] });
  });

  it('a link that is not base64url is a problem whose raw text is the hash; storage is next', () => {
    const hash = '#s=not+base64';
    const r = loadInitial(wasm, 'basic', { hash, storage: memoryStorage({ [STORAGE_KEY]: stored }) });
    assert.equal(r.source, 'storage');
    assert.equal(r.problems.length, 1);
    assert.equal(r.problems[0].source, 'link');
    assert.match(r.problems[0].error, /not valid base64url/);
    assert.equal(r.problems[0].raw, hash);
  });

  it('a link that decodes but does not validate keeps its decoded text', () => {
    const text = '{"nom":"x"}';
    const r = loadInitial(wasm, 'basic', { hash: hashFor(text), storage: memoryStorage() });
    assert.equal(r.source, 'default');
    assert.deepEqual(r.problems, [{ source: 'link', error: 'name: missing', raw: text }]);
  });

  it('an unreadable stored scenario is a problem, moved aside, and the preset is used', () => {
    const storage = memoryStorage({ [STORAGE_KEY]: '{broken' });
    const r = loadInitial(wasm, 'basic', { hash: '', storage });
    assert.equal(r.source, 'default');
    assert.equal(r.problems.length, 1);
    assert.equal(r.problems[0].source, 'storage');
    assert.equal(r.problems[0].raw, '{broken');
    assert.equal(storage.map.get(CORRUPT_KEY), '{broken');
  });

  it('a bad link and bad storage are both reported, in that order', () => {
    const r = loadInitial(wasm, 'basic', { hash: '#s=%%', storage: memoryStorage({ [STORAGE_KEY]: '[]' }) });
    assert.equal(r.source, 'default');
    assert.deepEqual(r.problems.map((p) => p.source), ['link', 'storage']);
  });

  it('a disabled storage falls through to the preset without a problem', () => {
    const r = loadInitial(wasm, 'basic', noStorage(''));
    assert.deepEqual(r, { doc: { name: 'basic', preset: true }, source: 'default', problems: [] });
  });
});
