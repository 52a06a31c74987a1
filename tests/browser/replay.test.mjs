// The HTML replay in a real browser: Debian's headless Chromium, driven by playwright-core.
// A generated replay plays to its end and its last frame holds the run's JSON summary; each
// control responds; the canvas shows the paper's colours; trace files open by button and by
// drop; a 100,000-step trace scrubs quickly. No console errors, no network. Screenshots are
// saved in $SWARMBUILD_ARTIFACTS. Run through tests/browser/run.sh (CTest: render_browser_replay).

import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { deflateSync, inflateSync } from 'node:zlib';
import { chromium } from 'playwright-core';

const BIN = process.env.SWARMBUILD_BINARY;
const ARTIFACTS = process.env.SWARMBUILD_ARTIFACTS || mkdtempSync(join(tmpdir(), 'swarmbuild-artifacts-'));
assert.ok(BIN, 'SWARMBUILD_BINARY must name the swarmbuild binary');
const work = mkdtempSync(join(tmpdir(), 'swarmbuild-browser-'));
const measurements = {};

function swarmbuild(...args) {
  return execFileSync(BIN, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

/// A run with a replay page, a trace file and its JSON summary (`command` run or disassemble).
function recordCommand(command, name, ...args) {
  const files = { html: join(work, name + '.html'), trace: join(work, name + '.swbtrace'), json: join(work, name + '.json') };
  swarmbuild(command, ...args, '--quiet', '--json', files.json, '--html', files.html, '--trace', files.trace);
  return { ...files, summary: JSON.parse(readFileSync(files.json, 'utf8')) };
}
const record = (name, ...args) => recordCommand('run', name, ...args);

let context;
before(async () => {
  context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'swarmbuild-chromium-')), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1280, height: 820 },
  });
});

after(async () => {
  await context?.close();
  writeFileSync(join(ARTIFACTS, 'browser-measurements.json'), JSON.stringify(measurements, null, 2) + '\n');
});

/// Opens a page; collects console errors, page errors and any request that leaves the file.
async function open(file) {
  const page = await context.newPage();
  const errors = [], external = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) external.push(r.url()); });
  await page.goto(pathToFileURL(file).href);
  await page.evaluate(() => window.swarmbuild.ready);
  return { page, errors, external };
}

const api = (page, body) => page.evaluate(body);
const frame = (page) => api(page, () => window.swarmbuild.frame);
const canvasShot = (page) => page.locator('#view').screenshot();

const square = record('square15', '--square', '15', '--robots', '40', '--seed', '5');

test('a replay plays to its end and the last frame holds the run summary', async () => {
  const { page, errors, external } = await open(square.html);
  assert.equal(await page.getAttribute('body', 'data-state'), 'ready');
  const frames = await api(page, () => window.swarmbuild.frames);
  assert.equal(frames, square.summary.steps + 1);
  // frame 0: the marker only; a target cell dark grey, a cell outside it black (real pixels)
  assert.equal(await frame(page), 0);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [64, 64, 64]);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(9, 9)), [0, 0, 0]);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(0, 0).length), 3);
  // play at the fastest speed and wait for the end
  await page.selectOption('#speed', '10000');
  await page.click('#play');
  await page.waitForFunction(() => !window.swarmbuild.playing && window.swarmbuild.frame === window.swarmbuild.frames - 1,
                             null, { timeout: 60000 });
  const c = await api(page, () => window.swarmbuild.counters());
  assert.equal(c.step, square.summary.steps);
  assert.equal(c.blocks, square.summary.structure_blocks);
  assert.equal(await page.textContent('#c-blocks'), `${square.summary.structure_blocks} / ${square.summary.target_blocks}`);
  assert.equal(await page.textContent('#c-step'), `${square.summary.steps} / ${square.summary.steps}`);
  // the finished square: blocks white on the canvas
  for (const [x, y] of [[1, 0], [-7, -7], [7, 7], [0, 5]])
    assert.deepEqual(await page.evaluate(([a, b]) => window.swarmbuild.pixelAt(a, b), [x, y]), [255, 255, 255], `block at ${x},${y}`);
  // the run's summary and parameters are shown
  const summary = await page.textContent('#summary');
  assert.match(summary, new RegExp(`structure blocks${square.summary.structure_blocks}`));
  assert.match(await page.textContent('#params'), /robots40/);
  assert.match(await page.textContent('#title'), /square 15/);
  await page.screenshot({ path: join(ARTIFACTS, 'replay-final.png') });
  assert.deepEqual(errors, []);
  assert.deepEqual(external, []);
  await page.close();
});

