// Plays a scene page in Debian's Chromium and measures what a student sees:
// animation frames per second and scene steps per frame, over 5 s after a
// 2 s warm-up. Usage: node scripts/bench-frames.mjs URL  (prints JSON)
import { chromium } from '@playwright/test';

const [url] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(url);
await page.locator('canvas#figure[data-steps]').waitFor({ timeout: 120_000 });
await page.locator('#play').click();
const steps = () => page.locator('canvas#figure').evaluate((c) => Number(c.dataset.steps));
const frames = () => page.evaluate(() => new Promise((done) => {
  let n = 0;
  const t0 = performance.now();
  const tick = () => { n += 1; if (performance.now() - t0 < 5000) requestAnimationFrame(tick); else done({ n, ms: performance.now() - t0 }); };
  requestAnimationFrame(tick);
}));
await page.waitForTimeout(2000);
const s0 = await steps();
const f = await frames();
const s1 = await steps();
const fps = (1000 * f.n) / f.ms;
const cost = (name) => page.locator('canvas#figure').evaluate((c, n) => Number(c.dataset[n]), name);
console.log(JSON.stringify({
  url, fps, steps_per_second: (1000 * (s1 - s0)) / f.ms, steps_per_frame: (s1 - s0) / f.n,
  step_ms: await cost('stepMs'), render_ms: await cost('renderMs'), chromium: browser.version(),
}));
await browser.close();
