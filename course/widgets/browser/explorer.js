// A curve explorer drawn in the browser: the curve is M·P, the kernel only sends M.
//
// The model (anywidget's, or the book's stand-in with the same get/set/on/save_changes)
// holds the control points, a table of settings (each with the curve's matrix M, and
// M', M'' and de Casteljau's level matrices where the explorer shows them), the current
// setting, the view box and the theme (colours and widths from course/plotting/styles.py).
// A drag moves a point here, redraws at once with no kernel round trip, and sends the points
// back at most every 100 ms during the drag and once when it ends.

// The shared parts (node, viewMap, throttle, attachHandles, ...) are handles.js's.

const WIDTH = 520;
const HEIGHT = 390;

// rows (m × n) times points (n × 2), into out (m × 2) as a flat Float64Array.
function multiply(rows, points, out) {
  const m = rows.length;
  const n = points.length;
  for (let j = 0; j < m; j++) {
    const row = rows[j];
    let x = 0;
    let y = 0;
    for (let i = 0; i < n; i++) {
      x += row[i] * points[i][0];
      y += row[i] * points[i][1];
    }
    out[2 * j] = x;
    out[2 * j + 1] = y;
  }
  return out;
}

// The elements of a group, made once and then only moved: a frame changes attributes and
// never adds or removes nodes (front ends such as JupyterLab watch the notebook's nodes, and
// a childList change per frame made their observers lay the page out every frame).
function pool(group) {
  const made = [];
  let used = 0;
  return {
    begin() {
      used = 0;
    },
    take(tag, attrs) {
      let element = made[used];
      if (!element || element.tagName !== tag) {
        element = node(tag, {}, null);
        if (made[used]) group.replaceChild(element, made[used]);
        else group.appendChild(element);
        made[used] = element;
      }
      used += 1;
      for (const [key, value] of Object.entries(attrs)) element.setAttribute(key, value);
      element.removeAttribute("display");
      return element;
    },
    end() {
      for (let k = used; k < made.length; k++) made[k].setAttribute("display", "none");
    },
  };
}

function dashes(role, scale) {
  return role.dash ? role.dash.map((d) => d * scale).join(" ") : "none";
}

