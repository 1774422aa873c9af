// @ts-check
// Path-length histogram of a batch summary: one group of bars per bin, one bar
// per controller, on a canvas. Axes are labelled; the bins are the core's
// (summary.controllers[k].path_length_histogram), nothing is re-binned here.

import { fitCanvas } from '../dom.js';
import { COLORS, PALETTE } from '../theme.js';

function niceStep(raw) {
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

export function drawHistogram(canvas, summary) {
  const { w, h, dpr } = fitCanvas(canvas);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = PALETTE.plotBg;
  ctx.fillRect(0, 0, w, h);
  const pad = { l: 46, r: 10, t: 10, b: 36 };
  const pw = w - pad.l - pad.r, ph = h - pad.t - pad.b;
  ctx.font = '11px system-ui, sans-serif';
  ctx.fillStyle = PALETTE.inkMuted;
  if (!summary || !summary.controllers.length || pw < 20 || ph < 20) {
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText('Run a batch to see the path lengths of the reached episodes', w / 2, h / 2);
    return;
  }
  const ctls = summary.controllers;
  const h0 = ctls[0].path_length_histogram;
  const bins = h0.counts.length;
  const x0 = h0.min, x1 = h0.min + bins * h0.bin_width;
  const maxCount = Math.max(1, ...ctls.flatMap((c) => c.path_length_histogram.counts));
  const yStep = niceStep(maxCount / 5);
  const yMax = Math.max(yStep, Math.ceil(maxCount / yStep) * yStep);
  const X = (v) => pad.l + ((v - x0) / (x1 - x0)) * pw;
  const Y = (v) => pad.t + ph - (v / yMax) * ph;

  // Grid and y ticks.
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 1;
  for (let v = 0; v <= yMax + 1e-9; v += yStep) {
    const y = Math.round(Y(v)) + 0.5;
    ctx.strokeStyle = v === 0 ? PALETTE.gridAxis : PALETTE.gridMajor;
    ctx.beginPath(); ctx.moveTo(pad.l, y); ctx.lineTo(pad.l + pw, y); ctx.stroke();
    ctx.fillText(String(v), pad.l - 5, y);
  }
  // Bars.
  const bw = pw / bins;
  const gap = Math.min(2, bw * 0.15);
  const each = Math.max(1, (bw - gap) / ctls.length);
  ctls.forEach((c, j) => {
    ctx.fillStyle = COLORS[c.controller] || PALETTE.ink;
    c.path_length_histogram.counts.forEach((n, k) => {
      if (!n) return;
      const x = X(x0 + k * h0.bin_width) + gap / 2 + j * each;
      ctx.fillRect(x, Y(n), Math.max(1, each - 0.5), Y(0) - Y(n));
    });
  });
  // x ticks every 2 m.
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  ctx.fillStyle = PALETTE.inkMuted;
  ctx.strokeStyle = PALETTE.gridAxis;
  for (let v = x0; v <= x1 + 1e-9; v += 2) {
    const x = Math.round(X(v)) + 0.5;
    ctx.beginPath(); ctx.moveTo(x, pad.t + ph); ctx.lineTo(x, pad.t + ph + 4); ctx.stroke();
    ctx.fillText(String(v), x, pad.t + ph + 6);
  }
  // Axis labels.
  ctx.fillStyle = PALETTE.ink;
  ctx.fillText('path length [m] (reached episodes)', pad.l + pw / 2, h - 13);
  ctx.save();
  ctx.translate(11, pad.t + ph / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textBaseline = 'middle';
  ctx.fillText('episodes', 0, 0);
  ctx.restore();
}
