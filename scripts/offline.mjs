// dist/offline.html: the whole app in one file, for a course's
// downloadable zip. Browsers refuse module scripts and fetch() from file://
// pages, so the package's module is inlined, the .wasm is inlined as base64
// and handed to init() as bytes, and the stylesheet is inlined: the file
// works opened from disk (file:///.../offline.html?scene=stability) and
// makes no request at all. Usage: node scripts/offline.mjs PKG_DIR OUT_FILE
import fs from 'node:fs';
import path from 'node:path';

const [pkg, out] = process.argv.slice(2);
const js = fs.readFileSync(path.join(pkg, 'particle_lab.js'), 'utf8');
const wasm = fs.readFileSync(path.join(pkg, 'particle_lab_bg.wasm')).toString('base64');
const css = fs.readFileSync(path.join(pkg, 'style.css'), 'utf8');
const simd = fs.readFileSync(path.join(pkg, 'simd.js'), 'utf8');
if (!/async function __wbg_init\(/.test(js) || !/export function start\(/.test(js)) {
  throw new Error('particle_lab.js no longer has __wbg_init and start(): update scripts/offline.mjs');
}
// "</script" must not appear inside the inline script.
const safe = (s) => s.replace(/<\/script/gi, '<\\/script');
const html = `<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <meta name="viewport" content="width=device-width, initial-scale=1">
  <title>particle-lab: simulations using particles (offline)</title>
  <link rel="icon" href="data:,">
  <style>${css}</style>
</head>
<body>
  <main id="app"></main>
  <noscript>particle-lab needs JavaScript and WebAssembly to run its scenes.</noscript>
  <script>
${safe(simd)}
  </script>
  <script type="module">
if (globalThis.particleLabSimd.missing) throw new Error(globalThis.particleLabSimd.missing);
${safe(js)}
const bytes = Uint8Array.from(atob("${wasm}"), (c) => c.charCodeAt(0));
await __wbg_init({ module_or_path: bytes });
start();
  </script>
</body>
</html>
`;
fs.writeFileSync(out, html);
console.log(`offline: ${out} (${(html.length / 1e6).toFixed(1)} MB)`);
