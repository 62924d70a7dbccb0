// Save writes in place once the project has a file (File System Access), Save As asks again,
// a .gz name is written gzip-compressed and opens again transparently. The browser's pickers are
// replaced by fakes that record what they are asked and what is written, so the page's own
// logic is what runs.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { gunzipSync, gzipSync } from 'node:zlib';

import { line, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => {
  run = await startStudio();
  studio = run.studio;
  page = studio.page;
  await page.evaluate(() => {
    // Fake pickers: each Save As answers the next name queued in window.fake.names; files live
    // in window.fake.files as arrays of bytes.
    const fake = window.fake = { names: [], files: {}, saveAsks: 0, openAsks: 0, next: null };
    const handleFor = (name) => ({
      name,
      async createWritable() {
        const chunks = [];
        return {
          async write(data) { chunks.push(new Uint8Array(data instanceof Blob ? await data.arrayBuffer() : typeof data === 'string' ? new TextEncoder().encode(data) : data)); },
          async close() { fake.files[name] = chunks.flatMap((c) => [...c]); },
        };
      },
      async getFile() { return new File([new Uint8Array(fake.files[name])], name); },
    });
    window.showSaveFilePicker = async ({ suggestedName }) => { fake.saveAsks++; return handleFor(fake.names.shift() ?? suggestedName); };
    window.showOpenFilePicker = async () => { fake.openAsks++; return [handleFor(fake.next)]; };
  });
});
after(async () => { await run?.close(); });

const fake = () => page.evaluate(() => ({ saveAsks: window.fake.saveAsks, openAsks: window.fake.openAsks }));
const fileText = async (name) => Buffer.from(await page.evaluate((n) => window.fake.files[n], name)).toString();
const press = async (keys) => { await page.keyboard.press(keys); await page.waitForTimeout(150); };

test('the first Save asks where; later saves write in place; Save As asks again', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([100, 100], [300, 140], 30, 0.6));
  await page.evaluate(() => window.fake.names.push('walk.inkbetween.json'));
  await press('Control+s');
  assert.equal((await fake()).saveAsks, 1);
  assert.equal(await fileText('walk.inkbetween.json'), await studio.call((ib) => ib.projectText()));
  await studio.stroke(line([100, 200], [300, 240], 30, 0.6));
  await press('Control+s');
  assert.equal((await fake()).saveAsks, 1, 'saved in place without asking');
  assert.match(await fileText('walk.inkbetween.json'), /"id":"s2"/, 'the second stroke is in the file');
  await page.evaluate(() => window.fake.names.push('walk-v2.inkbetween.json'));
  await press('Control+Shift+s');
  assert.equal((await fake()).saveAsks, 2, 'Save As asks');
  await studio.stroke(line([100, 300], [300, 340], 30, 0.6));
  await press('Control+s');
  assert.equal((await fake()).saveAsks, 2);
  assert.match(await fileText('walk-v2.inkbetween.json'), /"id":"s3"/, 'Save now writes the file Save As chose');
  assert.doesNotMatch(await fileText('walk.inkbetween.json'), /"id":"s3"/, 'the first file is as it was saved');
  assert.match((await studio.call((ib) => ib.message())).text, /Saved walk-v2\.inkbetween\.json/);
});

test('New forgets the file: its first Save asks again', async () => {
  await page.getByTestId('file-menu-button').click();
  page.once('dialog', (d) => d.accept());
  await page.getByTestId('file-new').click();
  await studio.stroke(line([100, 100], [300, 140], 30, 0.6));
  const asks = (await fake()).saveAsks;
  await page.evaluate(() => window.fake.names.push('fresh.inkbetween.json'));
  await press('Control+s');
  assert.equal((await fake()).saveAsks, asks + 1);
});

test('a .gz name is written gzip-compressed and opens again, and Save writes it back compressed', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([120, 100], [320, 160], 30, 0.6));
  const text = await studio.call((ib) => ib.projectText());
  await page.evaluate(() => window.fake.names.push('shot.inkbetween.json.gz'));
  await press('Control+Shift+s');
  const bytes = Buffer.from(await page.evaluate(() => window.fake.files['shot.inkbetween.json.gz']));
  assert.deepEqual([...bytes.subarray(0, 2)], [0x1f, 0x8b], 'gzip magic');
  assert.equal(gunzipSync(bytes).toString(), text);
  assert.ok(bytes.length < Buffer.byteLength(text), 'smaller than the text');

  await studio.call((ib) => ib.newProject());
  await page.evaluate(() => { window.fake.next = 'shot.inkbetween.json.gz'; });
  await press('Control+o');
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.projectText()), text, 'the compressed file opened to the same project');
  assert.equal(await studio.call((ib) => ib.projectName()), 'shot');
  await studio.stroke(line([120, 300], [320, 360], 30, 0.6));
  const asks = (await fake()).saveAsks;
  await press('Control+s');
  assert.equal((await fake()).saveAsks, asks, 'saved in place into the file it was opened from');
  const again = Buffer.from(await page.evaluate(() => window.fake.files['shot.inkbetween.json.gz']));
  assert.equal(gunzipSync(again).toString(), await studio.call((ib) => ib.projectText()));
});

test('a damaged compressed file is refused with why; the open project stays', async () => {
  const before = await studio.call((ib) => ib.projectText());
  const broken = [...gzipSync(Buffer.from('{"format":"inkbetween"'))].slice(0, 12);
  await page.evaluate((b) => { window.fake.files['broken.json.gz'] = b; window.fake.next = 'broken.json.gz'; }, broken);
  page.once('dialog', (d) => d.accept());
  await press('Control+o');
  await studio.settle();
  assert.match((await studio.call((ib) => ib.message())).text, /could not be opened: the compressed file is damaged/);
  assert.equal(await studio.call((ib) => ib.projectText()), before);
  assert.deepEqual(studio.errors, []);
});
