// Loads ?bench=NAME from a served dist/ in Debian's Chromium and prints the
// table's JSON: the wasm half of scripts/bench.
import { chromium } from '@playwright/test';

const [url] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const page = await browser.newPage();
await page.goto(url);
const out = page.locator('#bench-output[data-json]');
await out.waitFor({ timeout: 600_000 });
console.log(await out.getAttribute('data-json'));
console.error(`chromium ${browser.version()}`);
await browser.close();
