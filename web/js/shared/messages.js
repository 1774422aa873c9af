// @ts-check
// Error messages with a subject. The core's validator names the field at
// fault ("obstacles[2].radius must be > 0, got -1"); when the whole document
// is at fault (not JSON, cut short, not an object) the field path is empty
// and the message starts with its verb: "is invalid: expected value at line
// 1 column 1". Shown after a title, that reads "notjson.json: is invalid: …",
// which does not say what is invalid, so the page supplies the subject.

/** `message` with `subject` in front when it has none ("is …", "must …", "expected …").
 * @param {string | null | undefined} message
 * @param {string} subject what the message is about ("the file", "it")
 * @returns {string}
 */
export function withSubject(message, subject) {
  const text = String(message ?? '').trim();
  // serde's syntax errors: the text is not JSON (or is cut short).
  // serde_path_to_error may still name the field it was reading ("name is
  // invalid: EOF while parsing a string"), but the fault is the text's.
  const syntax = /^(?:\S+ )?is invalid: ((?:EOF while|expected|trailing|key must|invalid escape|invalid number|invalid unicode|control character|lone leading|number out of range|recursion limit)[^]*\bline \d+ column \d+)$/.exec(text);
  if (syntax) return `${subject} is not valid JSON (${syntax[1]})`;
  if (/^(is|are|must|has|have|should|cannot|does|expected)\b/.test(text)) return `${subject} ${text}`;
  return text;
}
