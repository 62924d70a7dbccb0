// Joins native and wasm benchmark figures into one markdown table with wasm/native ratios.
import { readFileSync } from 'node:fs';

const read = (path) => readFileSync(path, 'utf8').split('\n').filter((l) => l.startsWith('{'))
  .map((l) => JSON.parse(l));
const [nativePath, wasmPath] = process.argv.slice(2);
const wasm = new Map(read(wasmPath).map((f) => [f.name, f]));
const fmt = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(2) : v.toPrecision(3));
const timeUnits = new Set(['us', 'ms', 's', 'ns']);
console.log('| figure | native | wasm | wasm/native | what |');
console.log('|---|---|---|---|---|');
for (const f of read(nativePath)) {
  const w = wasm.get(f.name);
  const ratio = w && timeUnits.has(f.unit) && f.value > 0 ? (w.value / f.value).toFixed(2) : '';
  console.log(`| ${f.name} | ${fmt(f.value)} ${f.unit} | ${w ? `${fmt(w.value)} ${w.unit}` : '-'} | ${ratio} | ${f.note} |`);
}
