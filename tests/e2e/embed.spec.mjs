// A course page embeds a scene in an iframe and drives it with www/embed.js
// (postMessage): steps, parameters, play/pause, errors named.
import { test, expect, sceneReady } from './fixtures.mjs';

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

test("the README's example works: commands given before the frame has loaded are queued, not lost", async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./');
  // attach, set and play in the same script that creates the frame, as the README does.
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="lab" src="/?scene=stability&embed=1" width="960" height="640" title="lab"></iframe>
    <script src="/embed.js"></script>
    <script>
      window.states = []; window.problems = [];
      const lab = ParticleLab.attach(document.getElementById('lab'),
        (s) => states.push(s), (e) => problems.push(e), (n) => problems.push(n.join('; ')));
      lab.set({ dt: 0.25, scheme: 'position_verlet' });
      lab.step(3);
      lab.ready.then((scene) => { window.readyScene = scene; });
    </script>`);
  await expect.poll(() => page.evaluate(() => window.readyScene)).toBe('stability');
  await expect.poll(() => page.evaluate(() => window.states.at(-1)?.steps)).toBe(3);
  const last = await page.evaluate(() => window.states.at(-1));
  expect(last.params.dt).toBe(0.25);
  const problems = await page.evaluate(() => window.problems.join(' | '));
  expect(problems).toContain("'position_verlet' is not an option");
  expect(errors).toEqual([]);
});

test('a frame that never answers gets the undelivered commands reported', async ({ watched }) => {
  const { page } = watched;
  await page.goto('./');
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="lab" srcdoc="<p>not a scene</p>" title="lab"></iframe>
    <script src="/embed.js"></script>
    <script>
      window.problems = [];
      const lab = ParticleLab.attach(document.getElementById('lab'), { onError: (e) => problems.push(e), timeoutMs: 1500 });
      lab.play();
      lab.step(2);
    </script>`);
  await expect.poll(() => page.evaluate(() => window.problems.join(' | '))).toContain('not delivered: play, step');
});

test('embed=1 is chrome-less: the figure and a compact bar fill a 960 x 640 frame', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 960, height: 640 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('./?scene=lyapunov&embed=1');
  await sceneReady(page);
  // Nothing scrolls: the whole scene is on the first screen.
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  expect(height).toBeLessThanOrEqual(640);
  const canvas = await page.locator('canvas#figure').boundingBox();
  expect(canvas.width).toBeGreaterThan(900);
  await expect(page.locator('#readouts')).toBeHidden();
  await expect(page.locator('#parameters')).toBeHidden();
  await page.locator('#show-readouts').click();
  await expect(page.locator('#readouts')).toBeVisible();
  await expect(page.locator('#show-readouts')).toHaveAttribute('aria-expanded', 'true');
  await expect(page.locator('#open-full')).toHaveAttribute('href', /scene=lyapunov/);
  expect(errors).toEqual([]);
  await context.close();
});

test('controls= poses one question: only those parameters are shown', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./?scene=stability&embed=1&controls=dt,scheme,bogus');
  await sceneReady(page);
  await expect(page.locator('#parameters .control')).toHaveCount(2);
  await expect(page.locator('#param-dt')).toBeVisible();
  await expect(page.locator('#param-alpha_re')).toHaveCount(0);
  await expect(page.locator('#notices')).toContainText("controls: unknown parameter 'bogus'");
  await page.locator('#param-dt').fill('0.25');
  await page.locator('#param-dt').press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('controls')).toBe('scheme,dt');
  expect(errors).toEqual([]);
});

test('inside a frame: fullscreen only where allowed, Share and Embed never throw', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./');
  // Another origin (localhost is not 127.0.0.1), as a course site would be.
  const other = new URL(page.url()).href.replace('127.0.0.1', 'localhost');
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="plain" src="${other}?scene=stability&embed=1" width="960" height="640" title="plain"></iframe>
    <iframe id="allowed" src="${other}?scene=stability&embed=1" width="960" height="640" title="allowed" allowfullscreen></iframe>`);
  const plain = page.frameLocator('#plain');
  const allowed = page.frameLocator('#allowed');
  await plain.locator('canvas#figure[data-steps]').waitFor();
  await allowed.locator('canvas#figure[data-steps]').waitFor();
  await expect(plain.locator('#fullscreen')).toBeDisabled();
  await expect(plain.locator('#fullscreen')).toHaveAttribute('title', /allowfullscreen/);
  await expect(allowed.locator('#fullscreen')).toBeEnabled();
  // Share is not on the compact bar of an embed; on a full page in a frame it must not throw.
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="full" src="${other}?scene=stability" width="1200" height="800" title="full"></iframe>`);
  const full = page.frameLocator('#full');
  await full.locator('canvas#figure[data-steps]').waitFor();
  await full.locator('#share').click();
  await expect(full.locator('#share-link')).toHaveValue(/scene=stability/);
  await full.locator('#embed').click();
  await expect(full.locator('#embed-code')).toHaveValue(/allowfullscreen/);
  await page.waitForTimeout(300);
  expect(errors).toEqual([]);
});

test('origin= obeys only the named pages; malformed messages are answered; sandbox="allow-scripts" works', async ({ watched }) => {
  const { page, errors } = watched;
  await page.goto('./');
  await page.setContent(`<!doctype html><link rel="icon" href="data:,">
    <iframe id="strict" src="/?scene=stability&embed=1&origin=https://course.example" width="600" height="400" title="strict"></iframe>
    <iframe id="boxed" sandbox="allow-scripts" src="/?scene=stability&embed=1" width="600" height="400" title="boxed"></iframe>
    <script src="/embed.js"></script>`);
  await page.evaluate(() => {
    window.problems = [];
    window.states = [];
    window.addEventListener('message', (e) => {
      if (e.data && e.data.type === 'error') problems.push(e.data.message);
    });
    window.boxed = ParticleLab.attach(document.getElementById('boxed'), (s) => states.push(s), (e) => problems.push(e));
  });
  await page.frameLocator('#strict').locator('canvas#figure[data-steps]').waitFor();
  // The strict frame posts only to its trusted origin: this page hears nothing, and its commands are refused.
  await page.evaluate(() => document.getElementById('strict').contentWindow.postMessage({ target: 'particle-lab', type: 'step', n: 3 }, '*'));
  await page.waitForTimeout(500);
  await expect(page.frameLocator('#strict').locator('#obs-steps')).toHaveText('0');
  // The sandboxed frame (an opaque origin) runs and obeys.
  await page.evaluate(() => boxed.step(2));
  await expect.poll(() => page.evaluate(() => window.states.at(-1)?.steps)).toBe(2);
  await page.evaluate(() => document.getElementById('boxed').contentWindow.postMessage({ target: 'particle-lab', type: 'set' }, '*'));
  await expect.poll(() => page.evaluate(() => window.problems.join(' | '))).toContain("a 'set' message needs");
  expect(errors).toEqual([]);
});
