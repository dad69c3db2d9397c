// The build requires WebAssembly SIMD (simd128). A browser without it must
// get a clear message, not a blank or broken page: the app page, the
// course-page element and offline.html each say so. A browser without
// simd128 is stood in for by a WebAssembly that validates and compiles
// nothing (as such a browser treats the app's module), installed before any
// script runs.
import { test, expect, sceneReady } from './fixtures.mjs';
import { fileURLToPath } from 'node:url';

const withoutSimd = () => {
  const refuse = () => Promise.reject(new WebAssembly.CompileError('simd128 is not supported'));
  Object.assign(WebAssembly, {
    validate: () => false, compile: refuse, compileStreaming: refuse, instantiate: refuse, instantiateStreaming: refuse,
  });
};
const SAYS = /needs WebAssembly SIMD \(simd128\).*Chrome and Edge 91.*Firefox 89.*Safari 16\.4/;

test('this browser passes the probe, and the app runs', async ({ page }) => {
  await page.goto('./?scene=stability');
  await sceneReady(page);
  expect(await page.evaluate(() => globalThis.particleLabSimd.missing)).toBe('');
});

test('without simd128 the app page says what it needs and where it runs', async ({ page }) => {
  await page.addInitScript(withoutSimd);
  await page.goto('./?scene=md');
  const app = page.locator('#app');
  await expect(app).toHaveText(SAYS);
  await expect(app).toHaveAttribute('role', 'alert');
  await expect(page.locator('canvas')).toHaveCount(0);
  await expect(page.locator('body')).not.toContainText(/undefined|NaN/);
});

test('without simd128 the course-page element and offline.html say so too', async ({ page }) => {
  await page.addInitScript(withoutSimd);
  await page.goto('./?scene=stability');
  await page.evaluate(async () => {
    document.body.append(Object.assign(document.createElement('particle-lab-scene'), { id: 'lab' }));
    await import('./pkg/particle-lab-element.js');
  });
  const box = page.locator('particle-lab-scene .particle-lab-root');
  await expect(box).toHaveText(SAYS);
  await expect(box).toHaveAttribute('role', 'alert');
  const file = fileURLToPath(new URL('../../dist/offline.html', import.meta.url));
  await page.goto(`file://${file}?scene=stability`);
  await expect(page.locator('#app')).toHaveText(SAYS);
});
