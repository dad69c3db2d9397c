// A course page embeds a scene in an iframe and drives it with www/embed.js
// (postMessage): steps, parameters, play/pause, errors named.
import { test, expect } from './fixtures.mjs';

test('an embedding page drives the scene and reads its state by postMessage', async ({ watched }) => {
  const { page, errors, outside } = watched;
  await page.goto('./'); // the served origin, so the host page's paths resolve
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="lab" src="/?scene=stability&embed=1" width="900" height="600" title="lab"></iframe>
    <script src="/embed.js"></script>`);
  await page.evaluate(() => {
    window.states = [];
    window.problems = [];
    window.lab = ParticleLab.attach(document.getElementById('lab'),
      (s) => states.push(s), (e) => problems.push(e), (n) => problems.push(n.join('; ')));
  });
  const last = () => page.evaluate(() => window.states.at(-1) || null);
  const problems = () => page.evaluate(() => window.problems.join(' | '));

  await page.evaluate(() => lab.step(5));
  await expect.poll(async () => (await last())?.steps).toBe(5);
  const state = await last();
  expect(state.scene).toBe('stability');
  expect(state.status).toBe('ok');
  expect(Object.keys(state.observables).length).toBeGreaterThan(0);

  await page.evaluate(() => lab.set({ dt: 0.25, scheme: ['rk4', 'euler'] }));
  await expect.poll(async () => (await last())?.params.dt).toBe(0.25);
  expect((await last()).steps).toBe(0);
  expect((await last()).params.scheme.sort()).toEqual(['euler', 'rk4']);

  await page.evaluate(() => lab.set({ dt: 'abc' }));
  await expect.poll(problems).toContain("dt: 'abc'");
  await page.evaluate(() => document.getElementById('lab').contentWindow.postMessage({ target: 'particle-lab', type: 'jump' }, '*'));
  await expect.poll(problems).toContain("unknown message type 'jump'");

  await page.evaluate(() => lab.play());
  await expect.poll(async () => (await last())?.steps, { timeout: 10_000 }).toBeGreaterThan(3);
  await page.evaluate(() => lab.pause());
  await expect.poll(async () => (await last())?.playing).toBe(false);
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});
