// The browser benchmarks' 10,000-stroke sheet (bench/big_sketch.hpp's size): 10,000 pen strokes
// of 200 samples each on a 100 x 100 grid over 1,600 x 1,000 scene px, drawn through the wasm
// module in node, each a new stroke (FLAG_PLAIN_STROKE: a stroke starting near the end of the
// one before would otherwise extend it, and a row would become one stroke). Drawing it takes
// minutes, so its project text is kept in build/bench.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';

import { FLAG_PLAIN_STROKE, Phase, RecordQueue } from '../web/src/records.js';
import { loadCore, root } from '../web/test/support/load_core.mjs';

async function drawSheet() {
  const core = await loadCore();
  core.resize(1600, 1000, 1);
  for (let i = 0; i < 10000; i++) {
    const x = (i % 100) * 16, y = Math.floor(i / 100) * 10;
    const q = new RecordQueue();
    for (let k = 0; k < 200; k++) {
      q.push(k === 0 ? Phase.Down : Phase.Move, 1, FLAG_PLAIN_STROKE, x + 0.06 * k, y + 3 * Math.sin(k / 12), 0.3 + 0.4 * Math.sin(k / 30) ** 2, 0, 0, 4 * k);
    }
    q.push(Phase.Up, 1, FLAG_PLAIN_STROKE, x + 12, y, 0.5, 0, 0, 800);
    const { data, count } = q.take();
    core.pointer(data, count);
  }
  const text = core.saveProject();
  core.dispose();
  const strokes = JSON.parse(text).strokes.length;
  if (strokes !== 10000) throw new Error(`the sheet came out as ${strokes} strokes, not 10,000`);
  return text;
}

/// The sheet's project text (drawn once, then read from build/bench).
export async function bigSheetText() {
  const cached = `${root}build/bench/sheet_10k_strokes.inkbetween.json`;
  if (!existsSync(cached)) {
    mkdirSync(`${root}build/bench`, { recursive: true });
    writeFileSync(cached, await drawSheet());
  }
  return readFileSync(cached, 'utf8');
}
