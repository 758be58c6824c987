"""Inline pictures of an explorer, fast: the still part drawn once, the moving artists each time.

Under the inline backend every change of an explorer sends a new PNG to the browser. A
full ``savefig`` of an explorer figure costs 150-200 ms of CPU, most of it spent on what
never moves: the axes, their ticks and labels, the titles and legends. :class:`FrameRenderer`
draws that still part once, keeps its pixels, and for every frame copies them back (the
"blitting" of matplotlib's animation guide, done on the Agg buffer), draws only the
artists that move (lines, patches, collections, images, the texts inside the axes) and
encodes the buffer as a PNG with a fast zlib level (:func:`encode_png`).

Exactly as a full draw would
    A figure is drawn in z-order, and some still artists lie above moving ones (a legend
    above the curves, a spine above the hull). The drawing order is therefore cut into
    runs: the still run at the bottom is the background; every later still run is drawn
    once onto a transparent layer and composited over the frame at its place in the
    order (only its non-transparent pixels); the moving runs are drawn with Agg between
    them. The result equals a full draw up to the rounding of 8-bit blending
    (``tests/test_widgets_frames.py`` checks it on every explorer).

When the still part is drawn again
    Whenever something it shows changes: the figure's size, an axes' limits or position,
    a still artist's text, visibility or z-order, artists added or removed, or
    :meth:`FrameRenderer.invalidate` (which :meth:`Explorer.relayout` calls). A still
    artist whose own state changes again and again (a legend entry that prints the
    current λ) is from then on drawn as a moving one, so that it no longer costs a new
    background each frame.

Retina
    The figures of inline explorers are made at ``SCALE`` times the nominal 100 dpi and
    shown at their nominal size (:func:`display_metadata`), so that they are sharp on a
    high-density screen and take the same room on every screen.

A figure this cannot split (a 3-D axes, whose artists are sorted by depth as it draws;
subfigures; inset axes) is drawn in full each time, still through the same fast encoder.
"""

import struct
import zlib

import numpy as np

__all__ = ["CSS_DPI", "SCALE", "FrameRenderer", "display_metadata", "encode_png"]

#: Device pixels per CSS pixel of an inline explorer's picture (2: retina).
SCALE = 2
#: The nominal resolution at which the picture is shown: its size in CSS pixels.
CSS_DPI = 100.0
#: zlib's level for the frames: 1 is several times faster than matplotlib's 6 and, on
#: figures that are mostly white, within a few per cent of its size.
COMPRESS_LEVEL = 1
#: How many changes of its own turn a still artist into a moving one.
VOLATILE_AFTER = 2


def _chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def _check_rgba(rgba):
    rgba = np.asarray(rgba)
    if rgba.ndim != 3 or rgba.shape[2] != 4 or rgba.dtype != np.uint8:
        raise ValueError(f"rgba must be an (h, w, 4) array of uint8; got shape "
                         f"{rgba.shape} and dtype {rgba.dtype}")
    return rgba


