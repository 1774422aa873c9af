// What the lesson unit tests share (no tests of its own).
import assert from 'node:assert/strict';
import { parseLesson } from '../js/lesson/validate.js';

/** `refuses(input, path, pattern)` for `env`: asserts that parsing `input`
 *  throws a one-line message starting with `path: ` (and matching `pattern`). */
export function refuser(env) {
  return (input, path, pattern) => {
    assert.throws(() => parseLesson(input, env), (err) => {
      assert.ok(err instanceof Error);
      assert.ok(err.message.startsWith(`${path}: `), `"${err.message}" starts with "${path}: "`);
      assert.ok(!err.message.includes('\n'), 'one line');
      if (pattern) assert.match(err.message, pattern);
      return true;
    });
  };
}
