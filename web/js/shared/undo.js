// @ts-check
// Undo and redo of scenario edits.
//
// Every change of the scenario document goes through App.commit (edits) or
// App.replaceDoc (preset, import, link, setScenario), and both report it here
// with the document before and after. An entry keeps both documents, so undo
// puts `before` back and redo puts `after` back, through the same two paths
// (an edit undoes as an edit, keeping the run where it can; a replacement
// undoes as a replacement, a fresh run at t = 0).
//
// A drag sends many transient edits, one per pointer move: they are folded
// into one entry, which stays open until the gesture ends (`seal`, called on
// pointerup/pointercancel and whenever the app persists after an edit), so a
// drag is one undo step. Likewise, typing in a field edits on every
// keystroke; those edits fold into one entry per field, sealed when the field
// commits its value (change) or loses focus. An edit that changes nothing (the validator's
// normalised document is equal) is not recorded.
//
// Keys: Ctrl+Z (⌘Z) undoes, Ctrl+Shift+Z and Ctrl+Y redo, except while the
// focus is in a text field, where the browser's own text undo is left alone.

const LIMIT = 200;

/** 'edit': through App.commit; 'replace': through App.replaceDoc.
 *  @typedef {'edit' | 'replace'} ChangeKind */
/**
 * One undo step. `source` is what its edits came from while it is `open`:
 * 'gesture' (a drag), the text field typed in, or null (a change of its own).
 * @typedef {object} UndoEntry
 * @property {ChangeKind} kind
 * @property {Scenario} before
 * @property {Scenario} after
 * @property {boolean} open
 * @property {'gesture' | Element | null} source
 */
/** The two stacks of a scope (openScope, restoreScope).
 *  @typedef {{done: UndoEntry[], undone: UndoEntry[]}} Scope */

/** Whether two documents are the same (as JSON).
 * @param {Scenario} a
 * @param {Scenario} b
 * @returns {boolean}
 */
