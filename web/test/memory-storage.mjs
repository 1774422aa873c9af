// A localStorage of a Map, for the page's unit tests of what it saves
// (shared/persist.js, boot/first-frame.js): `map` is the Map itself.
export function memoryStorage(entries = {}) {
  const m = new Map(Object.entries(entries));
  return {
    map: m,
    getItem: (k) => (m.has(k) ? m.get(k) : null),
    setItem: (k, v) => { m.set(k, String(v)); },
    removeItem: (k) => { m.delete(k); },
  };
}
