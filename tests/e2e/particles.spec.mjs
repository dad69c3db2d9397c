// The mollifiers and remeshing scenes: they load clean and react.
import { test, expect, sceneReady, canvasPixels, value } from './fixtures.mjs';

test('mollifiers: loads clean, eps changes the picture, the sweep completes', async ({ watched }) => {
  const { page, errors, outside } = watched;
  await page.goto('./?scene=mollifiers');
  await sceneReady(page);
  await expect(page.locator('#obs-fitted_order')).toBeVisible({ timeout: 60_000 });
  const before = await canvasPixels(page);
  const err = await page.locator('#obs-l2_error').innerText();
  await page.locator('#param-eps').fill('0.5');
  await page.locator('#param-eps').press('Enter');
  await expect.poll(() => canvasPixels(page)).not.toBe(before);
  expect(await page.locator('#obs-l2_error').innerText()).not.toBe(err);
  await page.locator('#param-dimension').selectOption('2');
  await expect(page.locator('#obs-l2_error')).toBeVisible();
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});

test('remeshing: changing the kernel changes the moment plot', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./?scene=remeshing&view=kernels&kernel=linear');
  await sceneReady(page);
  const linear = await canvasPixels(page);
  await page.locator('#param-kernel').selectOption('m4_prime');
  await expect.poll(() => canvasPixels(page)).not.toBe(linear);
  await expect(page.locator('#obs-kernel_moments')).toHaveText('3');
  expect(errors).toEqual([]);
});

test('remeshing: remesh interval 0 against 1 changes the error readout', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./?scene=remeshing&flow=vortex&remesh_every=0&steps=60');
  await sceneReady(page);
  const never = await value(page, 'l2_error');
  await page.goto('./?scene=remeshing&flow=vortex&remesh_every=1&steps=60');
  await sceneReady(page);
  const always = await value(page, 'l2_error');
  expect(never).toBeGreaterThan(1.2 * always);
  await expect(page.locator('#obs-remeshes')).toHaveText('60');
  expect(errors).toEqual([]);
});

test("remeshing: Beale's view reports its iterations and reacts to the overlap", async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./?scene=remeshing&view=beale&overlap=0.8');
  await sceneReady(page);
  await expect(page.locator('#obs-beale_iterations')).toBeVisible();
  const tight = await value(page, 'beale_iterations');
  expect(tight).toBeLessThan(500);
  const before = await canvasPixels(page);
  await page.locator('#param-overlap').fill('1.5');
  await page.locator('#param-overlap').press('Enter');
  await expect(page.locator('#obs-beale_iterations')).toHaveText('500');
  await expect.poll(() => canvasPixels(page)).not.toBe(before);
  expect(errors).toEqual([]);
});