function build(model, el) {
  const theme = model.get("theme");
  const roles = theme.roles;
  const labels = model.get("labels");
  const segments = model.get("segments");
  let points = model.get("points").map((p) => [p[0], p[1]]);
  let setting = model.get("setting");
  let lamIndex = model.get("lam_index");

  const map = viewMap(model.get("view"), WIDTH, HEIGHT);
  const { x0, x1, y0, y1, scale, sx, sy } = map;

  const { root, svg, captionId } = explorerRoot(model, { className: "course-svg-explorer",
    idPrefix: "course-svg-", width: WIDTH, height: HEIGHT, caption: true });

  // The curve before the last move made from Python (model "ghost"), faint and dashed.
  const ghost = node("path", { class: "course-ghost", fill: "none",
    stroke: roles.curve.color, "stroke-width": roles.curve.width * 0.7, opacity: 0.35,
    "stroke-dasharray": dashes(roles.control_graph, roles.curve.width) }, svg);
  // The stretch of curve the focused point moves (model "local_control"): the samples
  // whose row of M has a non-zero weight in that point's column.
  const span = node("path", { class: "course-span", fill: "none", stroke: roles.span.color,
    "stroke-width": roles.span.width, "stroke-linecap": "round", opacity: 0.9 }, svg);
  const polygon = node("path", { class: "course-polygon", fill: "none",
    stroke: roles.control_graph.color, "stroke-width": roles.control_graph.width,
    "stroke-dasharray": dashes(roles.control_graph, roles.control_graph.width) }, svg);
  const comb = node("path", { class: "course-comb", fill: "none",
    stroke: roles.comb.color, "stroke-width": roles.comb.width, opacity: 0.8 }, svg);
  const combTips = node("path", { class: "course-comb-tips", fill: "none",
    stroke: roles.comb_tips.color, "stroke-width": roles.comb_tips.width }, svg);
  const curvePath = node("path", { class: "course-curve", fill: "none",
    stroke: roles.curve.color, "stroke-width": roles.curve.width,
    "stroke-linecap": "round", "stroke-linejoin": "round" }, svg);
  // A second curve of the same points (model setting's "companion" matrix).
  const companionPath = node("path", { class: "course-companion", fill: "none",
    stroke: roles.construction.color, "stroke-width": roles.curve.width * 0.8,
    "stroke-linecap": "round", "stroke-linejoin": "round" }, svg);
  let companionData = null;
  // Points made from the control points by a matrix (model setting's "derived"): the refined
  // control polygon of knot insertion, dashed, with a small square at each point.
  const derivedPath = node("path", { class: "course-derived", fill: "none",
    stroke: roles.construction.color, "stroke-width": roles.control_graph.width,
    "stroke-dasharray": dashes(roles.control_graph, roles.control_graph.width) }, svg);
  const derivedMarks = node("path", { class: "course-derived-points",
    fill: roles.construction.color, stroke: "none" }, svg);
  let derivedData = null;
  const levelGroup = node("g", { class: "course-levels" }, svg);
  const frameGroup = node("g", { class: "course-frame" }, svg);
  const pointGroup = node("g", { class: "course-points" }, svg);

  const pointRoles = model.get("point_roles");
  const handles = points.map((_, i) => pointHandle(roles[pointRoles[i]] || roles.control_points,
    i, pointGroup));
  const ring = focusRing(roles.selection, svg);

  const controls = document.createElement("div");
  controls.className = "course-svg-controls";
  root.appendChild(controls);
  const readout = document.createElement("div");
  readout.className = "course-svg-readout";
  readout.setAttribute("aria-live", "polite");
  readout.style.fontSize = "13px";
  readout.style.color = theme.neutrals.dark;
  root.appendChild(readout);
  // A line the kernel computes (the class of a join); dimmed while it catches up.
  const status = document.createElement("div");
  status.className = "course-svg-status";
  status.setAttribute("aria-live", "polite");
  status.style.fontSize = "14px";
  root.appendChild(status);
  function showStatus() {
    status.textContent = model.get("status") || "";
    status.style.display = status.textContent ? "block" : "none";
    status.style.opacity = 1;
    status.removeAttribute("aria-busy");
  }
  showStatus();
  // What the figure shows now, in words: the accessible description of the SVG (with the
  // static <desc>), and a visible caption; redrawn with every frame.
  const caption = document.createElement("div");
  caption.className = "course-svg-caption";
  caption.id = captionId;
  caption.style.fontSize = "13px";
  caption.style.color = theme.neutrals.dark;
  caption.style.margin = "4px 0";
  root.appendChild(caption);

  function slider(label, count, value, onInput) {
    const wrap = document.createElement("label");
    wrap.style.display = "block";
    wrap.style.fontSize = "14px";
    const text = document.createElement("span");
    text.style.display = "inline-block";
    text.style.minWidth = "14em";
    const input = document.createElement("input");
    input.type = "range";
    input.min = 0;
    input.max = count - 1;
    input.step = 1;
    input.value = value;
    input.setAttribute("aria-label", label);
    input.addEventListener("input", () => onInput(Number(input.value), text));
    wrap.appendChild(text);
    wrap.appendChild(input);
    controls.appendChild(wrap);
    return { input, text };
  }

  // Adding or removing a point changes the matrices, which only a kernel can make: the
  // buttons ask it (model.send); the website's stand-in model has no send, and no buttons.
  if (model.get("resizable") && typeof model.send === "function") {
    const row = document.createElement("div");
    for (const [text, action] of [["add a point", "add_point"], ["remove the focused point",
      "remove_point"]]) {
      const button = document.createElement("button");
      button.type = "button";
      button.className = "course-svg-" + action.replace("_", "-");
      button.textContent = text;
      button.style.marginRight = "8px";
      button.addEventListener("click", () => model.send({ action, index: lastFocused }));
      row.appendChild(button);
    }
    controls.appendChild(row);
  }
  let lastFocused = -1;
  const names = model.get("setting_names");
  let settingSlider = null;
  if (names.length > 1) {
    settingSlider = slider(model.get("setting_label"), names.length, names.indexOf(setting),
      (k, text) => {
        setting = names[k];
        text.textContent = setting;
        model.set("setting", setting);
        model.save_changes();
        draw();
      });
    settingSlider.text.textContent = setting;
  }
  const lamValues = model.get("lam_values");
  let lamSlider = null;
  if (lamValues.length) {
    lamSlider = slider("λ", lamValues.length, lamIndex, (k, text) => {
      lamIndex = k;
      text.textContent = `λ = ${lamValues[k].toFixed(2)}`;
      model.set("lam_index", lamIndex);
      model.save_changes();
      draw();
    });
    lamSlider.text.textContent = `λ = ${lamValues[lamIndex].toFixed(2)}`;
  }

  let frameIndex = model.get("frame_index");
  let frameSlider = null;
  let frameData = null;
  const frameLabel = () => {
    const lam = model.get("settings")[setting].lam;
    return `λ = ${lam[frameIndex].toFixed(2)}`;
  };
  if (model.get("frame")) {
    const count = model.get("settings")[setting].curve.length;
    frameSlider = slider("λ of the frame", count, frameIndex, (k, text) => {
      frameIndex = k;
      text.textContent = frameLabel();
      model.set("frame_index", frameIndex);
      model.save_changes();
      draw();
    });
    frameSlider.text.textContent = frameLabel();
  }

  // What the browser computed last, in data coordinates (full float64), for tests and the
  // book: el.courseExplorer.curve() is the polyline drawn, M·P.
  let curveData = new Float64Array(0);
  let combData = null;
  const combScale = model.get("comb_scale");

  function pathOf(flat, count) {
    let d = "";
    for (let j = 0; j < count; j++) {
      d += (j ? "L" : "M") + sx(flat[2 * j]).toFixed(2) + "," + sy(flat[2 * j + 1]).toFixed(2);
    }
    return d;
  }

  function drawPoints() {
    for (let i = 0; i < points.length; i++) {
      handles[i].setAttribute("cx", sx(points[i][0]).toFixed(2));
      handles[i].setAttribute("cy", sy(points[i][1]).toFixed(2));
      handles[i].setAttribute("aria-label", pointName(labels[i], points[i]));
    }
    let d = "";
    for (const [a, b] of segments) {
      d += `M${sx(points[a][0]).toFixed(2)},${sy(points[a][1]).toFixed(2)}` +
        `L${sx(points[b][0]).toFixed(2)},${sy(points[b][1]).toFixed(2)}`;
    }
    polygon.setAttribute("d", d);
    const focused = handles.indexOf(el.ownerDocument.activeElement);
    if (focused >= 0) {
      ring.setAttribute("cx", handles[focused].getAttribute("cx"));
      ring.setAttribute("cy", handles[focused].getAttribute("cy"));
    }
  }

  function drawComb(entry, count) {
    if (!model.get("comb") || !entry.d1 || !entry.d2) {
      comb.setAttribute("d", "");
      combTips.setAttribute("d", "");
      combData = null;
      return;
    }
    const d1 = multiply(entry.d1, points, new Float64Array(2 * count));
    const d2 = multiply(entry.d2, points, new Float64Array(2 * count));
    // Signed curvature κ = (x'y'' - y'x'') / |C'|^3 along the normal N = (-y', x') / |C'|:
    // each tooth is C - s κ N, s chosen so the longest tooth has comb_scale of the view.
    const teeth = new Float64Array(2 * count);
    let longest = 0;
    for (let j = 0; j < count; j++) {
      const xp = d1[2 * j], yp = d1[2 * j + 1];
      const speed = Math.hypot(xp, yp);
      const kappa = speed > 0 ? (xp * d2[2 * j + 1] - yp * d2[2 * j]) / speed ** 3 : 0;
      teeth[2 * j] = speed > 0 ? -kappa * -yp / speed : 0;
      teeth[2 * j + 1] = speed > 0 ? -kappa * xp / speed : 0;
      longest = Math.max(longest, Math.abs(kappa));
    }
    const s = longest > 0 ? combScale * Math.max(x1 - x0, y1 - y0) / longest : 0;
    let d = "";
    let tips = "";
    for (let j = 0; j < count; j += 2) {
      const cx = curveData[2 * j], cy = curveData[2 * j + 1];
      const tx = cx + s * teeth[2 * j], ty = cy + s * teeth[2 * j + 1];
      d += `M${sx(cx).toFixed(2)},${sy(cy).toFixed(2)}L${sx(tx).toFixed(2)},${sy(ty).toFixed(2)}`;
      tips += (j ? "L" : "M") + sx(tx).toFixed(2) + "," + sy(ty).toFixed(2);
    }
    comb.setAttribute("d", d);
    combTips.setAttribute("d", tips);
    combData = teeth;
  }

  const levelPool = pool(levelGroup);
  function drawLevels(entry) {
    levelPool.begin();
    if (entry.levels) {
      const levels = entry.levels[lamIndex];
      // levels[0] is the control polygon itself (drawn already); the last is C(λ).
      for (let r = 1; r < levels.length; r++) {
        const count = levels[r].length;
        const flat = multiply(levels[r], points, new Float64Array(2 * count));
        if (count === 1) {
          levelPool.take("circle", { class: "course-lam-point", cx: sx(flat[0]).toFixed(2),
            cy: sy(flat[1]).toFixed(2), r: roles.point.size, fill: roles.point.color,
            stroke: roles.point.edge, "stroke-width": roles.point.edgewidth });
          continue;
        }
        const role = count === 2 ? roles.tangent_segment : roles.construction;
        const color = count === 2 ? role.color
          : theme.level_colors[(r - 1) % theme.level_colors.length];
        levelPool.take("path", { class: "course-level", d: pathOf(flat, count), fill: "none",
          stroke: color, "stroke-width": role.width });
        for (let j = 0; j < count; j++) {
          levelPool.take("circle", { class: "course-level-point",
            cx: sx(flat[2 * j]).toFixed(2), cy: sy(flat[2 * j + 1]).toFixed(2), r: role.size,
            fill: color, stroke: role.edge, "stroke-width": role.edgewidth });
        }
      }
    }
    levelPool.end();
  }

  const framePool = pool(frameGroup);
  function arrow(x, y, dx, dy, color, width, name) {
    const tipX = sx(x + dx), tipY = sy(y + dy);
    const angle = Math.atan2(tipY - sy(y), tipX - sx(x));
    const head = 4 * width;
    const left = [tipX - head * Math.cos(angle - 0.45), tipY - head * Math.sin(angle - 0.45)];
    const right = [tipX - head * Math.cos(angle + 0.45), tipY - head * Math.sin(angle + 0.45)];
    framePool.take("path", { class: "course-arrow-" + name, fill: "none", stroke: color,
      "stroke-width": width, "stroke-linecap": "round",
      d: `M${sx(x).toFixed(2)},${sy(y).toFixed(2)}L${tipX.toFixed(2)},${tipY.toFixed(2)}` +
        `M${left[0].toFixed(2)},${left[1].toFixed(2)}L${tipX.toFixed(2)},${tipY.toFixed(2)}` +
        `L${right[0].toFixed(2)},${right[1].toFixed(2)}` });
    const text = framePool.take("text", { x: (tipX + 12 * Math.cos(angle)).toFixed(2),
      y: (tipY + 12 * Math.sin(angle) + 5).toFixed(2), fill: color, "font-size": 15,
      "font-style": "italic", "text-anchor": "middle" });
    if (text.textContent !== name) text.textContent = name;
  }

  // The Frenet frame at sample j: T = C'/|C'|, N = T turned a quarter turn, and the
  // osculating circle of radius 1/|κ| about C + N/κ, κ = (x'y'' - y'x'') / |C'|^3.
  function drawFrame(entry) {
    framePool.begin();
    frameData = null;
    drawFrameParts(entry);
    framePool.end();
  }

  function drawFrameParts(entry) {
    if (!model.get("frame") || !entry.d1) return;
    const j = Math.min(frameIndex, entry.curve.length - 1);
    const one = (rows) => multiply([rows[j]], points, new Float64Array(2));
    const c = [curveData[2 * j], curveData[2 * j + 1]];
    const d1 = one(entry.d1), d2 = one(entry.d2);
    const speed = Math.hypot(d1[0], d1[1]);
    if (!(speed > 0)) return;
    const t = [d1[0] / speed, d1[1] / speed];
    const n = [-t[1], t[0]];
    const kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / speed ** 3;
    frameData = { lam: entry.lam[j], point: c, tangent: t, normal: n, curvature: kappa };
    const length = 0.12 * Math.max(x1 - x0, y1 - y0);
    if (Math.abs(kappa) > 1e-9) {
      const radius = 1 / Math.abs(kappa);
      framePool.take("circle", { class: "course-osculating",
        cx: sx(c[0] + n[0] / kappa).toFixed(2), cy: sy(c[1] + n[1] / kappa).toFixed(2),
        r: (scale * radius).toFixed(2), fill: "none", stroke: roles.cursor.color,
        "stroke-width": roles.cursor.width,
        "stroke-dasharray": dashes(roles.cursor, roles.cursor.width) });
    }
    arrow(c[0], c[1], length * t[0], length * t[1], roles.tangent_segment.color,
      roles.tangent_segment.width * 0.8, "T");
    arrow(c[0], c[1], length * n[0], length * n[1], roles.construction.color,
      roles.tangent_segment.width * 0.8, "N");
    framePool.take("circle", { class: "course-lam-point", cx: sx(c[0]).toFixed(2),
      cy: sy(c[1]).toFixed(2), r: roles.point.size, fill: roles.point.color,
      stroke: roles.point.edge, "stroke-width": roles.point.edgewidth });
  }

  const fmt = (v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2);
  // What is drawn, and at which λ: captions.opening() in Python.
  function opening(entry) {
    let text = model.get("subject") || model.get("title").replace(/^[\d.]+\s+/, "");
    if (model.get("comb")) text += ", with a curvature comb";
    if (lamValues.length) {
      text += `; de Casteljau's construction at λ = ${lamValues[lamIndex].toFixed(2)}`;
    }
    if (model.get("frame")) {
      text += "; its unit tangent, unit normal and osculating circle at " +
        `λ = ${entry.lam[frameIndex].toFixed(2)}`;
    }
    return text + ".";
  }

  // The same sentence as CurveExplorer.describe() in Python (tests hold them equal).
  function describe(entry) {
    const parts = [opening(entry)];
    if (names.length > 1) {
      const label = model.get("setting_label");
      parts.push(`${label.charAt(0).toUpperCase()}${label.slice(1)}: ${setting}.`);
    }
    parts.push(points.map((p, i) => `${labels[i]} at (${fmt(p[0])}, ${fmt(p[1])})`)
      .join(", ") + ".");
    if (entry.levels) {
      const last = entry.levels[lamIndex][entry.levels[lamIndex].length - 1];
      const c = multiply(last, points, new Float64Array(2));
      parts.push(`At λ = ${lamValues[lamIndex].toFixed(2)} the construction ends at ` +
        `(${fmt(c[0])}, ${fmt(c[1])}).`);
    }
    if (entry.derived) {
      const q = multiply(entry.derived, points, new Float64Array(2 * entry.derived.length));
      parts.push(`${model.get("derived_label")}: ` + entry.derived.map((_, j) =>
        `Q${j} at (${fmt(q[2 * j])}, ${fmt(q[2 * j + 1])})`).join(", ") + ".");
    }
    if (frameData) {
      parts.push(`At λ = ${frameData.lam.toFixed(2)} the curve is at ` +
        `(${fmt(frameData.point[0])}, ${fmt(frameData.point[1])}) with curvature ` +
        `${fmt(frameData.curvature)}.`);
    }
    return parts.join(" ");
  }

  let spanIndex = -1;
  function drawSpan(entry, count) {
    if (!model.get("local_control") || spanIndex < 0) {
      span.setAttribute("d", "");
      return;
    }
    let d = "";
    let open = false;
    for (let j = 0; j < count; j++) {
      const on = Math.abs(entry.curve[j][spanIndex]) > 1e-12;
      if (on) {
        d += (open ? "L" : "M") + sx(curveData[2 * j]).toFixed(2) + "," +
          sy(curveData[2 * j + 1]).toFixed(2);
      }
      open = on;
    }
    span.setAttribute("d", d);
  }

  function drawDerived(entry) {
    if (!entry.derived) {
      derivedPath.setAttribute("d", "");
      derivedMarks.setAttribute("d", "");
      derivedData = null;
      return;
    }
    const m = entry.derived.length;
    if (!derivedData || derivedData.length !== 2 * m) derivedData = new Float64Array(2 * m);
    multiply(entry.derived, points, derivedData);
    derivedPath.setAttribute("d", pathOf(derivedData, m));
    derivedPath.setAttribute("data-points", derivedData.join(" "));
    let d = "";
    for (let j = 0; j < m; j++) {
      d += `M${(sx(derivedData[2 * j]) - 3).toFixed(2)},${(sy(derivedData[2 * j + 1]) - 3)
        .toFixed(2)}h6v6h-6z`;
    }
    derivedMarks.setAttribute("d", d);
  }

  function draw() {
    const entry = model.get("settings")[setting];
    const count = entry.curve.length;
    // a change of the number of points arrives as several keys; the rebuild follows
    if (entry.curve[0].length !== points.length) return;
    if (curveData.length !== 2 * count) curveData = new Float64Array(2 * count);
    multiply(entry.curve, points, curveData);
    curvePath.setAttribute("d", pathOf(curveData, count));
    curvePath.setAttribute("data-curve", curveData.join(" "));
    if (entry.companion) {
      const m = entry.companion.length;
      if (!companionData || companionData.length !== 2 * m) companionData = new Float64Array(2 * m);
      multiply(entry.companion, points, companionData);
      companionPath.setAttribute("d", pathOf(companionData, m));
      companionPath.setAttribute("data-curve", companionData.join(" "));
    }
    drawDerived(entry);
    drawSpan(entry, count);
    drawComb(entry, count);
    drawLevels(entry);
    drawFrame(entry);
    drawPoints();
    caption.textContent = describe(entry);
  }

  // ---- sending the points to the kernel: at most every SYNC_MS, and at the end
  const { sync, lastSent, cancel } = throttle(() => {
    if (status.textContent) {
      status.style.opacity = 0.45;
      status.setAttribute("aria-busy", "true");
    }
    model.set("points", points.map((p) => [p[0], p[1]]));
    model.save_changes();
  }, Math.max(model.get("sync_ms") || SYNC_MS, SYNC_MS));

  // ---- the mouse, pen or finger, and the keyboard
  const pointer = attachHandles(svg, handles, { map, points: () => points, draw, sync,
    say: (text) => {
      readout.textContent = text;
    },
    name: (i) => labels[i], step: () => model.get("step"), ring,
    win: el.ownerDocument.defaultView,
    focus: (i) => {
      spanIndex = i;
      lastFocused = i;
      draw();
    },
    blur: () => {
      spanIndex = -1;
      draw();
    } });

  // ---- changes made in Python (explorer.points = ..., explorer.setting = ...)
  const onPoints = () => {
    if (pointer.dragging() >= 0) return;
    const incoming = model.get("points");
    if (incoming.length !== points.length) return;
    if (model.get("ghost")) ghost.setAttribute("d", curvePath.getAttribute("d"));
    points = incoming.map((p) => [p[0], p[1]]);
    draw();
  };
  const onSetting = () => {
    setting = model.get("setting");
    if (settingSlider) {
      settingSlider.input.value = names.indexOf(setting);
      settingSlider.text.textContent = setting;
    }
    draw();
  };
  const onLam = () => {
    lamIndex = model.get("lam_index");
    if (lamSlider) {
      lamSlider.input.value = lamIndex;
      lamSlider.text.textContent = `λ = ${lamValues[lamIndex].toFixed(2)}`;
    }
    draw();
  };
  model.on("change:points", onPoints);
  model.on("change:setting", onSetting);
  model.on("change:lam_index", onLam);
  model.on("change:settings", draw);
  model.on("change:status", showStatus);
  const onFrame = () => {
    frameIndex = model.get("frame_index");
    if (frameSlider) {
      frameSlider.input.value = frameIndex;
      frameSlider.text.textContent = frameLabel();
    }
    draw();
  };
  model.on("change:frame_index", onFrame);

  root.courseExplorer = {
    curve: () => Array.from(curveData),
    companion: () => (companionData ? Array.from(companionData) : null),
    derived: () => (derivedData ? Array.from(derivedData) : null),
    ...pointer.probe,
    comb: () => (combData ? Array.from(combData) : null),
    frame: () => frameData,
    toViewBox: (x, y) => [sx(x), sy(y)],
    lastSent,
  };
  el.appendChild(root);
  draw();
  readout.textContent = HINT;
  return () => {
    cancel();
    pointer.detach();
    model.off("change:points", onPoints);
    model.off("change:setting", onSetting);
    model.off("change:lam_index", onLam);
    model.off("change:settings", draw);
    model.off("change:status", showStatus);
    model.off("change:frame_index", onFrame);
  };
}

// A new number of points (a point added or removed in the kernel) arrives with new labels:
// the explorer is built again from the model, since its points' elements are made once.
function render({ model, el }) {
  let cleanup = build(model, el);
  const rebuild = () => {
    cleanup();
    el.replaceChildren();
    cleanup = build(model, el);
  };
  model.on("change:labels", rebuild);
  return () => {
    model.off("change:labels", rebuild);
    cleanup();
  };
}

export default { render };