test('a disassembly replays from the whole structure to nothing, the marker last', async () => {
  const apart = recordCommand('disassemble', 'apart9', '--square', '9', '--robots', '12', '--seed', '2', '--attach-time', '2');
  const { page, errors } = await open(apart.html);
  const frames = await api(page, () => window.swarmbuild.frames);
  assert.equal(frames, apart.summary.steps + 1);
  // frame 0: all 81 blocks, white
  assert.equal((await api(page, () => window.swarmbuild.counters())).blocks, 81);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [255, 255, 255]);
  // one frame before the end only the marker is left; at the end nothing, the cells dark grey again
  await api(page, () => window.swarmbuild.seek(window.swarmbuild.frames - 2));
  assert.equal((await api(page, () => window.swarmbuild.counters())).blocks, 1);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [64, 64, 64]);
  await api(page, () => window.swarmbuild.seek(window.swarmbuild.frames - 1));
  assert.equal((await api(page, () => window.swarmbuild.counters())).blocks, 0);
  assert.equal(await page.textContent('#c-blocks'), '0 / 81');
  // scrubbing back brings the blocks back
  await api(page, () => window.swarmbuild.seek(0));
  assert.equal((await api(page, () => window.swarmbuild.counters())).blocks, 81);
  await page.screenshot({ path: join(ARTIFACTS, 'replay-disassembly.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a target that takes over is drawn from its frame on, and the counter counts toward it', async () => {
  // a 9 x 9 square, then from step 150 a 3 x 9 bar through the marker (then_shape)
  const bar = join(work, 'bar.txt');
  writeFileSync(bar, '#########\n####M####\n#########\n');
  const reuse = record('reuse', '--square', '9', '--robots', '12', '--seed', '3', '--then-shape', `${bar}@150`);
  assert.equal(reuse.summary.completed, true);
  assert.equal(reuse.summary.target_blocks, 27);
  const { page, errors } = await open(reuse.html);
  // before the change: the square's cells are still to build, its counter out of 81
  await api(page, () => window.swarmbuild.seek(100));
  assert.match(await page.textContent('#c-blocks'), / \/ 81$/);
  // the square's corner is part of the target then: grey still to build, or white built, never black
  assert.notDeepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [0, 0, 0]);
  // at the end: the bar built, the square's corner never to be built (black), out of 27
  await api(page, () => window.swarmbuild.seek(window.swarmbuild.frames - 1));
  assert.equal(await page.textContent('#c-blocks'), '27 / 27');
  // a completed run's robots are idle: none counts as carrying, as in `replay --series`
  assert.equal(await page.textContent('#c-carrying'), '0');
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [0, 0, 0]);
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 0)), [255, 255, 255]);
  assert.match(await page.textContent('#title'), /square 9 then .*bar\.txt at 150/);
  await page.screenshot({ path: join(ARTIFACTS, 'replay-then-shape.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a smaller window fits the structure again, and the side panel stays on screen', async () => {
  const { page, errors } = await open(square.html);
  await page.setViewportSize({ width: 800, height: 600 });
  await page.waitForFunction(() => { const c = document.querySelector('#view'); return c.clientWidth > 0; });
  await page.waitForTimeout(200);
  // every corner of the view's box is on the canvas
  const inside = await api(page, () => {
    const c = document.querySelector('#view');
    return [[-10, -10], [10, 10], [-10, 10], [10, -10]].map(([x, y]) => {
      const p = window.swarmbuild.screenOf(x, y);
      return p.x >= 0 && p.y >= 0 && p.x <= c.clientWidth && p.y <= c.clientHeight;
    });
  });
  assert.deepEqual(inside, [true, true, true, true]);
  // the side panel (with the commit hash in it) ends within the window
  const right = await page.$eval('aside', (e) => e.getBoundingClientRect().right);
  assert.ok(right <= 800 + 1, `the side panel ends at ${right} px in an 800 px window`);
  // a zoom of the user's own is kept on the next resize
  await api(page, () => window.swarmbuild.seek(0));
  await page.click('#zoom-in').catch(() => page.keyboard.press('+'));
  const zoomed = (await api(page, () => window.swarmbuild.camera())).scale;
  await page.setViewportSize({ width: 900, height: 640 });
  await page.waitForTimeout(200);
  assert.equal((await api(page, () => window.swarmbuild.camera())).scale, zoomed);
  assert.deepEqual(errors, []);
  await page.close();
});

test('in the paper palette trails and robots are drawn in colours of their own', async () => {
  const { page, errors } = await open(square.html);
  await page.check('#toggle-trails');
  const key = await page.$$eval('#key .swatch', (els) => els.map((e) => getComputedStyle(e).backgroundColor));
  const uniq = new Set(key);
  assert.equal(uniq.size, key.length, `every swatch of the key differs: ${key.join(' ')}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('every control responds: steps, scrubber, speed, play, zoom, pan and the toggles', async () => {
  const { page, errors } = await open(square.html);
  const last = square.summary.steps;
  await page.click('#end');
  assert.equal(await frame(page), last);
  await page.click('#start');
  assert.equal(await frame(page), 0);
  await page.click('#forward');
  await page.click('#forward');
  assert.equal(await frame(page), 2);
  await page.click('#back');
  assert.equal(await frame(page), 1);
  const mid = Math.floor(last / 2);
  await page.locator('#scrubber').fill(String(mid));
  assert.equal(await frame(page), mid);
  assert.match(await page.textContent('#step-label'), new RegExp(`step ${mid} of ${last}`));
  // the keyboard steps too
  await page.locator('#view').click();
  await page.keyboard.press('ArrowRight');
  assert.equal(await frame(page), mid + 1);
  await page.keyboard.press('ArrowLeft');
  assert.equal(await frame(page), mid);
  // speed and play / pause (button and space bar)
  await page.selectOption('#speed', '1');
  assert.equal(await page.inputValue('#speed'), '1');
  await page.click('#play');
  assert.equal(await api(page, () => window.swarmbuild.playing), true);
  await page.click('#play');
  assert.equal(await api(page, () => window.swarmbuild.playing), false);
  await page.keyboard.press(' ');
  assert.equal(await api(page, () => window.swarmbuild.playing), true);
  await page.keyboard.press(' ');
  assert.equal(await api(page, () => window.swarmbuild.playing), false);
  await page.locator('#scrubber').fill(String(mid));
  // zoom buttons, the wheel, fit, and a drag to pan
  const cam0 = await api(page, () => window.swarmbuild.camera());
  await page.click('#zoom-in');
  const cam1 = await api(page, () => window.swarmbuild.camera());
  assert.ok(cam1.scale > cam0.scale * 1.2, 'zoom in');
  await page.click('#zoom-out');
  await page.click('#zoom-out');
  assert.ok((await api(page, () => window.swarmbuild.camera())).scale < cam1.scale, 'zoom out');
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const before = (await api(page, () => window.swarmbuild.camera())).scale;
  await page.mouse.wheel(0, -400);
  await page.waitForFunction((s) => window.swarmbuild.camera().scale > s, before);
  await page.click('#zoom-fit');
  assert.deepEqual(await api(page, () => window.swarmbuild.camera()), cam0);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 4 });
  await page.mouse.up();
  const panned = await api(page, () => window.swarmbuild.camera());
  assert.ok(panned.cx < cam0.cx && panned.cy > cam0.cy, 'a drag right and down moves the view');
  await page.click('#zoom-fit');
  // each toggle changes what the canvas shows
  for (const id of ['#toggle-target', '#toggle-sides', '#toggle-trails']) {
    const was = await page.isChecked(id);
    const shot = await canvasShot(page);
    await page.click(id);
    assert.equal(await page.isChecked(id), !was, id);
    assert.notDeepEqual(await canvasShot(page), shot, `${id} changes the picture`);
    if (id === '#toggle-sides') await page.screenshot({ path: join(ARTIFACTS, 'replay-side-states.png') });
    await page.click(id);
  }
  // with the target hidden, a cell still to build is black
  await page.click('#start');
  await page.click('#toggle-target');
  assert.deepEqual(await api(page, () => window.swarmbuild.pixelAt(4, 4)), [0, 0, 0]);
  await page.click('#toggle-target');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the charts draw the run\'s series, with a cursor at the shown step, and a click seeks', async () => {
  // the series the viewer computes from the trace is the one `replay --series` writes from it
  const crowd = record('crowd11', '--square', '11', '--robots', '40', '--seed', '4', '--give-up-steps', '8');
  const csv = join(work, 'crowd11-series.csv');
  swarmbuild('replay', crowd.trace, '--series', csv, '--quiet');
  const lines = readFileSync(csv, 'utf8').trim().split('\n');
  assert.deepEqual(lines[0].split(','), ['step', 'blocks', 'sites', 'robots_carrying', 'robots_waiting',
                                         'messages_in_flight', 'give_ups']);
  const { page, errors } = await open(crowd.html);
  const series = await api(page, () => window.swarmbuild.series());
  assert.equal(lines.length - 1, crowd.summary.steps + 1);
  for (const line of lines.slice(1)) {
    const [step, blocks, sites, carrying, waiting, messages, giveUps] = line.split(',').map(Number);
    assert.deepEqual([series.blocks[step], series.sites[step], series.carrying[step], series.waiting[step],
                      series.messages[step], series.give_ups[step]],
                     [blocks, sites, carrying, waiting, messages, giveUps], `step ${step}`);
  }
  for (const name of ['waiting', 'sites', 'messages', 'give_ups'])
    assert.ok(series[name].some((v) => v > 0), `the ${name} series says something`);
  assert.equal(series.give_ups.at(-1), crowd.summary.give_ups);
  // six charts beside the counters, with the waiting robots, messages and give-ups counted too
  assert.equal(await page.locator('#charts canvas').count(), 6);
  await page.locator('#scrubber').fill('10');
  assert.equal(await page.textContent('#c-waiting'), String(series.waiting[10]));
  assert.equal(await page.textContent('#c-messages'), String(series.messages[10]));
  assert.equal(await page.textContent('#c-give_ups'), String(series.give_ups[10]));
  // the cursor: the chart's column for the shown step is the cursor's red
  const red = [0xc0, 0x39, 0x2b];
  const at = (f) => api(page, () => window.swarmbuild.chartColumn('blocks', window.swarmbuild.frame));
  assert.deepEqual(await page.evaluate(([x]) => window.swarmbuild.chartPixel('blocks', x, 2), [await at()]), red);
  // a click on a chart seeks to its step; the cursor follows
  const box = await page.locator('#charts canvas[data-series="sites"]').boundingBox();
  await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
  const want = Math.round(0.75 * crowd.summary.steps);
  assert.ok(Math.abs((await frame(page)) - want) <= Math.ceil(crowd.summary.steps / box.width) + 1, `near step ${want}`);
  assert.deepEqual(await page.evaluate(([x]) => window.swarmbuild.chartPixel('sites', x, 2), [await at()]), red);
  // and a drag moves it along
  await page.mouse.move(box.x + box.width * 0.2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height / 2, { steps: 3 });
  await page.mouse.up();
  assert.ok(Math.abs((await frame(page)) - Math.round(0.4 * crowd.summary.steps)) <= Math.ceil(crowd.summary.steps / box.width) + 1);
  await page.screenshot({ path: join(ARTIFACTS, 'replay-charts.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a trace of format version 2 opens, its charts of messages and give-ups empty and saying why', async () => {
  // the crowd's trace rewritten as version 2 wrote it: without the last two sections
  const crowd = record('crowd11v2', '--square', '11', '--robots', '40', '--seed', '4');
  const v3 = readFileSync(crowd.trace);
  const headerLen = v3.readUInt32LE(12);
  const header = JSON.parse(v3.subarray(16, 16 + headerLen).toString('utf8'));
  assert.equal(v3.readUInt32LE(8), 3);
  const body = inflateSync(v3.subarray(20 + headerLen));
  const dropped = header.body.messages + header.body.give_ups;
  delete header.body.messages;
  delete header.body.give_ups;
  header.version = 2;
  const head = Buffer.from(JSON.stringify(header), 'utf8');
  const u32 = (v) => { const b = Buffer.alloc(4); b.writeUInt32LE(v); return b; };
  const v2 = Buffer.concat([Buffer.from('SWBTRACE'), u32(2), u32(head.length), head, u32(body.length - dropped),
                            deflateSync(body.subarray(0, body.length - dropped))]);
  const { page, errors } = await open(crowd.html);
  const before = await api(page, () => window.swarmbuild.series());
  await page.evaluate((b64) => {
    const bin = atob(b64), u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    return window.swarmbuild.loadBytes(u8, 'old.swbtrace');
  }, v2.toString('base64'));
  assert.equal(await page.getAttribute('body', 'data-state'), 'ready');
  const series = await api(page, () => window.swarmbuild.series());
  for (const name of ['blocks', 'sites', 'carrying', 'waiting']) assert.deepEqual(series[name], before[name], name);
  assert.equal(series.messages, null);
  assert.equal(series.give_ups, null);
  assert.equal(await page.textContent('#m-messages'), 'not in this trace (version 2)');
  assert.equal(await page.textContent('#m-give_ups'), 'not in this trace (version 2)');
  await page.locator('#scrubber').fill('10');
  assert.equal(await page.textContent('#c-messages'), '\u2013');
  const counters = await api(page, () => window.swarmbuild.counters());
  assert.equal(counters.messages, null);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the colour-blind safe palette tells robots, trails and the four side states apart', async () => {
  const { page, errors } = await open(square.html);
  const mid = Math.floor(square.summary.steps / 2);
  await page.locator('#scrubber').fill(String(mid));
  // a robot with a block, not attaching, on the grid
  const robot = (await api(page, () => window.swarmbuild.robots())).find((r) => r.onGrid && r.carrying && r.phase === 2);
  assert.ok(robot, 'a robot following the perimeter with a block');
  const pixel = () => page.evaluate(([x, y]) => window.swarmbuild.pixelAt(x, y), [robot.x, robot.y]);
  assert.equal(await api(page, () => window.swarmbuild.palette), 'paper');
  assert.deepEqual(await pixel(), [128, 128, 128]);
  const greys = await canvasShot(page);
  await page.selectOption('#palette', 'okabe-ito');
  assert.equal(await api(page, () => window.swarmbuild.palette), 'okabe-ito');
  assert.deepEqual(await pixel(), [0xe6, 0x9f, 0x00], 'a robot is Okabe-Ito orange');
  assert.notDeepEqual(await canvasShot(page), greys);
  // the key names the colours; with side states shown every state has its own
  await page.check('#toggle-sides');
  const swatches = await page.$$eval('#key .swatch', (els) => els.map((e) => getComputedStyle(e).backgroundColor));
  for (const c of ['rgb(240, 228, 66)', 'rgb(0, 114, 178)', 'rgb(86, 180, 233)', 'rgb(0, 158, 115)', 'rgb(230, 159, 0)'])
    assert.ok(swatches.includes(c), `${c} in the key`);
  assert.equal(new Set(swatches.filter((c) => c !== 'rgba(0, 0, 0, 0)')).size, swatches.filter((c) => c !== 'rgba(0, 0, 0, 0)').length,
               'no two things share a colour');
  // a block's done side (the marker's sides, half-way through the build) is drawn in green now
  const marker = await page.evaluate(() => {
    const p = window.swarmbuild.screenOf(0, 0), d = document.getElementById('view').getContext('2d');
    const dpr = window.devicePixelRatio || 1, s = window.swarmbuild.camera().scale;
    const px = (dx, dy) => Array.from(d.getImageData(Math.floor((p.x + dx * s) * dpr), Math.floor((p.y + dy * s) * dpr), 1, 1).data.slice(0, 3));
    return [px(0.3, 0), px(-0.3, 0), px(0, 0.3), px(0, -0.3)];
  });
  assert.ok(marker.some((c) => c.join() === '0,158,115'), `a done side in green: ${JSON.stringify(marker)}`);
  await page.check('#toggle-trails');
  const trails = await page.$$eval('#key .swatch', (els) => els.map((e) => getComputedStyle(e).backgroundColor));
  assert.ok(trails.includes('rgba(204, 121, 167, 0.75)'), 'trails have their own colour in the key');
  await page.screenshot({ path: join(ARTIFACTS, 'replay-okabe-ito.png') });
  // and back to the paper's greys
  await page.selectOption('#palette', 'paper');
  await page.uncheck('#toggle-sides');
  await page.uncheck('#toggle-trails');
  assert.deepEqual(await pixel(), [128, 128, 128]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the viewer opens trace files from its button and by drag and drop', async () => {
  const small = record('square9', '--square', '9', '--robots', '10', '--seed', '2');
  const { page, errors } = await open(square.html);
  await page.setInputFiles('#open-trace', small.trace);
  await page.waitForFunction((n) => window.swarmbuild.frames === n && document.body.dataset.state === 'ready', small.summary.steps + 1);
  assert.match(await page.textContent('#title'), /square 9/);
  await page.click('#end');
  assert.equal((await api(page, () => window.swarmbuild.counters())).blocks, small.summary.structure_blocks);
  // a file dropped on the page
  const bytes = readFileSync(square.trace).toString('base64');
  await page.evaluate((b64) => {
    const bin = atob(b64), u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    const dt = new DataTransfer();
    dt.items.add(new File([u8], 'square15.swbtrace'));
    document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, bytes);
  await page.waitForFunction((n) => window.swarmbuild.frames === n && document.body.dataset.state === 'ready', square.summary.steps + 1);
  assert.match(await page.textContent('#title'), /square 15/);
  assert.deepEqual(errors, []);
  // a file that is not a trace is refused with a message, and the viewer recovers
  const junk = join(work, 'junk.swbtrace');
  writeFileSync(junk, 'this is not a trace');
  await page.setInputFiles('#open-trace', junk);
  await page.waitForFunction(() => document.body.dataset.state === 'error');
  assert.match(await page.textContent('#message'), /not a swarmbuild trace/);
  assert.equal(errors.length, 1);
  await page.setInputFiles('#open-trace', small.trace);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  await page.close();
});

test('64-bit numbers are shown exactly, not rounded to doubles', async () => {
  const seeded = record('bigseed', '--square', '7', '--robots', '3', '--seed', '15754304677553393362');
  const { page, errors } = await open(seeded.html);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  const text = await page.textContent('body');
  assert.ok(text.includes('15754304677553393362'), 'the seed as given');
  assert.ok(!text.includes('15754304677553394000'), 'not the double it rounds to');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a 100,000-step trace of 100 robots scrubs smoothly', async () => {
  const big = record('square301', '--square', '301', '--robots', '100', '--max-steps', '100000', '--seed', '1');
  assert.equal(big.summary.steps, 100000);
  const { page, errors } = await open(big.html);
  assert.equal(await api(page, () => window.swarmbuild.frames), 100001);
  // random seeks through the API: the time to rebuild the frame and draw it
  const seeks = await page.evaluate(() => {
    let seed = 12345;
    const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const times = [];
    for (let i = 0; i < 200; i++) {
      const t0 = performance.now();
      window.swarmbuild.seek(Math.floor(rnd() * window.swarmbuild.frames));
      times.push(performance.now() - t0);
    }
    return times.sort((a, b) => a - b);
  });
  // and through the scrubber itself, as a user drags it: the input event's handling, in the page
  const scrubs = await page.evaluate(() => {
    const sc = document.getElementById('scrubber'), times = [];
    for (let i = 0; i < 100; i++) {
      const t0 = performance.now();
      sc.value = String(Math.floor(((i * 7919) % 100) / 100 * (window.swarmbuild.frames - 1)));
      sc.dispatchEvent(new Event('input', { bubbles: true }));
      times.push(performance.now() - t0);
    }
    return times.sort((a, b) => a - b);
  });
  for (const target of [99999, 123, 50000]) {
    await page.locator('#scrubber').fill(String(target));
    assert.equal(await frame(page), target);
  }
  const pct = (xs, p) => xs[Math.min(xs.length - 1, Math.floor(p * xs.length))];
  Object.assign(measurements, {
    big_trace: { steps: big.summary.steps, robots: 100, blocks: big.summary.structure_blocks,
                 trace_bytes: statSync(big.trace).size, html_bytes: statSync(big.html).size },
    decode_ms: await api(page, () => window.swarmbuild.decodeMs),
    seek_ms: { median: pct(seeks, 0.5), p95: pct(seeks, 0.95), max: seeks[seeks.length - 1] },
    scrubber_event_ms: { median: pct(scrubs, 0.5), p95: pct(scrubs, 0.95), max: scrubs[scrubs.length - 1] },
    square21_100_robots: null,
  });
  const sq = record('square21', '--square', '21', '--robots', '100', '--seed', '1');
  measurements.square21_100_robots = { steps: sq.summary.steps, trace_bytes: statSync(sq.trace).size, html_bytes: statSync(sq.html).size };
  console.log('[measure]', JSON.stringify(measurements));
  await page.click('#end');
  await page.screenshot({ path: join(ARTIFACTS, 'replay-100k-steps.png') });
  assert.ok(pct(seeks, 0.95) < 100, `95% of random seeks under 100 ms (saw ${pct(seeks, 0.95).toFixed(1)} ms)`);
  assert.deepEqual(errors, []);
  await page.close();
});
