// Two explorers of a plane cubic Bézier curve, drawn in the browser (anywidget ES module).
//
// The kernel sends M, M' and M'' (the curve and its derivatives at fixed parameters are
// M P); a drag or an arrow key moves a point, the page redraws at once and sends the points
// back at most every sync_ms milliseconds and when the move ends.
//
// mode "canonical": the Stone-DeRose map, whose regions the kernel sends in the canonical
//   frame, is drawn in the frame of P0, P1, P2 (the inverse of the affine map sending them
//   to (0, 0), (0, 1), (1, 1)), so the region under P3 is the class of the cubic.
// mode "offset": the exact offset C + d N (N = (-y', x') / |C'|) at the distance of a
//   slider, with the samples where d kappa >= 1 (the offset has turned back) marked.

// The shared parts (node, viewMap, throttle, attachHandles, ...) are handles.js's.

const WIDTH = 520;
const HEIGHT = 420;
const NAMES = ["P0", "P1", "P2", "P3"];

function multiply(rows, points) {
  return rows.map((row) => {
    let x = 0;
    let y = 0;
    for (let i = 0; i < row.length; i++) {
      x += row[i] * points[i][0];
      y += row[i] * points[i][1];
    }
    return [x, y];
  });
}

// The canonical fourth point of (P0, P1, P2, P3), or null when P0, P1, P2 are collinear:
// the affine map A with A (P1 - P0) = (0, 1) and A (P2 - P0) = (1, 1), applied to P3 - P0
// (course.interrogation.canonical_point).
function canonicalPoint(p) {
  const a = [p[1][0] - p[0][0], p[1][1] - p[0][1]];
  const b = [p[2][0] - p[0][0], p[2][1] - p[0][1]];
  const det = a[0] * b[1] - b[0] * a[1];
  let size = 0;
  for (const q of p) size = Math.max(size, Math.abs(q[0] - p[0][0]), Math.abs(q[1] - p[0][1]));
  if (Math.abs(det) <= 1e-12 * Math.max(size * size, 1e-300)) return null;
  const r = [p[3][0] - p[0][0], p[3][1] - p[0][1]];
  // coordinates (s, t) of r in the basis (a, b); then A r = s (0, 1) + t (1, 1)
  const s = (r[0] * b[1] - b[0] * r[1]) / det;
  const t = (a[0] * r[1] - r[0] * a[1]) / det;
  return [t, s + t];
}

// The class of the cubic whose canonical fourth point is (x, y): the same inequalities as
// course.interrogation.canonical_regions.
function regionOf(x, y) {
  if (y > 1) return "single inflection";
  if (x > 1) return "arch";
  const cusp = (-x * x + 2 * x + 3) / 4;
  if (Math.abs(y - cusp) <= 1e-9 * Math.max(1, Math.abs(cusp))) return "cusp";
  if (y > cusp) return "double inflection";
  const loop = x <= 0 ? (-x * x + 3 * x) / 3 : (Math.sqrt(3 * (4 * x - x * x)) - x) / 2;
  return y >= loop ? "loop" : "arch";
}

function classify(points) {
  for (const candidate of [points, points.slice().reverse()]) {
    const c = canonicalPoint(candidate);
    if (c) return { region: regionOf(c[0], c[1]), canonical: candidate === points ? c : null };
  }
  return { region: null, canonical: null };
}

