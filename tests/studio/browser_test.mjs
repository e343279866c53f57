// The studio's page in a real browser (CTest `Studio.browser`): Debian's Chromium, headless,
// driven by puppeteer-core from npm (installed by scripts/setup.sh full into $BENDRT_NODE_PREFIX).
// Opens the page with the token, waits for an image, changes a gain slider and sees the render
// change (and come back bit for bit), paints strokes and sees the mask overlay, judges, saves,
// renders the saved file with the CLI and compares; a request without the token is refused.
// Prints the slider-to-preview latency (the studio's benchmark figure).
//   node tests/studio/browser_test.mjs [--screenshots DIR]
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';

const bendrt = process.env.BENDRT_EXECUTABLE;
const source = process.env.BENDRT_SOURCE_DIR;
const prefix = process.env.BENDRT_NODE_PREFIX;
const shotsAt = process.argv.indexOf('--screenshots');
const shots = shotsAt > 0 ? process.argv[shotsAt + 1] : '';
if (!bendrt || !source || !prefix) throw new Error('set BENDRT_EXECUTABLE, BENDRT_SOURCE_DIR and BENDRT_NODE_PREFIX');
if (!fs.existsSync(path.join(prefix, 'node_modules', 'puppeteer-core')))
  throw new Error(`puppeteer-core is not installed in ${prefix}: run bash scripts/setup.sh full`);
const puppeteer = createRequire(path.join(prefix, 'package.json'))('puppeteer-core');

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bendrt-studio-browser-'));
const scene = path.join(dir, 'demo-edit.pbrt');
const out = path.join(dir, 'out');
fs.copyFileSync(path.join(source, 'scenes', 'demo-edit.pbrt'), scene);

