// The 3D replay of report.html in headless Chromium: `evovox report --replay` on the fixed test
// results folder, then the page must load three.js from its inlined copy, play the trajectory
// without errors and draw the robot (red, blue) and the box (yellow) on the canvas.
// Run: npm ci && npm test (in viewer/); EVOVOX_BINARY (default ../build/evovox) and CHROMIUM
// (default /usr/bin/chromium) locate the programs.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {execFileSync} from 'node:child_process';
import {cpSync, existsSync, mkdtempSync, rmSync} from 'node:fs';
import {tmpdir} from 'node:os';
import {dirname, join, resolve} from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const binary = process.env.EVOVOX_BINARY || join(root, 'build', 'evovox');
const browser = process.env.CHROMIUM || '/usr/bin/chromium';

test('report.html replays a trajectory with three.js', {skip: !existsSync(browser) && `no ${browser}`}, async () => {
  const dir = mkdtempSync(join(tmpdir(), 'evovox-replay-'));
  try {
    cpSync(join(root, 'tests/data/report/experiment'), dir, {recursive: true});
    execFileSync(binary, ['report', dir, '--replay', join(root, 'tests/data/report/trajectory.json'),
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
      const shot = (await page.locator('#replay-canvas').screenshot()).toString('base64');
      const counts = await page.evaluate(async (png) => {
        const img = new Image();
        img.src = 'data:image/png;base64,' + png;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width; c.height = img.height;
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        const d = g.getImageData(0, 0, c.width, c.height).data;
        let red = 0, blue = 0, yellow = 0;
        for (let i = 0; i < d.length; i += 4) {
          const [r, gr, bl] = [d[i], d[i + 1], d[i + 2]];
          if (r > 120 && gr < 60 && bl < 60) ++red;
          if (bl > 120 && r < 60 && gr < 80) ++blue;
          if (r > 120 && gr > 100 && bl < 60) ++yellow;
        }
        return {red, blue, yellow};
      }, shot);
      assert.ok(counts.red > 20, `hard muscle pixels: ${JSON.stringify(counts)}`);
      assert.ok(counts.blue > 20, `bone pixels: ${JSON.stringify(counts)}`);
      assert.ok(counts.yellow > 200, `box pixels: ${JSON.stringify(counts)}`);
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
    } finally {
      await b.close();
    }
  } finally {
    rmSync(dir, {recursive: true, force: true});
  }
});
