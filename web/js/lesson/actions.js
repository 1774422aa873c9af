// @ts-check
// The step's own action on the lesson card. A step asks for one thing; the
// card offers a button that does it, through the same paths the page's own
// controls use (App.play, App.edit, the batch panel's Run), so the student
// can act while looking at what the step is about instead of scrolling to a
// control far from it: a Play button for a play task, Run batch for a batch,
// "Set planner.mode to extent", nudges for an obstacle, a set or a
// consequent. The page's own controls keep working as well; the task is
// noticed the same way whichever was used.

import { h } from '../shared/dom.js';
import { fmt } from '../shared/number-format.js';
import { getPath } from './placeholders.js';

/** The page's field for a scenario path, for "Show the field".
 * @type {Record<string, string>} */
const FIELDS = {
  'planner.mode': 'in-mode',
  'planner.disc_radius': 'in-disc',
  'planner.safety_margin': 'in-margin',
  'robot.speed': 'in-speed',
  'robot.omega_max': 'in-omega',
  'robot.radius': 'in-robot-radius',
  dt: 'in-dt',
  t_max: 'in-tmax',
  'saturation.boundary': 'in-boundary',
};

/** Writes `v` at `path` in `doc` (a path checkTask found in the step's scene).
 * @param {Scenario} doc
 * @param {string[]} path
 * @param {unknown} v */
function putPath(doc, path, v) {
  /** @type {unknown} */
  let o = doc;
  for (const k of path.slice(0, -1)) o = /** @type {Record<string, unknown>} */ (o)[k];
  /** @type {Record<string, unknown>} */ (o)[path[path.length - 1]] = v;
}

/**
 * The buttons for `task` (a validated lesson task), and `sync()`, which
 * keeps their state (Play/Pause, Run batch while one runs) up to date.
 * `check(text)` is the lesson's checker of an `answer` task: it says
 * whether the typed text answers the question, and if not why.
 * @param {App} app
 * @param {import('./tasks.js').Task} task
 * @param {{check?: (text: string) => {ok: boolean, message: string}}} [hooks]
 * @returns {{nodes: HTMLElement[], sync: () => void}}
 */
