// The diffusion scene: loads clean; switching the shown method changes the
// picture; lowering the overlap eps/h below 1 breaks PSE and SPH; past the
// step limit the run stops with "diverged at step k" and says the limit.
import { test, expect, sceneReady, canvasPixels, value } from './fixtures.mjs';

async function steps(page, n) {
  for (let i = 0; i < n; i++) await page.locator('#step').click();
}

test('the method switch changes the picture and the overlap slider the error', async ({ watched }) => {
  const { page, errors, outside } = watched;
  await page.goto('./?scene=diffusion');
  await sceneReady(page);
  await steps(page, 5);
  await expect.poll(() => value(page, 'pse_error')).toBeGreaterThan(0);
  const overlapping = await value(page, 'pse_error');
  expect(overlapping).toBeLessThan(1e-2);
  // The step limit is estimated in the background: RK4 over 3.886.
  await expect.poll(() => value(page, 'courant_limit'), { timeout: 60_000 }).toBeGreaterThan(0.7);
  const before = await canvasPixels(page);
  await page.locator('#param-method').selectOption('random_walk');
  await expect.poll(() => canvasPixels(page)).not.toBe(before);
  await page.locator('#param-method').selectOption('pse');
  await page.locator('#param-overlap').fill('0.5');
  await page.locator('#param-overlap').press('Enter');
  await sceneReady(page);
  await steps(page, 5);
  // eps/h = 0.5: PSE several times worse, the SPH Laplacian off by O(1).
  await expect.poll(() => value(page, 'pse_error')).toBeGreaterThan(3 * overlapping);
  expect(await value(page, 'sph_error')).toBeGreaterThan(0.5);
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});

test('past the step limit PSE stops with "diverged at step k" and the limit', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./?scene=diffusion&courant=0.8&speed=20');
  await sceneReady(page);
  await page.locator('#play').click();
  await expect(page.locator('#status')).toContainText(
    /diverged at step \d+: pse: .*limit is ν Δt \/ ε² = 0\.71\d and the run had 0\.800/,
    { timeout: 60_000 },
  );
  expect(errors).toEqual([]);
});
