// The parts every browser-drawn explorer shares: SVG elements, the map from data coordinates
// to the view box, the throttled sending of the points, and the draggable point handles.
//
// anywidget loads a module from a blob, where a relative import has nothing to resolve
// against; Python (course/widgets/browser/esm.py) puts this text before each explorer's own
// module instead, so these are plain functions of that one module.

const SVG = "http://www.w3.org/2000/svg";
const PAD = 14;
// The shortest time between two messages to the kernel during a drag (model "sync_ms").
const SYNC_MS = 100;
const HINT = "Drag a point, or Tab to it and use the arrow keys (Shift: larger steps).";

function node(tag, attrs, parent) {
  const element = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attrs || {})) element.setAttribute(key, value);
  if (parent) parent.appendChild(element);
  return element;
}

function clamp(v, lo, hi) {
  return Math.min(Math.max(v, lo), hi);
}

// A point's accessible name and readout: its label, then its coordinates to two decimals.
function pointName(name, point) {
  return `${name} at (${point[0].toFixed(2)}, ${point[1].toFixed(2)})`;
}

// The view [x0, x1, y0, y1] fitted, centred and with equal scales, into a width × height
// view box with a margin of PAD; y grows upwards in the data and downwards on screen.
function viewMap(view, width, height) {
  const [x0, x1, y0, y1] = view;
  const scale = Math.min((width - 2 * PAD) / (x1 - x0), (height - 2 * PAD) / (y1 - y0));
  const ox = (width - scale * (x1 - x0)) / 2;
  const oy = (height - scale * (y1 - y0)) / 2;
  return {
    x0, x1, y0, y1, width, height, scale,
    sx: (x) => ox + scale * (x - x0),
    sy: (y) => height - oy - scale * (y - y0),
    dataX: (px) => x0 + (px - ox) / scale,
    dataY: (py) => y0 + (height - oy - py) / scale,
  };
}

// One display frame at 60 Hz, and the longest wait between two messages during a move.
const FRAME_MS = 1000 / 60;
const MAX_SYNC_MS = 1000;

// The wait between two messages during a move, after a frame that came delta ms after the
// one before: doubled (up to MAX_SYNC_MS, or ms if that is longer) when the frame was
// late, and brought back towards ms (5 % a frame) when it was on time. Each message costs a notebook front end
// work on the page's own thread (it lays out its toolbars for the kernel's busy and idle),
// which on a busy machine takes the frames of the drag; a page that drops frames tells
// the kernel less often, so that what the student drags keeps up with the hand.
function nextWait(wait, delta, ms) {
  if (delta > 1.5 * FRAME_MS) return Math.min(2 * wait, Math.max(MAX_SYNC_MS, ms));
  return Math.max(ms, 0.95 * wait);
}

// send() at most every ms milliseconds: sync(false) during a move (a late call is put off
// to the end of the interval), sync(true) at once when the move ends. While moves come,
// the page's frames are watched and the interval follows nextWait.
function throttle(send, ms) {
  let lastSent = -Infinity;
  let timer = null;
  let wait = ms;
  let lastMove = -Infinity;
  let lastFrame = null;
  let watching = false;
  let pending = false; // a frame of the watch is requested: never two watches at once
  function fire() {
    timer = null;
    lastSent = performance.now();
    send();
  }
  function watch(t) {
    pending = false;
    if (lastFrame !== null) wait = nextWait(wait, t - lastFrame, ms);
    lastFrame = t;
    // a second without moves ends the watch (the hand rests, or the point lost focus)
    if (watching && performance.now() - lastMove < 1000) {
      pending = true;
      requestAnimationFrame(watch);
    } else {
      watching = false;
      lastFrame = null;
    }
  }
  return {
    sync(now) {
      lastMove = performance.now();
      if (!now) {
        watching = true;
        if (!pending) {
          pending = true;
          requestAnimationFrame(watch);
        }
      }
      if (now) watching = false;
      const since = performance.now() - lastSent;
      if (now || since >= wait) {
        if (timer) clearTimeout(timer);
        fire();
      } else if (!timer) {
        timer = setTimeout(fire, wait - since);
      }
    },
    lastSent: () => lastSent,
    wait: () => wait,
    cancel() {
      watching = false;
      if (timer) clearTimeout(timer);
    },
  };
}

