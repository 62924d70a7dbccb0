// The page's start-up on its Performance timeline (docs/automation.md, "Start-up marks"): a mark
// at each step, in order, and the measure "inkbetween-ready" from navigation to ready, so a
// benchmark or the DevTools performance panel sees where the time went.
export const STARTUP_STEPS = Object.freeze(['early', 'modules', 'core', 'autosave-read', 'gl', 'panels', 'autosave', 'first-frame']);

/// Marks `inkbetween-<step>` now.
export function markStartup(step) { performance.mark(`inkbetween-${step}`); }

/// The measure "inkbetween-ready": from the navigation's start (time 0) to now.
export function measureReady() { return performance.measure('inkbetween-ready', { start: 0, end: performance.now() }); }