function same(a, b) {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** Whether keyboard focus is somewhere the browser undoes text itself.
 * @param {EventTarget | null} target
 * @returns {boolean}
 */
function editsText(target) {
  if (!(target instanceof Element)) return false;
  if (target instanceof HTMLElement && target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement) return true;
  if (target instanceof HTMLInputElement) {
    return !['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'color', 'file', 'image'].includes(target.type);
  }
  return false;
}

/** The text field that has the keyboard focus, or null.
 * @returns {Element | null}
 */
function focusedTextField() {
  const focus = document.activeElement;
  return editsText(focus) ? focus : null;
}

export class UndoStack {
  /**
   * @param {(doc: Scenario, kind: ChangeKind) => void} apply puts a document back (kind 'edit' or
   *   'replace'); it must not call `record` (the stack is muted meanwhile).
   * @param {() => void} [onChange] called after every change of what can be undone.
   * @param {() => Element | null} [textFocus] the text field being typed in,
   *   whose edits fold into one entry; the page's focused field by default
   *   (the unit tests, which have no document, pass their own).
   */
  constructor(apply, onChange = () => {}, textFocus = focusedTextField) {
    this.apply = apply;
    this.onChange = onChange;
    this.textFocus = textFocus;
    /** @type {UndoEntry[]} */
    this.done = [];
    /** @type {UndoEntry[]} */
    this.undone = [];
    this.muted = false;
  }

  get canUndo() { return this.done.length > 0; }
  get canRedo() { return this.undone.length > 0; }

  /** Records a change from `before` to `after`. Transient changes extend the
   *  open entry of the same kind (a drag) instead of starting a new one.
   * @param {Scenario} before
   * @param {Scenario} after
   * @param {{kind?: ChangeKind, transient?: boolean}} [options]
   */
  record(before, after, { kind = 'edit', transient = false } = {}) {
    if (this.muted) return;
    const top = this.done[this.done.length - 1];
    const source = transient ? 'gesture' : kind === 'edit' ? this.textFocus() : null;
    if (source && top && top.open && top.kind === kind && top.source === source) {
      top.after = structuredClone(after);
      if (same(top.before, top.after)) this.done.pop();
    } else {
      this.seal();
      if (same(before, after)) return;
      this.done.push({ kind, before: structuredClone(before), after: structuredClone(after), open: source !== null, source });
      if (this.done.length > LIMIT) this.done.shift();
    }
    this.undone = [];
    this.onChange();
  }

  /** Starts a scope of its own (a lesson): hands back the stacks as they
   *  are and leaves both empty, so undo cannot reach what came before.
   *  `restoreScope` puts them back.
   * @returns {Scope}
   */
  openScope() {
    this.seal();
    const saved = { done: this.done, undone: this.undone };
    this.done = [];
    this.undone = [];
    this.onChange();
    return saved;
  }

  /** Empties the current scope (a lesson step set up afresh). */
  clearScope() {
    this.done = [];
    this.undone = [];
    this.onChange();
  }

  /** Ends a scope: the stacks `openScope` handed back replace this scope's.
   * @param {Scope} saved
   */
  restoreScope(saved) {
    this.done = saved.done;
    this.undone = saved.undone;
    this.onChange();
  }

  /** Ends the open gesture, if any: the next edit starts a new entry. */
  seal() {
    const top = this.done[this.done.length - 1];
    if (top) top.open = false;
  }

  /** Takes back the last change. Returns whether there was one. */
  undo() {
    return this.move(this.done, this.undone, 'before');
  }

  /** Puts back the last change taken back. Returns whether there was one. */
  redo() {
    return this.move(this.undone, this.done, 'after');
  }

  /** Moves the top entry of `from` to `to`, putting its `side` document
   *  back; should that throw, the entry stays on `from` (put).
   * @param {UndoEntry[]} from
   * @param {UndoEntry[]} to
   * @param {'before' | 'after'} side */
  move(from, to, side) {
    this.seal();
    const e = from.pop();
    if (!e) return false;
    this.put(e[side], e.kind, () => from.push(e));
    to.push(e);
    this.onChange();
    return true;
  }

  /** Puts `doc` back through `apply`. Should `apply` throw (a document the
   *  page can no longer load), `keep` puts the entry back where it was
   *  taken from before the error goes on to the caller: nothing the user
   *  made is lost, and the same undo can be tried again.
   * @param {Scenario} doc
   * @param {ChangeKind} kind
   * @param {() => void} keep
   */
  put(doc, kind, keep) {
    this.muted = true;
    try {
      this.apply(structuredClone(doc), kind);
    } catch (err) {
      keep();
      throw err;
    } finally {
      this.muted = false;
    }
  }

  /** Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y on the document, the two buttons, and
   *  sealing at the end of every pointer gesture. */
  /** @param {{undoButton?: HTMLButtonElement, redoButton?: HTMLButtonElement}} [buttons] */
  bind({ undoButton, redoButton } = {}) {
    this.buttons = { undoButton, redoButton };
    undoButton?.addEventListener('click', () => this.undo());
    redoButton?.addEventListener('click', () => this.redo());
    document.addEventListener('keydown', (ev) => {
      if (!(ev.ctrlKey || ev.metaKey) || ev.altKey || editsText(ev.target)) return;
      const key = ev.key.toLowerCase();
      if (key === 'z' && !ev.shiftKey) { ev.preventDefault(); this.undo(); }
      else if ((key === 'z' && ev.shiftKey) || (key === 'y' && !ev.shiftKey)) { ev.preventDefault(); this.redo(); }
    });
    for (const type of ['pointerup', 'pointercancel']) window.addEventListener(type, () => this.seal(), true);
    // Bubbling, so that a field's own change handler (its final edit) runs first.
    for (const type of ['change', 'focusout']) window.addEventListener(type, () => this.seal());
    this.syncButtons();
  }

  syncButtons() {
    const { undoButton, redoButton } = this.buttons || {};
    if (undoButton) undoButton.disabled = !this.canUndo;
    if (redoButton) redoButton.disabled = !this.canRedo;
  }
}