// Makes the circles in handles draggable points of points() (an array of [x, y], changed
// in place): the mouse, pen or finger drags one (pointer capture keeps the moves coming
// off the circle), Tab focuses one (a ring marks it) and the arrow keys move it by step(),
// ten steps with Shift (WCAG 2.5.7). The keys are heard on win in the capture phase, before
// a notebook front end's own handlers (JupyterLab and Notebook 7 move between cells with
// them). After each move draw() redraws and sync(now) sends; say(text) shows the point's
// name(i). focus(i) and blur(i), when given, run first on focus and blur.
// Returns dragging(), the index of the point being dragged (-1 when none), and detach().
function attachHandles(svg, handles, { map, points, draw, sync, say, name, step, ring, win,
  focus, blur }) {
  const { x0, x1, y0, y1 } = map;
  let dragging = -1;
  let box = null;
  const label = (i) => pointName(name(i), points()[i]);
  function toData(event) {
    const px = (event.clientX - box.left) * map.width / box.width;
    const py = (event.clientY - box.top) * map.height / box.height;
    return [clamp(map.dataX(px), x0, x1), clamp(map.dataY(py), y0, y1)];
  }
  handles.forEach((circle, i) => {
    circle.addEventListener("pointerdown", (event) => {
      event.preventDefault();
      dragging = i;
      box = svg.getBoundingClientRect();
      try {
        circle.setPointerCapture(event.pointerId);
      } catch (error) {
        // a pointer the browser does not track (a synthetic event): moves still reach the
        // point while the pointer stays on it
      }
      circle.style.cursor = "grabbing";
      circle.focus({ preventScroll: true });
    });
    circle.addEventListener("pointermove", (event) => {
      if (dragging !== i) return;
      points()[i] = toData(event);
      draw();
      sync(false);
    });
    const end = (event) => {
      if (dragging !== i) return;
      if (event.type === "pointerup") points()[i] = toData(event);
      dragging = -1;
      circle.style.cursor = "grab";
      draw();
      say(label(i));
      sync(true);
    };
    circle.addEventListener("pointerup", end);
    circle.addEventListener("pointercancel", end);
    circle.addEventListener("focus", () => {
      if (focus) focus(i);
      ring.setAttribute("visibility", "visible");
      ring.setAttribute("cx", circle.getAttribute("cx"));
      ring.setAttribute("cy", circle.getAttribute("cy"));
      say(label(i) + ": arrow keys move it, Shift for larger steps");
    });
    circle.addEventListener("blur", () => {
      if (blur) blur(i);
      ring.setAttribute("visibility", "hidden");
      sync(true);
    });
  });

  const moves = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  const onKey = (event) => {
    const i = handles.indexOf(event.target);
    const move = moves[event.key];
    if (i < 0 || !move || event.altKey || event.ctrlKey || event.metaKey) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    const size = step() * (event.shiftKey ? 10 : 1);
    const p = points()[i];
    points()[i] = [clamp(p[0] + move[0] * size, x0, x1), clamp(p[1] + move[1] * size, y0, y1)];
    draw();
    say(label(i));
    sync(false);
  };
  win.addEventListener("keydown", onKey, true);
  return {
    dragging: () => dragging,
    // for tests and the book: the points, where a data point is on screen, the key step
    probe: {
      points: () => points().map((p) => [p[0], p[1]]),
      toScreen: (x, y) => [map.sx(x) * svg.getBoundingClientRect().width / map.width,
        map.sy(y) * svg.getBoundingClientRect().height / map.height],
      step,
    },
    detach: () => win.removeEventListener("keydown", onKey, true),
  };
}

// A draggable point drawn in the style look (a role of the theme), index i of its group.
function pointHandle(look, i, group) {
  const circle = node("circle", { class: "course-point", r: Math.max(look.size, 5),
    fill: look.color, stroke: look.edge, "stroke-width": look.edgewidth, tabindex: 0,
    role: "button", "aria-roledescription": "draggable point", "data-index": i }, group);
  circle.style.cursor = "grab";
  circle.style.outline = "none";
  return circle;
}

// The ring round the focused point (the theme's selection role), hidden until a focus.
function focusRing(selection, svg) {
  return node("circle", { class: "course-focus", fill: "none", stroke: selection.color,
    "stroke-width": selection.width, r: selection.size, visibility: "hidden",
    "pointer-events": "none" }, svg);
}

// The explorer's root (class className): the model's title, then a width × height SVG in a
// thin frame, named by the title and described by the model's description (a <desc> with
// an id from idPrefix) and, with caption, by the element of id captionId as well.
function explorerRoot(model, { className, idPrefix, width, height, caption }) {
  const root = document.createElement("div");
  root.className = className;
  root.style.fontFamily = "DejaVu Sans, Verdana, sans-serif";
  root.style.maxWidth = width + "px";
  const heading = document.createElement("div");
  heading.className = "course-svg-title";
  heading.textContent = model.get("title");
  heading.style.fontWeight = "bold";
  heading.style.margin = "4px 0";
  root.appendChild(heading);

  const descriptionId = idPrefix + Math.random().toString(36).slice(2);
  const captionId = descriptionId + "-state";
  const svg = node("svg", { viewBox: `0 0 ${width} ${height}`, width, height, role: "group",
    "aria-describedby": caption ? `${descriptionId} ${captionId}` : descriptionId,
    "aria-label": model.get("title") });
  // The arrow keys belong to the focused point, not to the notebook's own shortcuts
  // (JupyterLab and Notebook 7 move between cells with them in command mode).
  svg.setAttribute("data-lm-suppress-shortcuts", "true");
  svg.style.background = "white";
  svg.style.touchAction = "none";
  // The frame is the wrapper's, so that the SVG's box is exactly its view box (pointer
  // positions map to data coordinates with no border to subtract).
  svg.style.display = "block";
  svg.style.maxWidth = "100%";
  svg.style.height = "auto";
  node("desc", { id: descriptionId }, svg).textContent = model.get("description");
  const frame = document.createElement("div");
  frame.style.border = "1px solid " + model.get("theme").neutrals.faint;
  frame.style.display = "inline-block";
  frame.appendChild(svg);
  root.appendChild(frame);
  return { root, svg, captionId };
}
