import { chromium } from '@playwright/test';
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu'] });
const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
await page.goto(process.argv[2]);
await page.locator('canvas#figure[data-steps]').waitFor({ timeout: 120_000 });
await page.waitForTimeout(3000);
await page.screenshot({ path: process.argv[3], fullPage: true });
await browser.close();
