// particle-lab's service worker: once the app has been served over http(s),
// every file it fetches from its own folder is kept, so repeat visits work
// offline. Network first (a new build is seen at once), the cache when the
// network fails. Nothing from other origins is touched.
const CACHE = 'particle-lab';

self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (e) => e.waitUntil(self.clients.claim()));

self.addEventListener('fetch', (e) => {
  const request = e.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  e.respondWith((async () => {
    const cache = await caches.open(CACHE);
    try {
      const fresh = await fetch(request);
      if (fresh.ok) await cache.put(request, fresh.clone());
      return fresh;
    } catch (offline) {
      // A page's query (?scene=...) changes nothing of what it loads.
      const kept = await cache.match(request, { ignoreSearch: request.mode === 'navigate' });
      if (kept) return kept;
      throw offline;
    }
  })());
});