def _filtered_rows(rgba, channels):
    """The PNG scanlines of ``rgba`` with ``channels`` (3 or 4) samples a pixel, each
    after its filter byte 0 ("None": on these figures smaller and faster than "Up")."""
    height, width = rgba.shape[:2]
    rows = np.empty((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 0] = 0
    if channels == 4:
        rows[:, 1:] = rgba.reshape(height, width * 4)
    else:  # a channel at a time: five times faster than copying 3-byte pixels
        pixels = rows[:, 1:].reshape(height, width, 3)
        for k in range(3):
            pixels[..., k] = rgba[..., k]
    return rows


def _png(width, height, channels, idat, dpi):
    header = struct.pack(">IIBBBBB", width, height, 8, 2 if channels == 3 else 6, 0, 0, 0)
    parts = [b"\x89PNG\r\n\x1a\n", _chunk(b"IHDR", header)]
    if dpi:
        per_metre = int(round(float(dpi) / 0.0254))
        parts.append(_chunk(b"pHYs", struct.pack(">IIB", per_metre, per_metre, 1)))
    parts += [_chunk(b"IDAT", idat), _chunk(b"IEND", b"")]
    return b"".join(parts)


def encode_png(rgba, dpi=None, level=COMPRESS_LEVEL):
    """The bytes of a PNG of an RGBA image (alpha dropped when the image is opaque).

    Parameters
    ----------
    rgba : numpy.ndarray, shape (h, w, 4), uint8
    dpi : float, optional
        Written into the PNG's pHYs chunk (viewers that honour it show the nominal size).
    level : int
        zlib's compression level, 0-9.
    """
    rgba = _check_rgba(rgba)
    height, width = rgba.shape[:2]
    opaque = bool(rgba[..., 3].min() == 255) if rgba.size else True
    channels = 3 if opaque else 4
    idat = zlib.compress(_filtered_rows(rgba, channels), level)
    return _png(width, height, channels, idat, dpi)


def display_metadata(figure):
    """The ``image/png`` metadata that shows a figure's PNG at its nominal (CSS) size."""
    width, height = figure.get_size_inches() * CSS_DPI
    return {"width": int(round(width)), "height": int(round(height))}


def _agg_draw(canvas):
    """Draw the figure into the canvas's Agg buffer, and only that (ipympl's ``draw`` would
    also send the picture to the browser)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg.draw(canvas)


def _zorder(artist):
    return artist.get_zorder()


def _moving_kinds(ax):
    return {id(a) for group in (ax.lines, ax.collections, ax.patches, ax.texts, ax.images,
                                ax.artists) for a in group}


def _axes_order(ax):
    """What ``Axes.draw`` draws, in its order: (artist, moves) pairs; None if unsupported."""
    if getattr(ax, "name", "") != "rectilinear" or ax.child_axes \
            or ax.get_rasterization_zorder() is not None:
        return None
    from matplotlib.image import AxesImage

    framed = ax.axison and ax.get_frame_on()
    artists = [a for a in ax.get_children() if a is not ax.patch]
    if not framed:
        spines = {id(s) for s in ax.spines.values()}
        artists = [a for a in artists if id(a) not in spines]
    if not ax.axison:
        axes_axis = {id(ax.xaxis), id(ax.yaxis)}
        artists = [a for a in artists if id(a) not in axes_axis]
    artists = [a for a in artists if not a.get_animated() or isinstance(a, AxesImage)]
    if any(a.get_rasterized() for a in artists):
        return None
    moving = _moving_kinds(ax)
    order = [(ax.patch, False)] if framed else []
    order += [(a, id(a) in moving) for a in sorted(artists, key=_zorder)]
    return order


def _figure_order(figure):
    """Everything ``Figure.draw`` draws, axes opened up, as (artist, moves); None if unsupported."""
    from matplotlib.axes import Axes

    if figure.subfigs or figure.get_rasterized():
        return None
    order = [(figure.patch, False)]
    children = [a for a in figure.get_children()
                if a is not figure.patch and not a.get_animated()]
    for child in sorted(children, key=_zorder):
        if isinstance(child, Axes):
            inner = _axes_order(child)
            if inner is None:
                return None
            order += inner
        else:
            order.append((child, False))
    return order


def _still_state(artist):
    """What a still artist shows that can change without the axes changing."""
    from matplotlib.axis import Axis
    from matplotlib.legend import Legend
    from matplotlib.text import Text

    state = (artist.get_visible(), artist.get_zorder(), artist.get_alpha())
    if isinstance(artist, Text):
        return state + (artist.get_text(), artist.get_position(), str(artist.get_color()),
                        artist.get_fontsize())
    if isinstance(artist, Legend):  # its texts are entries of their own (FrameRenderer._order)
        anchor = artist.get_bbox_to_anchor()
        return state + (len(artist.legend_handles), len(artist.get_texts()),
                        tuple(anchor.bounds) if anchor is not None else None)
    if isinstance(artist, Axis):
        return state + (artist.get_label_text(), artist.get_scale())
    return state


class _Layer:
    """A still run drawn onto a transparent buffer: its opaque-ish pixels, ready to blend."""

    def __init__(self, rgba):
        alpha = rgba[..., 3].reshape(-1)
        self.index = np.flatnonzero(alpha)
        a = alpha[self.index].astype(np.float32)[:, None] / 255.0
        colour = rgba.reshape(-1, 4)[self.index, :3].astype(np.float32)
        self.source = colour * a + 0.5  # +0.5: round, not truncate, when cast back
        self.keep = 1.0 - a

    def blend(self, buffer):
        flat = buffer.reshape(-1, 4)
        below = flat[self.index, :3].astype(np.float32)
        flat[self.index, :3] = (below * self.keep + self.source).astype(np.uint8)


class FrameRenderer:
    """Draw a figure on its Agg canvas for the inline backend: the still part once.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        A figure on an Agg canvas (``FigureCanvasAgg``, or ipympl's, which is one).

    Attributes
    ----------
    backgrounds : int
        How many times the still part was drawn (a full draw of the figure each time).
    frames : int
        How many frames were drawn.
    blitting : bool
        False when the figure cannot be split into still and moving parts (each frame is
        then a full draw).
    """

    def __init__(self, figure):
        self.figure = figure
        self.backgrounds = 0
        self.frames = 0
        self.blitting = True
        self._generation = 0
        self._key = None
        self._states = {}
        self._changes = {}
        self._volatile = set()
        self._plan = None
        self._background = None

    def invalidate(self):
        """Draw the still part again at the next frame (its decorations changed)."""
        self._generation += 1

    # ------------------------------------------------------------------ the still part

    def _order(self):
        """(artist, moves, owner) in drawing order; None if the figure cannot be split.

        A still legend is followed by its texts (``owner`` the legend, which draws them
        while they are still): one that keeps changing (a legend entry printing λ) moves
        on its own, and the rest of the legend stays in the still part.
        """
        from matplotlib.legend import Legend

        order = _figure_order(self.figure)
        if order is None:
            return None
        entries = []
        for artist, moves in order:
            moves = moves or id(artist) in self._volatile
            entries.append((artist, moves, None))
            if isinstance(artist, Legend) and not moves:
                entries += [(text, id(text) in self._volatile, artist)
                            for text in artist.get_texts()]
        return entries

    def _key_of(self, order):
        figure = self.figure
        parts = [tuple(figure.bbox.bounds), figure.dpi, self._generation]
        for ax in figure.axes:
            parts.append((tuple(ax.get_position().bounds), tuple(ax.viewLim.bounds),
                          ax.get_xscale(), ax.get_yscale(), ax.get_aspect()))
        parts.append(tuple((id(a), moves) for a, moves, owner in order))
        return tuple(parts)

    def _draw_still(self, renderer):
        """Draw the figure in full once, then the background and the still layers."""
        canvas = self.figure.canvas
        _agg_draw(canvas)  # lays out titles, applies aspects, and fills the text caches
        self.backgrounds += 1
        order = self._order()
        key = self._key_of(order)  # after the draw: aspects may have moved the limits
        runs = []
        for artist, moves, owner in order:
            if runs and runs[-1][0] == moves:
                runs[-1][1].append((artist, owner))
            else:
                runs.append((moves, [(artist, owner)]))
        # Moving texts of still legends: left out of the legend's still pixels.
        hidden = [(a, a.get_visible()) for a, moves, owner in order if moves and owner]
        buffer = np.asarray(renderer.buffer_rgba())
        plan, background = [], None
        try:
            for artist, _visible in hidden:
                artist.set_visible(False)
            for moves, artists in runs:
                if moves:
                    plan.append(("draw", artists))
                    continue
                renderer.clear()
                for artist, owner in artists:
                    if owner is None:  # else its legend draws it
                        artist.draw(renderer)
                if background is None:
                    background = buffer.copy()
                else:
                    plan.append(("blend", _Layer(buffer)))
        finally:
            for artist, visible in hidden:
                artist.set_visible(visible)
        self._plan, self._background, self._key = plan, background, key
        self._held = [artist for artist, moves, owner in order]  # no id reused meanwhile
        self._states = self._states_of(order)

    @staticmethod
    def _states_of(order):
        return {id(a): _still_state(a) for a, moves, owner in order if not moves}

    # ------------------------------------------------------------------ frames

    def render(self):
        """Draw the figure as it is now; return the canvas's RGBA buffer (a view)."""
        canvas = self.figure.canvas
        self.frames += 1
        order = self._order() if self.blitting else None
        if order is None:
            self.blitting = False
            _agg_draw(canvas)
            self.backgrounds += 1
            return np.asarray(canvas.get_renderer().buffer_rgba())
        states = self._states_of(order)
        if self._key is None or self._key_of(order) != self._key or states != self._states:
            for key, state in states.items():  # who changed on their own, again and again?
                if key in self._states and self._states[key] != state:
                    self._changes[key] = self._changes.get(key, 0) + 1
                    if self._changes[key] >= VOLATILE_AFTER:
                        self._volatile.add(key)
            self._draw_still(canvas.get_renderer())
        renderer = canvas.get_renderer()
        buffer = np.asarray(renderer.buffer_rgba())
        np.copyto(buffer, self._background)
        for kind, item in self._plan:
            if kind == "draw":
                for artist, owner in item:
                    if owner is None or owner.get_visible():
                        artist.draw(renderer)
            else:
                item.blend(buffer)
        return buffer

    def png(self):
        """The figure as it is now, as the bytes of a PNG (device pixels)."""
        return encode_png(self.render(), dpi=self.figure.dpi)

    def full_render(self):
        """A full draw of the figure (for comparison): a copy of its RGBA pixels."""
        _agg_draw(self.figure.canvas)
        return np.asarray(self.figure.canvas.get_renderer().buffer_rgba()).copy()
