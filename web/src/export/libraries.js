// The encoders' npm packages, vendored into public/vendor/ by the scripts (scripts/lib.sh
// vendor_libraries) and loaded only when the animator exports: the page's start-up and module
// size do not grow with them, and nothing is fetched from the network.
const loaded = new Map();

function load(file) {
  if (!loaded.has(file)) loaded.set(file, import(`/vendor/${file}`));
  return loaded.get(file);
}

export const zipLibrary = () => load('fflate.js');        // fflate: zip archives
export const gifLibrary = () => load('gifenc.js');        // gifenc: GIF palettes and frames
export const videoLibrary = () => load('mediabunny.js');  // mediabunny: WebM / MP4 over WebCodecs
