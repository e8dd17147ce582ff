/**
 * How much the page's text is scaled (presenter mode, large screens): the root font size over the 15 px it
 * is at 1×. Strokes, marks and text on the canvases, and the plots' margins, scale with it.
 */
export const uiScale = (): number => parseFloat(getComputedStyle(document.documentElement).fontSize) / 15 || 1;
