// Working offline: registers the service worker (public/sw.js), hands it everything this page
// loaded plus what it may load later (the examples, the export encoders) to cache, and asks the
// browser to keep the studio's storage (the autosave) rather than evict it under pressure.
const LATER = ['/', '/manifest.webmanifest', '/vendor/fflate.js', '/vendor/gifenc.js', '/vendor/mediabunny.js'];

/// Resolves to {cached, persisted} once the worker has cached the page (or to why not).
export async function goOffline(exampleUrls) {
  const persisted = await navigator.storage?.persist?.().catch(() => false) ?? false;
  if (!('serviceWorker' in navigator)) return { cached: 0, persisted, error: 'no service workers in this browser' };
  try {
    await navigator.serviceWorker.register('/sw.js', { scope: '/' });
    const ready = await navigator.serviceWorker.ready;
    const worker = navigator.serviceWorker.controller ?? ready.active;
    const loaded = performance.getEntriesByType('resource').map((e) => e.name);
    const urls = [location.href, ...loaded, ...LATER, ...exampleUrls].map((u) => new URL(u, location.href).href);
    const cached = await new Promise((resolve) => {
      const onMessage = (e) => {
        if (e.data?.type !== 'cached') return;
        navigator.serviceWorker.removeEventListener('message', onMessage);
        resolve(e.data.count);
      };
      navigator.serviceWorker.addEventListener('message', onMessage);
      worker.postMessage({ type: 'cache', urls });
    });
    return { cached, persisted };
  } catch (e) {
    return { cached: 0, persisted, error: e?.message ?? String(e) };
  }
}