export function taskActions(app, task, hooks = {}) {
  /** @param {string} text @param {() => void} onclick @param {Record<string, string>} [extra] */
  const btn = (text, onclick, extra = {}) => /** @type {HTMLButtonElement} */ (h('button', { type: 'button', class: 'lesson-action', text, onclick, ...extra }));
  const L = app.limits;
  let sync = () => {};
  /** @type {HTMLElement[]} */
  let nodes = [];
  switch (task.kind) {
    case 'play': {
      const play = btn('▶ Play', () => { if (app.playing) app.pause(); else app.play(); }, { 'aria-pressed': 'false', class: 'lesson-action primary' });
      sync = () => {
        const on = app.playing;
        const text = on ? '❚❚ Pause' : '▶ Play';
        if (play.textContent !== text) play.textContent = text;
        play.setAttribute('aria-pressed', String(on));
      };
      nodes = [play];
      break;
    }
    case 'run-batch': {
      const run = btn('Run batch', () => /** @type {HTMLButtonElement} */ (document.getElementById('batch-run'))?.click(), { class: 'lesson-action primary' });
      sync = () => {
        const real = /** @type {HTMLButtonElement} */ (document.getElementById('batch-run'));
        run.disabled = !real || real.disabled;
      };
      nodes = [run];
      break;
    }
    case 'explain':
      nodes = [btn(`Explain the ${task.controller} robot`, () => app.setExplain(Math.max(0, app.doc.controllers.indexOf(task.controller))))];
      break;
    case 'set-field': {
      const name = task.path.join('.');
      if (task.value !== undefined) {
        nodes.push(btn(`Set ${name} to ${task.value}`, () => app.edit((d) => putPath(d, task.path, task.value))));
      } else {
        /** @param {number} sign */
        const by = (sign) => app.edit((d) => {
          const v = getPath(d, task.path);
          if (typeof v === 'number') putPath(d, task.path, v + sign * task.change);
        });
        nodes.push(btn(`− ${fmt(task.change, 3)}`, () => by(-1), { title: `Lower ${name} by ${fmt(task.change, 3)}` }),
          btn(`+ ${fmt(task.change, 3)}`, () => by(1), { title: `Raise ${name} by ${fmt(task.change, 3)}` }));
      }
      const id = FIELDS[name];
      if (id) {
        nodes.push(btn('Show the field', () => {
          const el = document.getElementById(id);
          el?.scrollIntoView({ block: 'center', behavior: 'instant' });
          el?.focus({ preventScroll: true });
        }, { class: 'lesson-action link' }));
      }
      break;
    }
    case 'edit-set': {
      const f = task.field;
      /** @param {number} sign */
      const by = (sign) => app.edit((d) => {
        const set = /** @type {Record<string, any>} */ (d.fuzzy.sets[task.set]);
        set[f] = Number(set[f]) + sign * task.change;
      });
      const label = app.doc.fuzzy.sets[task.set]?.label ?? `set ${task.set}`;
      const [less, more] = f === 'width' ? ['Narrower', 'Wider'] : f === 'center' ? ['← Left', 'Right →'] : [`− ${f}`, `+ ${f}`];
      nodes = [
        btn(less, () => by(-1), { title: `${label}: ${f} − ${fmt(task.change, 3)} rad` }),
        btn(more, () => by(1), { title: `${label}: ${f} + ${fmt(task.change, 3)} rad` }),
      ];
      break;
    }
    case 'edit-consequent': {
      /** @param {boolean} away */
      const move = (away) => app.edit((d) => {
        for (const i of task.consequents) {
          const y = d.fuzzy.consequents[i];
          const s = y === 0 ? 1 : Math.sign(y);
          d.fuzzy.consequents[i] = Math.max(-L.max_omega, Math.min(L.max_omega, y + (away ? s : -s) * task.change));
        }
      });
      const which = task.consequents.map((i) => app.doc.fuzzy.sets[i]?.label ?? `y${i}`).join(', ');
      nodes = task.direction === 'in' ? [btn('Inwards (towards 0)', () => move(false), { title: `${which} ${fmt(task.change, 3)} rad/s towards 0` })]
        : task.direction === 'out' ? [btn('Outwards (away from 0)', () => move(true), { title: `${which} ${fmt(task.change, 3)} rad/s away from 0` })]
          : [btn('Towards 0', () => move(false)), btn('Away from 0', () => move(true))];
      break;
    }
    case 'move-obstacle': {
      const i = task.obstacle;
      // A little past the task's distance (a metre is not always exactly
      // reached in floating point), and at least half a metre, to be seen.
      const step = Math.max(0.5, task.distance * 1.5);
      /** @param {number} dx */
      const nudge = (dx) => {
        const fd = app.frame;
        app.edits.moveObstacleTo(i, fd.obs[2 * i] + dx, fd.obs[2 * i + 1]);
      };
      nodes = [
        btn(`← ${fmt(step, 2)} m`, () => nudge(-step), { title: `Move obstacle ${i} ${fmt(step, 2)} m to the left` }),
        btn(`${fmt(step, 2)} m →`, () => nudge(step), { title: `Move obstacle ${i} ${fmt(step, 2)} m to the right` }),
      ];
      break;
    }
    case 'answer': {
      // The student's answer, checked on the card: a wrong one is refused
      // with the lesson's message beside the field; a right one marks the
      // task done (the lesson controller notices it).
      const input = /** @type {HTMLInputElement} */ (h('input', {
        type: 'text', class: 'lesson-answer', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false',
        'aria-label': 'Your answer (a number)', placeholder: 'a number',
      }));
      const note = h('p', { class: 'lesson-answer-note', role: 'status', 'aria-live': 'polite' });
      const check = () => {
        const r = hooks.check ? hooks.check(input.value) : { ok: false, message: 'This answer cannot be checked here.' };
        note.textContent = r.ok ? '' : r.message;
        note.classList.toggle('refused', !r.ok);
        input.setAttribute('aria-invalid', String(!r.ok));
        // The card's text scrolls: bring the refusal into sight under the field.
        if (!r.ok) note.scrollIntoView({ block: 'nearest', behavior: 'instant' });
      };
      input.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); check(); } });
      nodes = [input, btn('Check', check, { class: 'lesson-action primary' }), note];
      break;
    }
    default:
      break;
  }
  sync();
  return { nodes, sync };
}
