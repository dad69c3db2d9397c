// Soak (issue 19; not part of scripts/test): every scene plays for a long
// session in Debian's Chromium while the wasm memory, the JS heap, the
// steps and the worst frame are sampled. A diverged run is reset and
// played again, as a student would. Prints one JSON line per sample and a
// Markdown table at the end (BENCHMARKS.md keeps it).
// Usage: node scripts/soak.mjs [--minutes M per scene] [--scenes a,b] [--urls "?scene=..;?scene=.."]
// Needs dist/ built (trunk build --release); serves it itself on loopback.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';

const arg = (name, dflt) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : dflt;
};
const MINUTES = Number(arg('minutes', '2'));
const SAMPLE_S = 10;
const PORT = 8183;
const server = spawn('node', ['tests/e2e/serve.mjs', 'dist', String(PORT)], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 800));
const base = `http://127.0.0.1:${PORT}/`;

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--enable-precise-memory-info', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-dev-shm-usage'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(base);
const scenes = (arg('scenes', '') || (await page.locator('a.card').evaluateAll((cs) => cs.map((c) => c.dataset.scene))).join(','))
  .split(',').map((s) => `?scene=${s}`);
const urls = arg('urls', '') ? arg('urls').split(';') : scenes;

// Watches requestAnimationFrame gaps: the longest since the last reading.
const watchFrames = () => {
  window.__worst = 0;
  let last = performance.now();
  const tick = (t) => { window.__worst = Math.max(window.__worst, t - last); last = t; requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
};
const sample = () => page.evaluate(() => {
  const worst = window.__worst;
  window.__worst = 0;
  return {
    wasm: window.wasmBindings.memory_bytes(),
    heap: performance.memory.usedJSHeapSize,
    steps: Number(document.querySelector('canvas#figure').dataset.steps),
    worst_frame_ms: worst,
  };
});

const rows = [];
for (const url of urls) {
  await page.goto(base + url);
  await page.locator('canvas#figure[data-steps]').waitFor({ timeout: 120_000 });
  await page.evaluate(watchFrames);
  const play = page.locator('#play');
  const samples = [];
  let resets = 0;
  const end = Date.now() + MINUTES * 60_000;
  while (Date.now() < end) {
    if (await play.isEnabled() && (await play.innerText()) === 'Play') await play.click();
    if (!(await play.isEnabled()) && await page.locator('#reset').isEnabled()) {
      // Diverged, or a still view: reset and go on (a still view stays still).
      const diverged = (await page.locator('#status-text').innerText().catch(() => '')).includes('diverged');
      if (diverged) { await page.locator('#reset').click(); resets += 1; }
    }
    await page.waitForTimeout(SAMPLE_S * 1000);
    const s = await sample();
    samples.push(s);
    console.log(JSON.stringify({ url, ...s }));
  }
  const warm = samples[Math.min(1, samples.length - 1)];
  const last = samples.at(-1);
  const mb = (b) => (b / 2 ** 20).toFixed(1);
  rows.push(`| ${url} | ${last.steps} | ${resets} | ${mb(warm.wasm)} → ${mb(last.wasm)} | ${mb(warm.heap)} → ${mb(last.heap)} | ${Math.max(...samples.slice(1).map((s) => s.heap)) > 1.5 * warm.heap ? 'grew' : 'flat'} | ${Math.max(...samples.map((s) => s.worst_frame_ms)).toFixed(0)} |`);
}
console.log(`\n${MINUTES} min per scene, sampled every ${SAMPLE_S} s; Chromium ${browser.version()}\n`);
console.log('| page | steps | resets | wasm MB (after 20 s → end) | JS heap MB (after 20 s → end) | heap | worst frame ms |');
console.log('|---|---|---|---|---|---|---|');
for (const r of rows) console.log(r);
await browser.close();
server.kill();