function render({ model, el }) {
  const theme = model.get("theme");
  const roles = theme.roles;
  const mode = model.get("mode");
  const M = model.get("curve_matrix");
  const M1 = model.get("d1_matrix");
  const M2 = model.get("d2_matrix");
  let points = model.get("points").map((p) => [p[0], p[1]]);
  let distance = mode === "offset" ? model.get("distance") : 0;

  const map = viewMap(model.get("view"), WIDTH, HEIGHT);
  const { sx, sy } = map;
  const pathOf = (xy) => xy.map((p, j) => `${j ? "L" : "M"}${sx(p[0]).toFixed(2)},` +
    `${sy(p[1]).toFixed(2)}`).join("");

  const { root, svg } = explorerRoot(model, {
    className: "course-svg-explorer course-cubic-explorer", idPrefix: "course-cubic-",
    width: WIDTH, height: HEIGHT });

  // ---- the map (canonical mode): one path per region, and the cusp parabola
  const regions = mode === "canonical" ? model.get("regions") : [];
  const colours = mode === "canonical" ? model.get("region_colours") : {};
  const mapGroup = node("g", { class: "course-map" }, svg);
  const regionPaths = regions.map((r) => (r.polygon
    ? node("path", { class: "course-region", "data-region": r.name, fill: colours[r.name],
      "fill-opacity": 0.28, stroke: "none" }, mapGroup)
    : node("path", { class: "course-cusp-curve", fill: "none", stroke: colours.cusp,
      "stroke-width": 1.5 }, mapGroup)));
  const regionLabels = regions.map((r) => {
    const text = node("text", { class: "course-region-label", "font-size": 12,
      "text-anchor": "middle", fill: theme.neutrals.dark, "pointer-events": "none" }, mapGroup);
    text.textContent = r.polyline ? "cusp curve" : r.name;
    return text;
  });

  const polygon = node("path", { class: "course-polygon", fill: "none",
    stroke: roles.control_graph.color, "stroke-width": roles.control_graph.width,
    "stroke-dasharray": roles.control_graph.dash
      ? roles.control_graph.dash.map((d) => d * roles.control_graph.width).join(" ")
      : "none" }, svg);
  const offsetPath = node("path", { class: "course-offset", fill: "none",
    stroke: roles.construction.color, "stroke-width": roles.curve.width * 0.8,
    "stroke-dasharray": "7 3" }, svg);
  const offsetName = node("text", { class: "course-offset-name", "font-size": 12,
    fill: roles.construction.color, "pointer-events": "none" }, svg);
  offsetName.textContent = mode === "offset" ? "offset" : "";
  const curvePath = node("path", { class: "course-curve", fill: "none",
    stroke: roles.curve.color, "stroke-width": roles.curve.width,
    "stroke-linecap": "round" }, svg);
  const cuspGroup = node("g", { class: "course-cusped" }, svg);
  const cuspDots = [];
  const pointGroup = node("g", { class: "course-points" }, svg);
  const handles = points.map((_, i) => pointHandle(roles.control_points, i, pointGroup));
  const nameTags = points.map((_, i) => {
    const text = node("text", { class: "course-point-name", "font-size": 12,
      fill: theme.neutrals.dark, "pointer-events": "none", "aria-hidden": "true" }, pointGroup);
    text.textContent = NAMES[i];
    return text;
  });
  const ring = focusRing(roles.selection, svg);

  let slider = null;
  if (mode === "offset") {
    const [lo, hi] = model.get("distance_range");
    const wrap = document.createElement("label");
    wrap.style.display = "block";
    wrap.style.fontSize = "13px";
    const input = document.createElement("input");
    input.type = "range";
    input.min = lo;
    input.max = hi;
    input.step = model.get("distance_step");
    input.value = distance;
    input.className = "course-distance";
    input.setAttribute("aria-label", "offset distance d");
    const text = document.createElement("span");
    wrap.append("offset distance d ", input, text);
    root.appendChild(wrap);
    slider = { input, text };
    input.addEventListener("input", () => {
      distance = Number(input.value);
      draw();
      model.set("distance", distance);
      model.save_changes();
    });
  }

  // The state in words, for everyone (and read out by screen readers as it changes).
  const readout = document.createElement("div");
  readout.className = "course-svg-readout";
  readout.setAttribute("aria-live", "polite");
  readout.style.fontSize = "14px";
  readout.style.color = theme.neutrals.dark;
  root.appendChild(readout);
  const hint = document.createElement("div");
  hint.className = "course-svg-hint";
  hint.style.fontSize = "13px";
  hint.style.color = theme.neutrals.mid;
  root.appendChild(hint);

  let report = {};

  function drawMap() {
    // canonical (cx, cy) -> P0 + (P1 - P0)(cy - cx) + (P2 - P0) cx
    const [p0, p1, p2] = points;
    const back = (c) => [p0[0] + (p1[0] - p0[0]) * (c[1] - c[0]) + (p2[0] - p0[0]) * c[0],
      p0[1] + (p1[1] - p0[1]) * (c[1] - c[0]) + (p2[1] - p0[1]) * c[0]];
    const usable = canonicalPoint(points) !== null;
    regions.forEach((r, k) => {
      if (!usable) {
        regionPaths[k].setAttribute("display", "none");
        return;
      }
      regionPaths[k].removeAttribute("display");
      const xy = (r.polygon || r.polyline).map(back);
      regionPaths[k].setAttribute("d", pathOf(xy) + (r.polygon ? "Z" : ""));
      const [ax, ay] = back(r.anchor);
      regionLabels[k].setAttribute("x", sx(ax).toFixed(1));
      regionLabels[k].setAttribute("y", sy(ay).toFixed(1));
    });
    regionLabels.forEach((text) => {
      if (usable) text.removeAttribute("display");
      else text.setAttribute("display", "none");
    });
  }

  function drawOffset(curve) {
    const d1 = multiply(M1, points);
    const d2 = multiply(M2, points);
    const offset = [];
    const cusped = [];
    curve.forEach((c, j) => {
      const [dx, dy] = d1[j];
      const speed = Math.hypot(dx, dy) || 1e-300;
      const kappa = (dx * d2[j][1] - dy * d2[j][0]) / speed ** 3;
      const o = [c[0] - distance * dy / speed, c[1] + distance * dx / speed];
      offset.push(o);
      if (distance * kappa >= 1) cusped.push(o);
    });
    offsetPath.setAttribute("d", pathOf(offset));
    offsetName.setAttribute("x", (sx(offset[0][0]) - 10).toFixed(2));
    offsetName.setAttribute("y", (sy(offset[0][1]) - 8).toFixed(2));
    offsetName.setAttribute("text-anchor", "end");
    const step = Math.max(1, Math.floor(cusped.length / 40));
    let used = 0;
    for (let j = 0; j < cusped.length; j += step) {
      if (!cuspDots[used]) {
        cuspDots[used] = node("circle", { class: "course-cusp-dot", r: 3,
          fill: model.get("cusp_colour") }, cuspGroup);
      }
      cuspDots[used].setAttribute("cx", sx(cusped[j][0]).toFixed(2));
      cuspDots[used].setAttribute("cy", sy(cusped[j][1]).toFixed(2));
      cuspDots[used].removeAttribute("display");
      used += 1;
    }
    for (let k = used; k < cuspDots.length; k++) cuspDots[k].setAttribute("display", "none");
    report = { offset, cusped: cusped.length > 0, distance };
    if (slider) slider.text.textContent = ` ${distance.toFixed(2)}`;
    readout.textContent = cusped.length
      ? `d = ${distance.toFixed(2)}: d times the curvature reaches 1, so the offset turns ` +
        "back between two cusps (round dots)."
      : `d = ${distance.toFixed(2)}: the offset has no cusp.`;
  }

  function draw() {
    const curve = multiply(M, points);
    curvePath.setAttribute("d", pathOf(curve));
    polygon.setAttribute("d", pathOf(points));
    if (mode === "canonical") {
      drawMap();
      const found = classify(points);
      report = { curve, ...found };
      const where = found.canonical
        ? `P3 lands at (${found.canonical[0].toFixed(2)}, ${found.canonical[1].toFixed(2)}) ` +
          "in the canonical frame"
        : "P0, P1, P2 are collinear, so the map is read from the other end";
      readout.textContent = found.region
        ? `Class: ${found.region}. ${where}.`
        : "All four points lie on a line: the cubic has no class.";
    } else {
      drawOffset(curve);
      report.curve = curve;
    }
    handles.forEach((circle, i) => {
      circle.setAttribute("cx", sx(points[i][0]).toFixed(2));
      circle.setAttribute("cy", sy(points[i][1]).toFixed(2));
      circle.setAttribute("aria-label", pointName(NAMES[i], points[i]));
      nameTags[i].setAttribute("x", (sx(points[i][0]) + 8).toFixed(2));
      nameTags[i].setAttribute("y", (sy(points[i][1]) - 8).toFixed(2));
      if (document.activeElement === circle) {
        ring.setAttribute("cx", circle.getAttribute("cx"));
        ring.setAttribute("cy", circle.getAttribute("cy"));
      }
    });
  }

  // ---- sending the points to the kernel: at most every sync_ms, and at the end; the
  // mouse, pen or finger, and the arrow keys (Shift: ten steps)
  const { sync, lastSent, cancel } = throttle(() => {
    model.set("points", points.map((p) => [p[0], p[1]]));
    model.save_changes();
  }, Math.max(model.get("sync_ms") || SYNC_MS, SYNC_MS));
  const pointer = attachHandles(svg, handles, { map, points: () => points, draw, sync,
    say: (text) => {
      hint.textContent = text;
    },
    name: (i) => NAMES[i], step: () => model.get("step"), ring,
    win: el.ownerDocument.defaultView });

  const onPoints = () => {
    if (pointer.dragging() >= 0) return;
    const incoming = model.get("points");
    if (incoming.length !== points.length) return;
    points = incoming.map((p) => [p[0], p[1]]);
    draw();
  };
  const onDistance = () => {
    distance = model.get("distance");
    if (slider) slider.input.value = distance;
    draw();
  };
  model.on("change:points", onPoints);
  model.on("change:distance", onDistance);

  root.courseCubic = {
    ...pointer.probe,
    region: () => report.region ?? null,
    canonical: () => report.canonical ?? null,
    cusped: () => report.cusped ?? null,
    curve: () => report.curve,
    offset: () => report.offset ?? null,
    lastSent,
  };
  el.appendChild(root);
  draw();
  hint.textContent = HINT;
  return () => {
    cancel();
    pointer.detach();
    model.off("change:points", onPoints);
    model.off("change:distance", onDistance);
  };
}

export default { render };
