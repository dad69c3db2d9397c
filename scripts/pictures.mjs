// Retakes the README's pictures from the built dist/ (trunk build --release):
// the stability scene at load and the lyapunov scene after 1,300 steps, in
// Debian's Chromium at 1280 x 820. Usage: node scripts/pictures.mjs
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';

const PORT = 8184;
const server = spawn('node', ['tests/e2e/serve.mjs', 'dist', String(PORT)], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 800));
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 820 } });
const shots = [
  ['docs/screenshot.png', '?scene=stability&steps=12'],
  ['docs/lyapunov.png', '?scene=lyapunov&steps=1300'],
];
for (const [path, query] of shots) {
  const steps = new URLSearchParams(query).get('steps');
  await page.goto(`http://127.0.0.1:${PORT}/${query}`);
  await page.locator(`canvas#figure[data-steps="${steps}"]`).waitFor({ timeout: 300_000 });
  await page.waitForTimeout(500);
  await page.screenshot({ path });
  console.log(path);
}
await browser.close();
server.kill();
