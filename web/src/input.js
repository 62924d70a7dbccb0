// Wires the canvas's Pointer Events, wheel and the space bar to a PointerRouter. The router's
// queued records are handed to the core once per animation frame (see main.js).
import { PointerRouter } from './pointer_router.js';
import { wheelZoomFactor } from './view.js';

/// `penMode` = {penMode, penSeen} as remembered (pen_mode.js).
export function attachInput(canvas, view, requestFrame, penMode) {
  canvas.style.touchAction = 'none';
  const router = new PointerRouter(view, penMode);
  let rect = canvas.getBoundingClientRect();
  const at = (e) => ({ x: e.clientX - rect.left, y: e.clientY - rect.top });

  const on = (type, handler) => canvas.addEventListener(type, (e) => {
    rect = canvas.getBoundingClientRect();
    const what = handler(e);
    if (what !== 'ignored') {
      e.preventDefault();
      requestFrame();
    }
  });
  on('pointerdown', (e) => {
    const what = router.down(e, at);
    if (what !== 'ignored') canvas.setPointerCapture?.(e.pointerId);
    return what;
  });
  on('pointermove', (e) => router.move(e, at));
  on('pointerup', (e) => router.up(e, at));
  on('pointercancel', (e) => router.cancel(e, at));
  canvas.addEventListener('lostpointercapture', (e) => {
    if (router.stroke && router.stroke.id === e.pointerId) { router.cancel(e, at); requestFrame(); }
  });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());

  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    rect = canvas.getBoundingClientRect();
    const p = at(e);
    if (e.shiftKey && !e.ctrlKey) view.pan(-e.deltaY, -e.deltaX);
    else view.zoomAbout(p.x, p.y, wheelZoomFactor(e));
  }, { passive: false });

  const editable = (t) => t && (t.isContentEditable || /^(INPUT|TEXTAREA|SELECT)$/.test(t.tagName));
  // Held keys: Space pans, R (or Shift+Space) turns the paper while a pointer drags.
  const showHeld = () => {
    canvas.classList.toggle('panning', router.spaceHeld && !router.rotateHeld);
    canvas.classList.toggle('rotating', router.rotateHeld);
  };
  window.addEventListener('keydown', (e) => {
    if (editable(e.target)) return;
    if (e.code === 'Space') {
      router.spaceHeld = true;
      e.preventDefault();
    } else if (e.code === 'KeyR' && !(e.ctrlKey || e.metaKey || e.altKey)) {
      router.rotateHeld = true;
    }
    showHeld();
  });
  window.addEventListener('keyup', (e) => {
    if (e.code === 'Space') router.spaceHeld = false;
    if (e.code === 'KeyR') router.rotateHeld = false;
    showHeld();
  });
  window.addEventListener('blur', () => { router.spaceHeld = false; router.rotateHeld = false; showHeld(); });
  return router;
}
