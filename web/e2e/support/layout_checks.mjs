// Measurements of the studio's layout in the page, shared by the layout*.test.mjs files: the
// paper's share of the screen, controls too small for a finger, things cut off at the window's
// edge, and the text contrast of the chrome.
import fs from 'node:fs';

export const SHOTS = process.env.INK_SHOTS ?? '/tmp/inkbetween-shots';

/// The canvas's rectangle and its share of the viewport's area (the drawer closed).
export function paperShare(studio) {
  return studio.page.evaluate(() => {
    const r = document.getElementById('paper').getBoundingClientRect();
    const w = Math.max(0, Math.min(r.right, innerWidth) - Math.max(r.left, 0));
    const h = Math.max(0, Math.min(r.bottom, innerHeight) - Math.max(r.top, 0));
    return { width: Math.round(w), height: Math.round(h), share: (w * h) / (innerWidth * innerHeight) };
  });
}

/// The canvas box the stroke helper aims at, after the layout moved it.
export async function remeasure(studio) {
  studio.box = await studio.page.evaluate(() => {
    const r = document.getElementById('paper').getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width, height: r.height };
  });
  return studio.box;
}

/// Controls shown in `selector` (the top bar, the rail, the transport, the open drawer) smaller
/// than `min` px either way; a checkbox counts by its label's row.
export function smallTargets(studio, selector, min = 32) {
  return studio.page.evaluate(([sel, least]) => {
    const small = [];
    for (const root of document.querySelectorAll(sel)) {
      for (const e of root.querySelectorAll('button, select, input, [role="button"]')) {
        if (e.type === 'file' || e.type === 'hidden') continue;
        const target = e.type === 'checkbox' ? e.closest('label') ?? e : e;
        const r = target.getBoundingClientRect();
        if (r.width === 0 || r.height === 0 || getComputedStyle(e).visibility === 'hidden') continue;
        if (r.width < least || r.height < least) {
          small.push(`${e.dataset.testid ?? e.getAttribute('aria-label') ?? e.textContent.trim().slice(0, 20)} ${Math.round(r.width)}x${Math.round(r.height)}`);
        }
      }
    }
    return small;
  }, [selector, min]);
}

/// Shown things in the bars that stick out of the window or out of their scrolling bar.
/// `railScrolls`: the tool rail may scroll down (a landscape phone with the timeline's rows shown).
export function cutOff(studio, { railScrolls = false } = {}) {
  return studio.page.evaluate((railMayScroll) => {
    const out = [];
    for (const bar of document.querySelectorAll(railMayScroll ? '.topbar, .tl-transport, .statusbar' : '.topbar, .tl-transport, .toolrail, .statusbar')) {
      if (bar.scrollWidth > bar.clientWidth + 1) out.push(`${bar.className} scrolls sideways (${bar.scrollWidth} > ${bar.clientWidth})`);
      if (bar.scrollHeight > bar.clientHeight + 1) out.push(`${bar.className} scrolls down (${bar.scrollHeight} > ${bar.clientHeight})`);
      for (const e of bar.querySelectorAll('button, input, select, label, span')) {
        const r = e.getBoundingClientRect();
        if (r.width === 0 || r.height === 0) continue;
        if (r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5 || r.left < -0.5) {
          out.push(`${e.dataset.testid ?? e.textContent.trim().slice(0, 16)} at ${Math.round(r.left)}..${Math.round(r.right)}`);
        }
      }
    }
    return out;
  }, railScrolls);
}

/// Text in the chrome whose contrast with what lies behind it is under 4.5:1 (WCAG AA).
export function lowContrast(studio) {
  return studio.page.evaluate(() => {
    const rgb = (s) => (s.match(/[\d.]+/g) ?? []).map(Number);
    const lum = ([r, g, b]) => {
      const f = (c) => { c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const behind = (e) => {
      for (let n = e; n; n = n.parentElement) {
        const c = rgb(getComputedStyle(n).backgroundColor);
        if (c.length >= 3 && (c.length < 4 || c[3] > 0.5)) return c.slice(0, 3);
      }
      return [255, 255, 255];
    };
    const low = [];
    const texts = document.querySelectorAll('.topbar button, .topbar span, .tool-label, .panel h2, .panel h3, .panel label, .panel .hint, .panel button, .tl-transport label, .tl-transport button, .statusbar span, .tl-row, .list li');
    for (const e of texts) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || !e.textContent.trim() || getComputedStyle(e).visibility === 'hidden') continue;
      const style = getComputedStyle(e);
      const fg = rgb(style.color);
      const [a, b] = [lum(fg), lum(behind(e))].sort((x, y) => y - x);
      const ratio = (a + 0.05) / (b + 0.05);
      const least = e.matches(':disabled') ? 0 : 4.5;  // disabled controls are exempt (WCAG)
      if (ratio < least) low.push(`${e.dataset.testid ?? e.className ?? e.tagName} "${e.textContent.trim().slice(0, 18)}" ${ratio.toFixed(2)}`);
    }
    return low;
  });
}

/// Waits for the drawer to be open and done sliding in (its transition over).
export async function drawerOpened(page) {
  await page.waitForFunction(() => window.inkbetween.layoutState().drawerOpen &&
    document.querySelector('.panel').getAnimations().length === 0);
}

export async function shot(studio, name) {
  fs.mkdirSync(SHOTS, { recursive: true });
  await studio.page.waitForTimeout(250);  // the drawer's slide is over
  await studio.page.screenshot({ path: `${SHOTS}/${name}.png` });
}

/// Opens an example from the File menu as a person would.
export async function openExample(studio, index) {
  await studio.page.click('[data-testid="file-menu-button"]');
  await studio.page.click(`[data-testid="file-example-${index}"]`);
  await studio.page.waitForFunction(() => window.inkbetween.models().length > 0);
  await studio.settle();
}
