// The studio offline: after its first load the page hands this worker the list of everything it
// loaded (modules, the wasm module, styles, examples, the export encoders), which is cached;
// from then on every GET of this origin goes to the network first (so a new build is seen at
// once) and falls back to the cache when the network is not there.
const CACHE = 'inkbetween-v1';

self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (e) => e.waitUntil(self.clients.claim()));

self.addEventListener('message', (e) => {
  if (e.data?.type !== 'cache') return;
  const urls = [...new Set(e.data.urls)].filter((u) => new URL(u).origin === self.location.origin);
  e.waitUntil(caches.open(CACHE)
    .then((cache) => Promise.all(urls.map((u) => cache.add(new Request(u, { cache: 'reload' })).catch(() => null))))
    .then((done) => e.source?.postMessage({ type: 'cached', count: done.filter((d) => d !== null).length })));
});

self.addEventListener('fetch', (e) => {
  const { request } = e;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  e.respondWith(fetch(request).then((response) => {
    if (response.ok && response.type === 'basic') {
      const copy = response.clone();
      caches.open(CACHE).then((cache) => cache.put(request, copy));
    }
    return response;
  }).catch(() => caches.match(request, { ignoreSearch: true })
    .then((hit) => hit ?? (request.mode === 'navigate' ? caches.match('/') : undefined))
    .then((hit) => hit ?? Response.error())));
});
