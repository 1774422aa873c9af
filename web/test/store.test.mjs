// The page's store (web/js/shared/store.js): update, subscribe with
// selectors, batch and publish, without a browser or a build.
import test from 'node:test';
import assert from 'node:assert/strict';
import { PageStore, initialView, select } from '../js/shared/store.js';

const fresh = () => new PageStore(initialView('paper-static'));

test('a subscriber hears of a change of its slice only, with the value before', () => {
  const store = fresh();
  const heard = [];
  store.subscribe(select.speed, (now, before) => heard.push(['speed', now, before]));
  store.subscribe(select.playing, (now, before) => heard.push(['playing', now, before]));
  store.setView({ speed: 8 });
  store.setView({ speed: 8 }); // the same value again: nobody hears
  store.setView({ playing: true });
  assert.deepEqual(heard, [['speed', 8, 4], ['playing', true, false]]);
});

test('update replaces the view, so a previous value stays as it was', () => {
  const store = fresh();
  const before = store.view;
  store.update((s) => ({ view: { overlays: { ...s.view.overlays, planner: false } } }));
  assert.equal(before.overlays.planner, true);
  assert.equal(store.view.overlays.planner, false);
  assert.equal(store.view.overlays.inflated, true);
  assert.notEqual(store.view, before);
});

test('setOverlays changes the overlays named and keeps the others', () => {
  const store = fresh();
  const curve = () => {};
  store.setOverlays({ curve });
  store.setOverlays({ inflated: false });
  assert.deepEqual(store.view.overlays, { planner: true, inflated: false, curve });
});

test('a misspelt view field is refused by name and changes nothing', () => {
  const store = fresh();
  const before = store.state;
  assert.throws(() => store.setView(/** @type {any} */ ({ sped: 2 })), /the view has no field “sped”/);
  assert.equal(store.state, before);
});

test('batch holds notifications back until the outermost batch ends, and each subscriber hears once', () => {
  const store = fresh();
  const heard = [];
  store.subscribe(select.explain, (v) => heard.push(['explain', v, store.view.selection]));
  store.subscribe(select.docVersion, (v) => heard.push(['version', v]));
  store.batch(() => {
    store.setView({ explain: 1 });
    store.batch(() => {
      store.setView({ explain: 2, selection: { kind: 'goal' } });
      store.publish();
    });
    assert.deepEqual(heard, [], 'nothing heard inside the batch');
  });
  // The subscriber saw the finished state (the selection set after its own field).
  assert.deepEqual(heard, [['explain', 2, { kind: 'goal' }], ['version', 1]]);
});

test('publish bumps the version even when the document is the same object', () => {
  const store = fresh();
  const doc = /** @type {any} */ ({ name: 'x' });
  store.update(() => ({ doc }));
  const versions = [];
  store.subscribe(select.docVersion, (v) => versions.push(v));
  store.publish();
  store.publish();
  assert.equal(store.doc, doc);
  assert.deepEqual(versions, [1, 2]);
});

test('a subscriber that throws is reported and does not stop the others; unsubscribe stops one', () => {
  const store = fresh();
  const heard = [];
  const errors = [];
  const log = console.error;
  console.error = (...a) => errors.push(a.join(' '));
  try {
    store.subscribe(select.speed, () => { throw new Error('boom'); });
    const stop = store.subscribe(select.speed, (v) => heard.push(v));
    store.setView({ speed: 2 });
    stop();
    store.setView({ speed: 1 });
  } finally {
    console.error = log;
  }
  assert.deepEqual(heard, [2]);
  assert.equal(errors.length, 2);
  assert.match(errors[0], /a store subscriber failed/);
});

test('a subscriber that changes the store again is heard by the others with the latest value', () => {
  const store = fresh();
  const heard = [];
  // Selecting an obstacle pauses (as a page component could): the second
  // subscriber must end on the latest state, once per change.
  store.subscribe(select.selection, (sel) => { if (sel) store.setView({ playing: false }); });
  store.subscribe(select.playing, (p) => heard.push(p));
  store.setView({ playing: true });
  store.setView({ selection: { kind: 'obstacle', index: 0 } });
  assert.deepEqual(heard, [true, false]);
  assert.equal(store.view.playing, false);
});
