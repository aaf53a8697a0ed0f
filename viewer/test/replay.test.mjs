// The 3D replay of report.html in headless Chromium: `evovox report` on the fixed test results
// folder (which records its best robot itself) with one more trajectory given by --replay. The
// page must load three.js from its inlined copy without console errors, draw on the canvas, change
// the picture when play is pressed, draw the robot (red, blue, soft muscle orange) and the box
// (yellow) of the given trajectory, seek with the slider, and in the multi-target replay show which
// of the five boxes is the target. Screenshots are saved as test artifacts.
// Run: npm ci && npm test (in viewer/); EVOVOX_BINARY (default ../build/evovox) and CHROMIUM
// (default /usr/bin/chromium) locate the programs; EVOVOX_ARTIFACTS (default: test-artifacts/ next
// to the binary, i.e. in the build folder) receives the screenshots.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {execFileSync} from 'node:child_process';
import {cpSync, existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync} from 'node:fs';
import {tmpdir} from 'node:os';
import {dirname, join, resolve} from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const binary = process.env.EVOVOX_BINARY || join(root, 'build', 'evovox');
const browser = process.env.CHROMIUM || '/usr/bin/chromium';
const artifacts = process.env.EVOVOX_ARTIFACTS || join(dirname(binary), 'test-artifacts');

// Pixel statistics of a PNG (base64), decoded in the page.
async function pixels(page, png) {
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + data;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const [br, bg, bb] = [d[0], d[1], d[2]];  // a corner: the background
    let red = 0, blue = 0, yellow = 0, orange = 0, foreground = 0;
    for (let i = 0; i < d.length; i += 4) {
      const [r, gr, bl] = [d[i], d[i + 1], d[i + 2]];
      if (r > 120 && gr < 60 && bl < 60) ++red;
      if (bl > 120 && r < 60 && gr < 80) ++blue;
      if (r > 120 && gr > 100 && bl < 60) ++yellow;
      if (r > 150 && gr > 60 && gr < 0.6 * r && bl < 50) ++orange;  // soft muscle, not the box's yellow
      if (Math.abs(r - br) + Math.abs(gr - bg) + Math.abs(bl - bb) > 30) ++foreground;
    }
    return {red, blue, yellow, orange, foreground, total: d.length / 4};
  }, png);
}

function differing(a, b) {
  let n = 0;
  for (let i = 0; i < Math.min(a.length, b.length); ++i) n += a[i] !== b[i];
  return n + Math.abs(a.length - b.length);
}

