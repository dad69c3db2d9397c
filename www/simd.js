// Whether this browser runs WebAssembly SIMD (simd128), which the build
// requires (.cargo/config.toml): every browser the app supports has it
// (Chromium 91+, Firefox 89+, Safari 16.4+). The probe is the smallest
// module using it, () -> v128 { i8x16.splat(i32.const 0) }: a browser
// without simd128 refuses to validate it. A classic script, so it runs
// before the page's module loader; the element imports it for the same
// answer. Without simd128 the page shows why instead of a broken app.
(() => {
  const probe = new Uint8Array([
    0, 97, 115, 109, 1, 0, 0, 0, // "\0asm", version 1
    1, 5, 1, 96, 0, 1, 123, // type section: () -> v128
    3, 2, 1, 0, // one function of that type
    10, 8, 1, 6, 0, 65, 0, 253, 15, 11, // code: i32.const 0, i8x16.splat, end
  ]);
  let missing = '';
  if (typeof WebAssembly !== 'object') {
    missing = 'particle-lab needs WebAssembly, which this browser does not run.';
  } else if (!WebAssembly.validate(probe)) {
    missing = 'particle-lab needs WebAssembly SIMD (simd128), which this browser does not have. '
      + 'It runs in Chrome and Edge 91 or later, Firefox 89 or later and Safari 16.4 or later '
      + '(iOS 16.4): please update this browser or open the page in one of those.';
  }
  globalThis.particleLabSimd = { missing };
  const app = typeof document === 'object' && document.getElementById('app');
  if (missing && app) {
    app.textContent = missing;
    app.setAttribute('role', 'alert');
    app.className = 'unsupported';
  }
})();
