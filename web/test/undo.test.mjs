// Unit tests of web/js/shared/undo.js (the scenario's undo/redo stack), without a
// browser: the stack's one tie to the document, the text field that has the
// focus, is passed in (`textFocus`).
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { UndoStack } from '../js/shared/undo.js';

/** A stack whose `apply` logs what it puts back; `focus.field` is the text
 *  field being typed in (null: none). */
function harness() {
  const applied = [];
  const focus = { field: null };
  let changes = 0;
  const stack = new UndoStack((doc, kind) => applied.push({ doc, kind }), () => { changes += 1; }, () => focus.field);
  return { stack, applied, focus, changes: () => changes };
}

const doc = (v) => ({ name: 'd', value: v });

describe('UndoStack', () => {
  it('starts empty: nothing to undo or redo, and undo/redo say so', () => {
    const { stack, applied, changes } = harness();
    assert.equal(stack.canUndo, false);
    assert.equal(stack.canRedo, false);
    assert.equal(stack.undo(), false);
    assert.equal(stack.redo(), false);
    assert.deepEqual(applied, []);
    assert.equal(changes(), 0);
  });

  it('undo puts `before` back and redo puts `after` back, with the kind recorded', () => {
    const { stack, applied } = harness();
    stack.record(doc(1), doc(2));
    stack.record(doc(2), doc(3), { kind: 'replace' });
    assert.equal(stack.undo(), true);
    assert.deepEqual(applied.at(-1), { doc: doc(2), kind: 'replace' });
    assert.equal(stack.undo(), true);
    assert.deepEqual(applied.at(-1), { doc: doc(1), kind: 'edit' });
    assert.equal(stack.canUndo, false);
    assert.equal(stack.undo(), false);
    assert.equal(stack.redo(), true);
    assert.deepEqual(applied.at(-1), { doc: doc(2), kind: 'edit' });
    assert.equal(stack.redo(), true);
    assert.deepEqual(applied.at(-1), { doc: doc(3), kind: 'replace' });
    assert.equal(stack.redo(), false);
    assert.equal(applied.length, 4);
  });

  it('an edit that changes nothing is not recorded and reports no change', () => {
    const { stack, changes } = harness();
    stack.record(doc(1), doc(1));
    assert.equal(stack.canUndo, false);
    assert.equal(changes(), 0);
  });

  it('keeps copies: changing the documents after recording, or what apply got, changes nothing', () => {
    const { stack, applied } = harness();
    const before = doc(1), after = doc(2);
    stack.record(before, after);
    before.value = 99;
    after.value = 98;
    stack.undo();
    assert.deepEqual(applied[0].doc, doc(1));
    applied[0].doc.value = 97;
    stack.redo();
    stack.undo();
    assert.deepEqual(applied[2].doc, doc(1));
  });

  it('a new edit drops what could be redone', () => {
    const { stack } = harness();
    stack.record(doc(1), doc(2));
    stack.undo();
    assert.equal(stack.canRedo, true);
    stack.record(doc(1), doc(5));
    assert.equal(stack.canRedo, false);
    assert.equal(stack.redo(), false);
  });

  it('a drag (transient edits) is one step until sealed', () => {
    const { stack, applied } = harness();
    stack.record(doc(1), doc(2), { transient: true });
    stack.record(doc(2), doc(3), { transient: true });
    stack.record(doc(3), doc(4), { transient: true });
    stack.seal();
    stack.record(doc(4), doc(5), { transient: true });
    stack.undo();
    assert.deepEqual(applied.at(-1).doc, doc(4));
    stack.undo();
    assert.deepEqual(applied.at(-1).doc, doc(1), 'the first drag undoes in one step');
    assert.equal(stack.canUndo, false);
    stack.redo();
    assert.deepEqual(applied.at(-1).doc, doc(4), 'and redoes to where it ended');
  });

  it('a drag that ends where it began leaves no entry', () => {
    const { stack } = harness();
    stack.record(doc(1), doc(2), { transient: true });
    stack.record(doc(2), doc(1), { transient: true });
    assert.equal(stack.canUndo, false);
  });

  it('a transient edit of another kind does not fold into the open drag', () => {
    const { stack, applied } = harness();
    stack.record(doc(1), doc(2), { transient: true });
    stack.record(doc(2), doc(3), { transient: true, kind: 'replace' });
    stack.undo();
    assert.deepEqual(applied.at(-1), { doc: doc(2), kind: 'replace' });
    stack.undo();
    assert.deepEqual(applied.at(-1), { doc: doc(1), kind: 'edit' });
  });

  it('edits without a focused text field are one step each', () => {
    const { stack } = harness();
    stack.record(doc(1), doc(2));
    stack.record(doc(2), doc(3));
    assert.equal(stack.undo(), true);
    assert.equal(stack.undo(), true);
    assert.equal(stack.undo(), false);
  });

  it('typing folds into one entry per text field; another field starts a new one', () => {
    const { stack, applied, focus } = harness();
    const a = { id: 'a' }, b = { id: 'b' };
    focus.field = a;
    stack.record(doc(1), doc(2));
    stack.record(doc(2), doc(3));
    focus.field = b;
    stack.record(doc(3), doc(4));
    stack.record(doc(4), doc(5));
    stack.undo();
    assert.deepEqual(applied.at(-1).doc, doc(3));
    stack.undo();
    assert.deepEqual(applied.at(-1).doc, doc(1));
    assert.equal(stack.canUndo, false);
  });

  it('a field sealed (its change or focusout) starts a new entry for the next keystroke', () => {
    const { stack, focus } = harness();
    focus.field = { id: 'a' };
    stack.record(doc(1), doc(2));
    stack.seal();
    stack.record(doc(2), doc(3));
    assert.equal(stack.undo(), true);
    assert.equal(stack.undo(), true);
    assert.equal(stack.canUndo, false);
  });

  it('a replacement never folds into typing, even with a text field focused', () => {
    const { stack, focus } = harness();
    focus.field = { id: 'a' };
    stack.record(doc(1), doc(2), { kind: 'replace' });
    stack.record(doc(2), doc(3), { kind: 'replace' });
    assert.equal(stack.undo(), true);
    assert.equal(stack.undo(), true);
    assert.equal(stack.canUndo, false);
  });

  it('is muted while it puts a document back: apply cannot record', () => {
    let stack;
    stack = new UndoStack((d) => stack.record(d, doc(42)), () => {}, () => null);
    stack.record(doc(1), doc(2));
    stack.undo();
    assert.equal(stack.canUndo, false, 'the record inside apply was ignored');
    assert.equal(stack.canRedo, true);
    assert.equal(stack.muted, false);
  });

  it('unmutes even when apply throws', () => {
    const stack = new UndoStack(() => { throw new Error('bad doc'); }, () => {}, () => null);
    stack.record(doc(1), doc(2));
    assert.throws(() => stack.undo(), /bad doc/);
    assert.equal(stack.muted, false);
  });

  it('a refused undo or redo keeps its entry, so nothing is lost and it can be tried again', () => {
    let refuse = true;
    const applied = [];
    const stack = new UndoStack((d) => { if (refuse) throw new Error('bad doc'); applied.push(d); }, () => {}, () => null);
    stack.record(doc(1), doc(2));
    assert.throws(() => stack.undo(), /bad doc/);
    assert.equal(stack.canUndo, true);
    assert.equal(stack.canRedo, false);
    refuse = false;
    assert.equal(stack.undo(), true);
    assert.deepEqual(applied, [doc(1)]);
    refuse = true;
    assert.throws(() => stack.redo(), /bad doc/);
    assert.equal(stack.canRedo, true);
    assert.equal(stack.canUndo, false);
    refuse = false;
    assert.equal(stack.redo(), true);
    assert.deepEqual(applied, [doc(1), doc(2)]);
  });

  it('keeps the last 200 steps', () => {
    const { stack, applied } = harness();
    for (let i = 0; i < 205; i += 1) stack.record(doc(i), doc(i + 1));
    let n = 0;
    while (stack.undo()) n += 1;
    assert.equal(n, 200);
    assert.deepEqual(applied.at(-1).doc, doc(5));
  });

  it('reports every change of what can be undone', () => {
    const { stack, changes } = harness();
    stack.record(doc(1), doc(2));
    assert.equal(changes(), 1);
    stack.undo();
    assert.equal(changes(), 2);
    stack.redo();
    assert.equal(changes(), 3);
    stack.undo();
    stack.undo(); // nothing left: no change
    assert.equal(changes(), 4);
  });

  it('a scope (a lesson) hides what came before until it is restored', () => {
    const { stack, applied } = harness();
    stack.record(doc(1), doc(2));
    stack.record(doc(2), doc(3));
    stack.undo();
    const saved = stack.openScope();
    assert.equal(stack.canUndo, false);
    assert.equal(stack.canRedo, false);
    stack.record(doc(10), doc(11));
    stack.clearScope();
    assert.equal(stack.canUndo, false);
    stack.record(doc(12), doc(13));
    stack.restoreScope(saved);
    assert.equal(stack.canRedo, true);
    stack.redo();
    assert.deepEqual(applied.at(-1).doc, doc(3));
    stack.undo();
    stack.undo();
    assert.deepEqual(applied.at(-1).doc, doc(1));
    assert.equal(stack.canUndo, false);
  });

  it('opening a scope seals the open drag', () => {
    const { stack } = harness();
    stack.record(doc(1), doc(2), { transient: true });
    const saved = stack.openScope();
    stack.restoreScope(saved);
    stack.record(doc(2), doc(3), { transient: true });
    assert.equal(stack.undo(), true);
    assert.equal(stack.undo(), true, 'the second drag is a step of its own');
  });

  it('syncButtons disables the buttons that have nothing to do', () => {
    const { stack } = harness();
    stack.syncButtons(); // no buttons bound: nothing to do, no error
    const undoButton = { disabled: false }, redoButton = { disabled: false };
    stack.buttons = { undoButton, redoButton };
    stack.syncButtons();
    assert.deepEqual([undoButton.disabled, redoButton.disabled], [true, true]);
    stack.record(doc(1), doc(2));
    stack.syncButtons();
    assert.deepEqual([undoButton.disabled, redoButton.disabled], [false, true]);
    stack.undo();
    stack.syncButtons();
    assert.deepEqual([undoButton.disabled, redoButton.disabled], [true, false]);
  });
});
