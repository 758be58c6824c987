// Static explorers: a range input over pictures rendered when the site was built.
// Moving the slider (mouse, touch or arrow keys) shows the matching picture at once.
(function () {
  "use strict";
  function setUp(figure) {
    var slider = figure.querySelector("input.static-explorer-slider");
    var image = figure.querySelector("img.static-explorer-image");
    var readout = figure.querySelector("output");
    if (!slider || !image) { return; }
    var frames = JSON.parse(slider.dataset.frames);
    var labels = JSON.parse(slider.dataset.labels);
    var base = image.alt.replace(/, [^,]*$/, "");
    var control = slider.getAttribute("aria-label");
    frames.forEach(function (src) { var preload = new Image(); preload.src = src; });
    function show() {
      var k = Number(slider.value);
      image.src = frames[k];
      image.alt = base + ", " + control + " = " + labels[k];
      if (readout) { readout.textContent = labels[k]; }
      slider.setAttribute("aria-valuetext", control + " = " + labels[k]);
    }
    slider.addEventListener("input", show);
    slider.addEventListener("change", show);
  }
  function start() {
    document.querySelectorAll("figure.static-explorer").forEach(setUp);
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