test('report.html replays the recorded best robots and given trajectories with three.js',
     {skip: !existsSync(browser) && `no ${browser}`}, async () => {
  const dir = mkdtempSync(join(tmpdir(), 'evovox-replay-'));
  mkdirSync(artifacts, {recursive: true});
  try {
    cpSync(join(root, 'tests/data/report/experiment'), dir, {recursive: true});
    execFileSync(binary, ['report', dir, '--multi-target-duration', '0.3',
                          '--replay', join(root, 'tests/data/report/trajectory.json'),
                          '--three', join(here, '..', 'node_modules/three/build/three.module.min.js')]);
    const b = await chromium.launch({executablePath: browser, args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader']});
    try {
      const page = await b.newPage({viewport: {width: 1200, height: 900}});
      const errors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      await page.goto('file://' + join(dir, 'report', 'report.html'));
      await page.waitForFunction(() => document.getElementById('replay-label').textContent.startsWith('t = '));
      await page.waitForTimeout(500);
      assert.deepEqual(errors, []);
      // The recordings of `evovox report` come first in the menu, then the --replay file.
      const options = await page.locator('#replay-pick option').allTextContents();
      assert.equal(options.length, 3, options.join(' | '));
      assert.match(options[0], /^ground_ground\.json \(ground, 7 frames\)$/);
      assert.match(options[1], /^multi_target_ground\.json \(ground, /);
      assert.match(options[2], /^trajectory\.json \(ground, 4 frames\)$/);

      // The recorded robot is drawn: the canvas is not just background.
      const canvas = page.locator('#replay-canvas');
      const first = await pixels(page, (await canvas.screenshot()).toString('base64'));
      assert.ok(first.foreground > 500, `drawn pixels: ${JSON.stringify(first)}`);

      // Paused at frame 0, then play: the picture changes.
      await page.click('#replay-play');
      assert.equal(await page.locator('#replay-play').textContent(), 'play');
      await page.evaluate(() => {
        const s = document.getElementById('replay-time');
        s.value = '0';
        s.dispatchEvent(new Event('input'));
      });
      await page.waitForTimeout(200);
      const paused = await canvas.screenshot();
      // The slowest speed: the 0.1 s recording then lasts 2 s, so playback cannot wrap around to
      // frame 0 while we look.
      await page.selectOption('#replay-speed', '0.05');
      await page.click('#replay-play');
      assert.equal(await page.locator('#replay-play').textContent(), 'pause');
      await page.waitForTimeout(700);
      const playing = await canvas.screenshot();
      assert.ok(differing(paused, playing) > 0, 'the canvas did not change after pressing play');
      writeFileSync(join(artifacts, 'replay-canvas.png'), playing);
      writeFileSync(join(artifacts, 'replay-page.png'), await page.screenshot({fullPage: false}));
      assert.doesNotMatch(await page.locator('#replay-label').textContent(), /^t = 0\.000 s/);

      // The given trajectory: robot and box in their colours.
      await page.selectOption('#replay-pick', '2');
      await page.waitForTimeout(300);
      const counts = await pixels(page, (await canvas.screenshot()).toString('base64'));
      assert.ok(counts.red > 20, `hard muscle pixels: ${JSON.stringify(counts)}`);
      assert.ok(counts.blue > 20, `bone pixels: ${JSON.stringify(counts)}`);
      assert.ok(counts.yellow > 200, `box pixels: ${JSON.stringify(counts)}`);
      assert.ok(counts.orange > 20, `soft muscle pixels: ${JSON.stringify(counts)}`);
      // The slider seeks (and pauses playback, so the label cannot move on between the reads).
      const seek = async (frame) => {
        await page.evaluate((f) => {
          const s = document.getElementById('replay-time');
          s.value = String(f);
          s.dispatchEvent(new Event('input'));
        }, frame);
        return page.locator('#replay-label').textContent();
      };
      const t0 = await seek(0);
      const t1 = await seek(2);
      assert.match(t0, /^t = 0\.000 s/);
      assert.match(t1, /^t = 0\.06[67] s/);

      // The multi-target replay: five boxes, the current target in its colour, the others greyed
      // alike; at the end another box is the target. The key names the materials and the boxes.
      await page.selectOption('#replay-pick', '1');
      await page.waitForTimeout(300);
      const shown = async (frame) => {
        await seek(frame);
        return canvas.evaluate((c) => ({target: Number(c.dataset.target), colours: c.dataset.boxColours.split(' ')}));
      };
      const frames = Number(await page.locator('#replay-time').getAttribute('max')) + 1;
      for (const frame of [0, frames - 1]) {
        const {target, colours} = await shown(frame);
        assert.equal(colours.length, 5, colours.join(' '));
        const others = colours.filter((c, b) => b !== target);
        assert.equal(new Set(others).size, 1, `frame ${frame}: the boxes that are not the target differ: ${colours}`);
        assert.notEqual(colours[target], others[0], `frame ${frame}: the target ${target} looks like the others`);
        writeFileSync(join(artifacts, `replay-multi-target-${frame}.png`), await canvas.screenshot());
      }
      assert.equal((await shown(0)).target, 0);
      assert.notEqual((await shown(frames - 1)).target, 0);
      const key = await page.locator('#replay-key').textContent();
      assert.match(key, /box \(outlined; the current target black, others greyed\)/);
      assert.match(key, /hard muscle|soft muscle|bone|fat/);
      assert.deepEqual(errors, []);
    } finally {
      await b.close();
    }
  } finally {
    rmSync(dir, {recursive: true, force: true});
  }
});
