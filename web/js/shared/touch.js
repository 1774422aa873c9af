// @ts-check
// Touch on the canvases: a vertical swipe that starts on a canvas scrolls the
// page, as it does everywhere else (else a phone user whose thumb lands on a
// canvas is stuck), unless the touch starts on something the canvas drags.
//
// The canvases have `touch-action: pan-y` (style.css): the browser scrolls
// vertically and leaves horizontal drags to the page's pointer handlers. That
// is all the fuzzy editors need (their handles move sideways: centres,
// widths, consequents on the ω axis). The scene drags things in any
// direction, so there a touch that starts on an item (obstacle, handle,
// start, goal), or a second finger (pinch), cancels its touchstart, which
// keeps the browser from scrolling for the rest of that touch.

/**
 * Calls `claims(touchEvent)` on every touchstart of `canvas`; when it returns
 * true, the touch belongs to the canvas and does not scroll the page.
 * @param {HTMLCanvasElement} canvas
 * @param {(e: TouchEvent) => boolean} claims
 */
export function claimTouches(canvas, claims) {
  canvas.addEventListener('touchstart', (e) => {
    if (e.cancelable && claims(e)) e.preventDefault();
  }, { passive: false });
}
