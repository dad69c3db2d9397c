// The neighbours scene: loads clean; N and method change the counts and
// the picture; the cost-against-N plot fills in.
import { test, expect, sceneReady, canvasPixels, value } from './fixtures.mjs';

test('changing N and method changes the counts and the picture; the cost plot fills in', async ({ watched }) => {
  const { page, errors, outside } = watched;
  await page.goto('./?scene=neighbours');
  await sceneReady(page);
  await page.locator('#step').click();
  const tests400 = await page.locator('#obs-pair_tests').innerText();
  const before = await canvasPixels(page);
  await page.locator('#param-n').fill('1600');
  await page.locator('#param-n').press('Enter');
  await expect.poll(() => canvasPixels(page)).not.toBe(before);
  await page.locator('#step').click();
  await expect(page.locator('#obs-pair_tests')).not.toHaveText(tests400);
  const mesh = await page.locator('#obs-pair_tests').innerText();
  await page.locator('#param-method').selectOption('all_pairs');
  await page.locator('#step').click();
  // All pairs tests exactly N(N-1)/2 (N = 1596: the nearest lattice to 1600).
  const formula = await page.locator('#obs-all_pairs_formula').innerText();
  await expect(page.locator('#obs-pair_tests')).toHaveText(formula);
  expect(mesh).not.toBe(formula);
  await expect.poll(() => value(page, 'cost_progress'), { timeout: 60_000 }).toBe(1);
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});
