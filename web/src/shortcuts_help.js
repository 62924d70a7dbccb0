// The one-line hint shown when the studio opens on an empty page.
export const shortcutsHelp =
  'Draw with a pen, mouse or finger · P pen · E eraser · V select · [ ] brush size · I eyedropper · Space+drag or two fingers pan · wheel zooms · F fits · 4 / 6 turn, 5 straightens · ? every shortcut';