const studio = spawn(bendrt, ['studio', scene, '--port', '0', '--output', out, '--preview-spp', '8'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((ok, fail) => {
  readline.createInterface({ input: studio.stdout }).once('line', (line) => {
    const m = line.match(/http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]+/);
    m ? ok(m[0]) : fail(new Error('bendrt studio printed: ' + line));
  });
  studio.once('exit', (code) => fail(new Error('bendrt studio exited with ' + code)));
});
const base = url.slice(0, url.indexOf('/?'));

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', `--user-data-dir=${path.join(dir, 'profile')}`],
});
let failed = false;
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1100 });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));

  // Without the token: refused, page and API alike.
  assert.equal((await page.goto(base + '/')).status(), 403);
  assert.equal((await page.goto(base + '/api/state')).status(), 403);
  assert.equal((await page.goto(base + '/?token=' + '0'.repeat(32))).status(), 403);

  assert.equal((await page.goto(url)).status(), 200);
  await page.waitForFunction(() => window.studio && window.studio.ready, { timeout: 30000 });
  const frameId = () => page.$eval('#preview', (i) => Number(i.dataset.frameId));
  await page.waitForFunction(() => Number(document.getElementById('preview').dataset.frameId) > 0, { timeout: 30000 });

  // The preview as pixels, once it has converged for the latest change.
  const converged = async () => {
    await page.waitForFunction(() => {
      const p = document.getElementById('preview');
      return Number(p.dataset.spp) >= 8 && Number(p.dataset.generation) >= window.studio.changeGeneration && p.complete;
    }, { timeout: 60000 });
    return page.$eval('#preview', (img) => {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth;
      c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return Array.from(g.getImageData(0, 0, c.width, c.height).data);
    });
  };
  const meanDiff = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
  const before = await converged();

  // Drag the gain slider of leather-roughened's bend.
  const slider = '[data-texture="leather-roughened"] [data-edit="0"] [data-param="gain"] input[type=range]';
  const box = await (await page.$(slider)).boundingBox();
  await page.mouse.move(box.x + box.width * 0.62, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 10; ++k) await page.mouse.move(box.x + box.width * (0.62 + 0.03 * k), box.y + box.height / 2);
  await page.mouse.up();
  await page.waitForFunction(() => window.studio.changeGeneration > 1);
  const dragged = await page.$eval(slider, (s) => Number(s.value));
  assert.ok(dragged > 2.9, `the drag moved the gain to ${dragged}`);
  const after = await converged();
  const changed = meanDiff(before, after);
  assert.ok(changed > 0.5, `the render changed by ${changed} (mean |difference| of 8-bit values)`);

  // Slider steps by keyboard, one change each, timed from the change to its first preview.
  await page.focus(slider);
  await page.evaluate(() => { window.studio.latencies = []; });
  for (let k = 0; k < 10; ++k) {
    const n = await page.evaluate(() => window.studio.latencies.length);
    await page.keyboard.press(k % 2 ? 'ArrowLeft' : 'ArrowRight');
    await page.waitForFunction((m) => window.studio.latencies.length > m, { timeout: 10000 }, n);
  }
  const lat = (await page.evaluate(() => window.studio.latencies)).sort((a, b) => a - b);
  console.log(`slider change -> first updated preview: median ${lat[lat.length >> 1].toFixed(0)} ms, ` +
    `max ${lat[lat.length - 1].toFixed(0)} ms over ${lat.length} changes`);

  // Typing the scene's own gain back gives the first image again, bit for bit.
  const number = '[data-texture="leather-roughened"] [data-edit="0"] [data-param="gain"] input[type=number]';
  const g0 = await page.evaluate(() => window.studio.changeGeneration);
  await page.$eval(number, (n) => { n.value = '2.5'; n.dispatchEvent(new Event('change')); });
  await page.waitForFunction((x) => window.studio.changeGeneration > x, {}, g0);
  const back = await converged();
  assert.equal(meanDiff(before, back), 0, 'the same edit renders the same preview');

  // A/B shows the texture unedited (a click's change counts once the server has answered it).
  const toggle = async () => {
    const g = await page.evaluate(() => window.studio.changeGeneration);
    await page.click('[data-texture="leather-roughened"] [data-role=ab]');
    await page.waitForFunction((x) => window.studio.changeGeneration > x, {}, g);
    return converged();
  };
  assert.ok(meanDiff(await toggle(), before) > 0.2, 'A differs from B');
  assert.equal(meanDiff(await toggle(), before), 0, 'B again');

  // Strokes on leather: red across the top, blue across the bottom; an SVM mask.
  await page.select('#stroke-texture', 'leather');
  await page.select('#mask-method', 'svm');
  const canvas = await (await page.$('#stroke-canvas')).boundingBox();
  const stroke = async (brush, y) => {
    await page.click(`input[name=brush][value=${brush}]`);
    await page.mouse.move(canvas.x + canvas.width * 0.1, canvas.y + canvas.height * y);
    await page.mouse.down();
    for (let k = 1; k <= 8; ++k) await page.mouse.move(canvas.x + canvas.width * (0.1 + 0.1 * k), canvas.y + canvas.height * y);
    await page.mouse.up();
  };
  await stroke('fg', 0.2);
  await stroke('bg', 0.7);
  await page.click('#compute-mask');
  await page.waitForFunction(() => {
    const o = document.getElementById('mask-overlay');
    return !o.hidden && o.dataset.mask === 'painted';
  }, { timeout: 60000 });
  // The overlay's alpha is the mask: both classes present.
  const overlay = await page.$eval('#mask-overlay', (c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lo = 0, hi = 0;
    for (let i = 3; i < d.length; i += 4) { if (d[i] < 40) ++lo; if (d[i] > 115) ++hi; }
    return { w: c.width, lo, hi };
  });
  assert.equal(overlay.w, 64);
  assert.ok(overlay.lo > 0 && overlay.hi > 0, `the mask holds both classes: ${JSON.stringify(overlay)}`);
  assert.match(await page.$eval('#mask-status', (e) => e.textContent), /mask "painted" 64×64/);

  // Judge the roughened sphere's edit.
  await page.select('#judge-texture', 'leather-roughened');
  await page.click('#run-judge');
  await page.waitForFunction(() => !document.getElementById('judge-result').hidden, { timeout: 240000 });
  await page.waitForFunction(() => document.getElementById('turntable').complete && document.getElementById('turntable').naturalWidth > 0);
  assert.match(await page.$eval('#judge-status', (e) => e.textContent), /^SSIM 0\.\d+ over \d+ pixels/);

  // Save, render full size in the studio, and the saved file with the CLI: the same image.
  await page.$eval('#save-name', (e) => { e.value = 'browser-saved.pbrt'; });
  await page.click('#save');
  await page.waitForFunction(() => document.getElementById('save-status').textContent.startsWith('wrote'));
  await page.click('#full-render');
  await page.waitForFunction(() => document.getElementById('full-image').complete && document.getElementById('full-image').naturalWidth === 480,
    { timeout: 120000 });
  const saved = path.join(dir, 'browser-saved.pbrt');
  assert.match(fs.readFileSync(saved, 'utf8'), /Mask "painted" "image"/);
  execFileSync(bendrt, ['render', saved, '-o', path.join(dir, 'cli.exr'), '--quiet']);
  assert.ok(fs.readFileSync(path.join(dir, 'cli.png')).equals(fs.readFileSync(path.join(out, 'full.png'))),
    'bendrt render of the saved scene gives the studio\'s full-size image');

  if (shots) {
    fs.mkdirSync(shots, { recursive: true });
    await page.screenshot({ path: path.join(shots, 'studio.jpg'), type: 'jpeg', quality: 80, fullPage: true });
  }
  assert.deepEqual(pageErrors, []);
  console.log('browser test: passed');
} catch (e) {
  failed = true;
  console.error(e);
} finally {
  await browser.close();
  studio.kill('SIGINT');
  await new Promise((ok) => studio.once('exit', ok));
  fs.rmSync(dir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
