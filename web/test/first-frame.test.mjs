// Unit tests of web/js/boot/first-frame.js's choice of the first-frame
// module and of persist.js's note of the preset the saved scenario is,
// without a browser (a `{hash, storage}` of the test's own, as in
// persist.test.mjs). The boot itself is tests/e2e/first-frame.test.mjs's.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { STORAGE_KEY, PRESET_KEY, DEFAULT_PRESET, writePresetMark, readPresetMark } from '../js/shared/persist.js';
import { firstFrameStart, jsonEqual, confirmStart } from '../js/boot/first-frame.js';
import { memoryStorage } from './memory-storage.mjs';


const noStorage = (hash = '') => ({ hash, get storage() { throw new Error('SecurityError'); } });

describe('which module the page boots on', () => {
  it('a first visit (no hash, nothing saved) starts on the default preset', () => {
    assert.deepEqual(firstFrameStart({ hash: '', storage: memoryStorage() }), { preset: DEFAULT_PRESET, stored: null });
    assert.deepEqual(firstFrameStart({ hash: '#', storage: memoryStorage() }), { preset: DEFAULT_PRESET, stored: null });
    // A storage that cannot be read holds nothing (readStorage), as boot/preload.js has it.
    assert.deepEqual(firstFrameStart(noStorage()), { preset: DEFAULT_PRESET, stored: null });
  });

  it('any hash (a link, a lesson, a time) boots on the lean module', () => {
    for (const hash of ['#s=e30', '#lesson=2', '#t=3', '#x']) {
      assert.equal(firstFrameStart({ hash, storage: memoryStorage() }), null, hash);
    }
  });

  it('a saved scenario starts on the first-frame module only when noted as a preset', () => {
    const saved = '{"name":"gap"}';
    assert.equal(firstFrameStart({ hash: '', storage: memoryStorage({ [STORAGE_KEY]: saved }) }), null);
    assert.deepEqual(
      firstFrameStart({ hash: '', storage: memoryStorage({ [STORAGE_KEY]: saved, [PRESET_KEY]: 'gap' }) }),
      { preset: 'gap', stored: saved },
    );
  });

  it('the note follows each save: a preset is named, anything else removes it', () => {
    const storage = memoryStorage();
    writePresetMark('gap', { hash: '', storage });
    assert.equal(readPresetMark({ hash: '', storage }), 'gap');
    writePresetMark(null, { hash: '', storage });
    assert.equal(readPresetMark({ hash: '', storage }), null);
    assert.equal(storage.map.has(PRESET_KEY), false);
    // A disabled storage neither throws nor notes anything.
    writePresetMark('gap', noStorage());
    assert.equal(readPresetMark(noStorage()), null);
  });
});

describe('confirming the start once the first-frame module is in', () => {
  /** The first-frame module's two functions confirmStart uses. */
  const first = {
    preset(name) {
      if (name !== 'gap') throw new Error(`unknown preset "${name}"`);
      return { name: 'gap', dt: 0.1, goal: { x: 1, y: 2 } };
    },
    Sim: { fromPreset: (name) => ({ name, scenario: () => first.preset(name) }) },
  };

  it('the saved scenario must be the preset itself (keys in any order)', () => {
    const ok = confirmStart(first, { preset: 'gap', stored: '{"goal":{"y":2,"x":1},"dt":0.1,"name":"gap"}' });
    assert.equal(ok.source, 'storage');
    assert.deepEqual(ok.doc, first.preset('gap'));
    assert.equal(ok.sim.name, 'gap');
    assert.equal(confirmStart(first, { preset: 'gap', stored: '{"goal":{"y":2,"x":1},"dt":0.2,"name":"gap"}' }), null);
    assert.equal(confirmStart(first, { preset: 'gap', stored: 'not json' }), null);
    assert.equal(confirmStart(first, { preset: 'nope', stored: '{}' }), null);
    assert.equal(confirmStart(first, { preset: 'gap', stored: null }).source, 'default');
  });

  it('jsonEqual compares JSON values structurally', () => {
    assert.equal(jsonEqual({ a: [1, { b: null }] }, { a: [1, { b: null }] }), true);
    assert.equal(jsonEqual({ a: [1, 2] }, { a: [2, 1] }), false);
    assert.equal(jsonEqual({ a: 1 }, { a: 1, b: 2 }), false);
    assert.equal(jsonEqual({ a: undefined }, { b: undefined }), false);
    assert.equal(jsonEqual([1], { 0: 1 }), false);
    assert.equal(jsonEqual(null, {}), false);
  });
});
