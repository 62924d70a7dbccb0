// Browser end-to-end helpers: serve public/ on a free port, start Debian's headless Chromium
// through playwright-core, open the studio, draw with real pen events through the DevTools
// protocol, and read pixels from screenshots.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

import { startServer } from '../../../scripts/serve.mjs';
import { decodePng } from '../../test/support/png.mjs';

const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

/// Starts server + browser; `close()` stops both. `hasTouch`: a touch screen (its main pointer
/// is coarse, as on a tablet or phone held in the hand).
export async function startStudio({ width = 1000, height = 920, deviceScaleFactor = 1, hasTouch = false } = {}) {
  const server = await startServer(0);
  const base = `http://127.0.0.1:${server.address().port}/`;
  const profile = mkdtempSync(join(tmpdir(), 'inkbetween-e2e-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: FLAGS, headless: true,
    viewport: { width, height }, deviceScaleFactor, hasTouch,
  });
  const page = context.pages()[0] ?? await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const studio = new StudioPage(page, base, errors);
  await studio.open();
  return {
    studio,
    context,
    /// Another tab of the studio in the same browser profile.
    async openTab() {
      const tab = new StudioPage(await context.newPage(), base, errors);
      await tab.open();
      return tab;
    },
    async close() {
      await context.close();
      await new Promise((ok) => server.close(ok));
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

export class StudioPage {
  constructor(page, base, errors) {
    this.page = page;
    this.base = base;
    this.errors = errors;
  }

  async open() {
    await this.page.goto(this.base);
    await this.page.evaluate(() => window.inkbetween.ready);
    this.cdp = await this.page.context().newCDPSession(this.page);
    this.box = await this.page.evaluate(() => {
      const r = window.inkbetween.canvas.getBoundingClientRect();
      return { x: r.left, y: r.top, width: r.width, height: r.height };
    });
  }

  async reload() {
    await this.page.reload();
    await this.page.evaluate(() => window.inkbetween.ready);
    this.cdp = await this.page.context().newCDPSession(this.page);
  }

  /// Opens a section of the properties panel by clicking its heading, as a person would, when it
  /// is closed for the tool in hand (the panel opens the tool's own sections: docs/ui.md, "Layout").
  async openSection(name) {
    const closed = await this.page.evaluate((n) => document.querySelector(`.panel section[data-section="${n}"]`)
      ?.classList.contains('collapsed'), name);
    if (closed) await this.page.getByTestId(`section-${name}`).click();
  }

  /// Drags the pen along the slider `testId` from its left end to `px` past it, in 20 moves.
  async slideWithPen(testId, px) {
    const box = await this.page.getByTestId(testId).boundingBox();
    const y = box.y + box.height / 2, x0 = box.x + 8;
    const send = (type, x, buttons) => this.cdp.send('Input.dispatchMouseEvent', {
      type, x, y, button: 'left', buttons, clickCount: 1, pointerType: 'pen', force: 0.5 });
    await send('mousePressed', x0, 1);
    for (let i = 1; i <= 20; i++) await send('mouseMoved', x0 + px * i / 20, 1);
    await send('mouseReleased', x0 + px, 0);
    await this.settle();
  }

  /// Runs `fn` in the page with window.inkbetween as its argument.
  call(fn, arg) {
    return this.page.evaluate(`(${fn})(window.inkbetween, ${JSON.stringify(arg ?? null)})`);
  }

  /// A stroke of `points` [{x, y, pressure?, tiltX?, tiltY?}] in canvas CSS px, sent as real
  /// pointer input ('pen' by default; 'mouse' for a mouse). Moves are sent without waiting, so
  /// they arrive coalesced as a digitiser's would.
  async stroke(points, { pointerType = 'pen', buttons = 1 } = {}) {
    const send = (type, p, b) => this.cdp.send('Input.dispatchMouseEvent', {
      type, x: this.box.x + p.x, y: this.box.y + p.y, button: 'left', buttons: b, clickCount: 1,
      pointerType, force: p.pressure ?? 0.5, tiltX: p.tiltX ?? 0, tiltY: p.tiltY ?? 0,
    });
    await send('mousePressed', points[0], buttons);
    await Promise.all(points.slice(1).map((p) => send('mouseMoved', p, buttons)));
    await send('mouseReleased', points.at(-1), 0);
    await this.settle();
  }

  /// The text of the element with data-testid `testId` once it matches `pattern` (panels refresh
  /// on the next animation frame, which a loaded machine delays), or its text after `timeoutMs`.
  async textMatching(testId, pattern, timeoutMs = 5000) {
    const element = this.page.getByTestId(testId);
    const deadline = Date.now() + timeoutMs;
    let text = await element.textContent();
    while (!pattern.test(text) && Date.now() < deadline) {
      await this.settle();
      text = await element.textContent();
    }
    return text;
  }

  /// Waits for two animation frames so queued input has been drawn.
  settle() {
    return this.page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  }

  /// Screenshot of the canvas as {width, height, data} (RGBA), in device px.
  async pixels() {
    await this.settle();
    const png = await this.page.screenshot({ clip: this.box, animations: 'disabled', caret: 'hide' });
    return decodePng(png);
  }

  /// Stats of the frame drawn after everything sent so far.
  async stats() { await this.settle(); return this.call((ib) => ib.stats()); }
}

/// Pixels darker than `threshold` (0..255 luminance) in [x0, x1) x [y0, y1) of an image.
export function inkCount(img, x0 = 0, y0 = 0, x1 = img.width, y1 = img.height, threshold = 160) {
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(img.height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(img.width, x1); x++) {
      const o = (y * img.width + x) * 4;
      const lum = 0.299 * img.data[o] + 0.587 * img.data[o + 1] + 0.114 * img.data[o + 2];
      if (lum < threshold) n++;
    }
  }
  return n;
}

/// Number of inked pixels in column x between y0 and y1 (the stroke's width there).
export function inkHeightAt(img, x, y0, y1, threshold = 160) {
  return inkCount(img, x, y0, x + 1, y1, threshold);
}

/// Points of a straight line from a to b, n + 1 samples, pressure from pa to pb.
export function line(a, b, n = 40, pa = 0.5, pb = pa) {
  return Array.from({ length: n + 1 }, (_, i) => {
    const t = i / n;
    return { x: a[0] + (b[0] - a[0]) * t, y: a[1] + (b[1] - a[1]) * t, pressure: pa + (pb - pa) * t,
      tiltX: 20, tiltY: -10 };
  });
}

export function samePixels(a, b) {
  if (a.width !== b.width || a.height !== b.height) return false;
  for (let i = 0; i < a.data.length; i++) if (a.data[i] !== b.data[i]) return false;
  return true;
}

/// RGB of the pixel at (x, y).
export function rgbAt(img, x, y) {
  const o = (Math.round(y) * img.width + Math.round(x)) * 4;
  return [img.data[o], img.data[o + 1], img.data[o + 2]];
}

/// Pixels whose channels differ by more than `tolerance` between two images of one size.
export function differingPixels(a, b, tolerance = 8) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > tolerance || Math.abs(a.data[i + 1] - b.data[i + 1]) > tolerance ||
      Math.abs(a.data[i + 2] - b.data[i + 2]) > tolerance) n++;
  }
  return n;
}
