// rcvsim's pages' own checks, inlined first into each page (report.html, the progress page):
// the browser tests read #rcvsim-status once a page is drawn. data-errors counts every error
// (window.onerror, console.error, a part that threw, a refused load); each page adds what it
// drew (data-canvases, data-nonblank...). This recorder comes before Chart.js and the data, so
// that it also sees them fail.
const RCVSIM_ERRORS = [];
function recordError(text) {
  RCVSIM_ERRORS.push(String(text));
  const status = document.getElementById("rcvsim-status");
  if (status && status.dataset.errors !== undefined) status.dataset.errors = RCVSIM_ERRORS.length;
}
window.onerror = function (message, source, line) {
  recordError(message + (line ? " (line " + line + ")" : ""));
};
window.addEventListener("unhandledrejection", (e) => recordError("unhandled rejection: " + e.reason));
document.addEventListener("securitypolicyviolation", (e) => recordError("refused to load " + e.blockedURI));
(function () {
  const original = console.error;
  console.error = function (...args) {
    recordError(args.map(String).join(" "));
    original.apply(console, args);
  };
})();

// whether a canvas is one flat colour: a chart that drew nothing
function canvasIsBlank(canvas) {
  if (!canvas.width || !canvas.height) return true;
  const pixels = new Uint32Array(canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data.buffer);
  const first = pixels[0];
  for (let i = 1; i < pixels.length; ++i) if (pixels[i] !== first) return false;
  return true;
}

// one part of a page drawn; one that throws is an error, and the rest is drawn still
function part(name, draw) {
  try {
    draw();
  } catch (e) {
    recordError(name + ": " + (e && e.stack ? e.stack.split("\n")[0] : e));
  }
}
