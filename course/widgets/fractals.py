"""Explorers of section 7.6: move a slider, regenerate the fractal, keep the figure.

Generators that take long (the fern with many points, Julia and Mandelbrot images) use
sliders with ``continuous_update=False``: they recompute once, when the slider is let go.
Each explorer counts its recomputations in ``computations``.
"""

import numpy as np

from course.widgets._base import Explorer

__all__ = [
    "ApollonianExplorer", "FernExplorer", "JuliaExplorer", "KochExplorer", "MandelbrotExplorer",
    "MountainExplorer", "SierpinskiExplorer", "TerrainExplorer", "TreeExplorer",
    "apollonian_explorer", "fern_explorer", "inversion_shape", "julia_explorer", "koch_explorer",
    "mandelbrot_explorer", "mountain_explorer", "sierpinski_explorer", "terrain_explorer",
    "tree_explorer",
]


class _FractalExplorer(Explorer):
    """One axes, one fractal artist; ``_generate()`` returns the data for the widgets."""

    def _setup(self, controls, title):
        import ipywidgets as widgets

        self.computations = 0
        self.readout = widgets.HTML()
        for control in controls:
            self._observe(control, lambda change: self._refresh())
        self.controls = list(controls) + [self.readout]
        self.ax = self.figure.add_subplot()
        self.ax.set_title(title, fontsize=12)

    def _compute(self):
        self.computations += 1
        return self._generate()

    def _refresh(self):
        self.artists.fractal.update(self._compute())
        self._describe()
        self.redraw()

    def _describe(self):
        """Hook: fill the readout."""


# --------------------------------------------------------------------------- self-similar


class KochExplorer(_FractalExplorer):
    """The Koch curve or snowflake at a chosen depth (self-similar, 7.6.1).

    Attributes
    ----------
    depth : ipywidgets.IntSlider
    snowflake : ipywidgets.Checkbox
        Three Koch curves round a triangle instead of one.
    data : numpy.ndarray
        The polyline drawn.
    """

    title = "7.6.1 Self-similar: the Koch curve, each quarter a copy of the whole"

    def __init__(self, depth=4, snowflake=True, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_fractal_polyline

        super().__init__(figsize=(6.4, 5.6), backend=backend)
        self.depth = widgets.IntSlider(value=depth, min=0, max=8, description="depth")
        self.snowflake = widgets.Checkbox(value=bool(snowflake), description="snowflake")
        self._setup([self.depth], "Koch: replace every segment by four, a third as long")
        self._observe(self.snowflake, lambda change: self._new_kind())
        self.controls.insert(1, self.snowflake)
        self.data = self._compute()
        self.artists.fractal = plot_fractal_polyline(self.data, ax=self.ax, linewidth=1.0)
        self.ax.set_axis_off()
        self._describe()
        self._finish()

    def _generate(self):
        from course.fractals import koch_curve, koch_snowflake

        maker = koch_snowflake if self.snowflake.value else koch_curve
        self.data = maker(self.depth.value)
        return self.data

    def _new_kind(self):
        """Curve and snowflake differ in kind (open / filled): redraw on the same axes."""
        from course.plotting import plot_fractal_polyline

        old = self.artists.fractal
        data = self._compute()
        old.artist.remove()
        if old.fill is not None:
            old.fill.remove()
        self.artists.fractal = plot_fractal_polyline(data, ax=self.ax, linewidth=1.0)
        self._describe()
        self.redraw()

    def _describe(self):
        d = self.depth.value
        copies = 3 * 4**d if self.snowflake.value else 4**d
        self.readout.value = (f"{copies:,} segments of length 3<sup>−{d}</sup>: length grows "
                              f"as (4/3)<sup>{d}</sup> = {(4 / 3) ** d:.3f} per side; dimension "
                              f"log 4 / log 3 = {np.log(4) / np.log(3):.4f}")


def koch_explorer(depth=4, snowflake=True, backend=None):
    """Explore the Koch curve's depth (self-similar, 7.6.1). Returns a :class:`KochExplorer`."""
    return KochExplorer(depth, snowflake, backend=backend)


class SierpinskiExplorer(_FractalExplorer):
    """The Sierpinski triangle at a chosen depth: 3**depth triangles (self-similar).

    Attributes
    ----------
    depth : ipywidgets.IntSlider
    data : numpy.ndarray, shape (3**depth, 3, 2)
    """

    title = "7.6.1 Self-similar: the Sierpinski triangle, three half-size copies of itself"

    def __init__(self, depth=5, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_fractal_triangles

        super().__init__(figsize=(6.0, 5.4), backend=backend)
        self.depth = widgets.IntSlider(value=depth, min=0, max=9, description="depth")
        self._setup([self.depth], "remove the middle triangle, again and again")
        self.artists.fractal = plot_fractal_triangles(self._compute(), ax=self.ax)
        self.ax.set_axis_off()
        self._describe()
        self._finish()

    def _generate(self):
        from course.fractals import sierpinski_triangle

        self.data = sierpinski_triangle(self.depth.value)
        return self.data

    def _describe(self):
        d = self.depth.value
        self.readout.value = (f"{3 ** d:,} triangles covering (3/4)<sup>{d}</sup> = "
                              f"{0.75 ** d:.4f} of the first; dimension log 3 / log 2 = "
                              f"{np.log(3) / np.log(2):.4f}")


def sierpinski_explorer(depth=5, backend=None):
    """Explore the Sierpinski triangle's depth. Returns a :class:`SierpinskiExplorer`."""
    return SierpinskiExplorer(depth, backend=backend)


# --------------------------------------------------------------------------- self-affine


#: Point counts offered by the fern explorer.
FERN_POINTS = (1_000, 3_000, 10_000, 30_000, 100_000, 300_000, 1_000_000)


class FernExplorer(_FractalExplorer):
    """Barnsley's fern with a chosen number of points (self-affine, 7.6.1).

    Attributes
    ----------
    n_points : ipywidgets.SelectionSlider
        How many points of the chaos game to draw (recomputed on release).
    seed : ipywidgets.IntSlider
    data : numpy.ndarray, shape (n_points, 2)
    """

    title = "7.6.1 Self-affine: four affine maps, applied at random, draw a fern"

    def __init__(self, n_points=30_000, seed=0, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_fractal_points

        super().__init__(figsize=(4.8, 6.4), backend=backend)
        options = sorted(set(FERN_POINTS) | {int(n_points)})
        self.n_points = widgets.SelectionSlider(options=options, value=int(n_points),
                                                description="points", continuous_update=False)
        self.seed = widgets.IntSlider(value=seed, min=0, max=99, description="seed",
                                      continuous_update=False)
        self._setup([self.n_points, self.seed], "more points, more detail")
        self.artists.fractal = plot_fractal_points(self._compute(), ax=self.ax, size=0.5)
        self.ax.set_axis_off()
        self._describe()
        self._finish()

    def _generate(self):
        from course.fractals import barnsley_fern

        self.data = barnsley_fern(self.n_points.value, seed=self.seed.value)
        return self.data

    def _refresh(self):
        self.artists.fractal.artist.set_markersize(
            float(np.clip(60.0 / np.sqrt(self.n_points.value), 0.3, 4)))
        super()._refresh()

    def _describe(self):
        self.readout.value = f"{len(self.data):,} points of the attractor"


def fern_explorer(n_points=30_000, seed=0, backend=None):
    """Explore Barnsley's fern and its number of points. Returns a :class:`FernExplorer`."""
    return FernExplorer(n_points, seed, backend=backend)


# --------------------------------------------------------------------------- statistical


class MountainExplorer(_FractalExplorer):
    """A midpoint-displacement mountain profile (statistically self-similar).

    Attributes
    ----------
    roughness : ipywidgets.FloatSlider
        r in (0, 1]: the factor by which the random displacement shrinks per halving.
    depth, seed : ipywidgets.IntSlider
    data : numpy.ndarray, shape (2**depth + 1,)
    """

    title = "7.6.1 Statistically self-similar: a mountain by midpoint displacement"

    def __init__(self, roughness=0.5, depth=9, seed=0, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_height_field

        super().__init__(figsize=(7.4, 3.8), backend=backend)
        self.roughness = widgets.FloatSlider(value=roughness, min=0.05, max=1.0, step=0.05,
                                             description="roughness r")
        self.depth = widgets.IntSlider(value=depth, min=1, max=12, description="depth")
        self.seed = widgets.IntSlider(value=seed, min=0, max=99, description="seed")
        self._setup([self.roughness, self.depth, self.seed],
                    "each halving adds bumps r times smaller")
        self.artists.fractal = plot_height_field(self._compute(), ax=self.ax)
        self._describe()
        self._finish()

    def _generate(self):
        from course.fractals import midpoint_displacement

        self.data = midpoint_displacement(self.depth.value, roughness=self.roughness.value,
                                          seed=self.seed.value)
        return self.data

    def _describe(self):
        r = self.roughness.value
        self.readout.value = (f"{len(self.data):,} heights; r = {r:.2f}, i.e. Hurst exponent "
                              f"H = −log<sub>2</sub> r = {-np.log2(r):.2f}: small r (large H), "
                              "smooth ridges; r near 1 (H near 0), jagged peaks")


def mountain_explorer(roughness=0.5, depth=9, seed=0, backend=None):
    """Explore midpoint-displacement roughness. Returns a :class:`MountainExplorer`."""
    return MountainExplorer(roughness, depth, seed, backend=backend)


class TreeExplorer(_FractalExplorer):
    """A binary fractal tree: branching angle, length ratio and random jitter.

    Attributes
    ----------
    angle, ratio, jitter : ipywidgets.FloatSlider
        jitter = 0 is the exactly self-similar tree; jitter > 0 the statistical one the
        chapter uses for trees.
    depth, seed : ipywidgets.IntSlider
    data : numpy.ndarray, shape (2**(depth+1) - 1, 2, 2)
    """

    title = "7.6.1 Trees: exactly (jitter 0) or statistically self-similar"

    def __init__(self, angle=25.0, jitter=0.0, depth=9, ratio=0.7, seed=0, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_fractal_segments

        super().__init__(figsize=(6.0, 5.6), backend=backend)
        self.angle = widgets.FloatSlider(value=angle, min=5.0, max=90.0, step=1.0,
                                         description="angle (°)")
        self.jitter = widgets.FloatSlider(value=jitter, min=0.0, max=0.5, step=0.01,
                                          description="jitter")
        self.ratio = widgets.FloatSlider(value=ratio, min=0.4, max=0.85, step=0.01,
                                         description="ratio")
        self.depth = widgets.IntSlider(value=depth, min=1, max=12, description="depth",
                                       continuous_update=False)
        self.seed = widgets.IntSlider(value=seed, min=0, max=99, description="seed")
        self._setup([self.angle, self.jitter, self.ratio, self.depth, self.seed],
                    "every branch carries a smaller tree")
        self.artists.fractal = plot_fractal_segments(self._compute(), ax=self.ax)
        self.ax.set_axis_off()
        self._describe()
        self._finish()

    def _generate(self):
        from course.fractals import fractal_tree

        self.data = fractal_tree(self.depth.value, angle=self.angle.value,
                                 ratio=self.ratio.value, jitter=self.jitter.value,
                                 seed=self.seed.value)
        return self.data

    def _describe(self):
        kind = "exactly" if self.jitter.value == 0 else "statistically"
        self.readout.value = f"{len(self.data):,} branches; {kind} self-similar"


def tree_explorer(angle=25.0, jitter=0.0, depth=9, ratio=0.7, seed=0, backend=None):
    """Explore a fractal tree's angle and jitter. Returns a :class:`TreeExplorer`."""
    return TreeExplorer(angle, jitter, depth, ratio, seed, backend=backend)


class TerrainExplorer(Explorer):
    """A diamond-square terrain and an fBm profile (statistically self-affine, 7.6.1).

    Attributes
    ----------
    roughness : ipywidgets.FloatSlider
        r in (0, 1] of :func:`course.fractals.diamond_square`: the spread of the random
        displacement shrinks by r per level. Like every slider here, recomputed on release.
    depth : ipywidgets.IntSlider
        Subdivision levels of the terrain: (2**depth + 1)**2 heights.
    hurst : ipywidgets.FloatSlider
        The Hurst exponent H in (0, 1) of the fractional Brownian motion profile.
    seed : ipywidgets.IntSlider
        One seed for both panels.
    n : int
        Number of increments of the fBm profile.
    data : numpy.ndarray, shape (2**depth + 1, 2**depth + 1)
        The terrain shown (left panel, top view).
    path : numpy.ndarray, shape (n + 1,)
        The fBm profile shown (right panel).
    computations : int
        Terrains plus profiles computed so far: a change recomputes only the panel it
        concerns (the seed both).
    """

    title = "7.6.1 Statistically self-affine: diamond-square terrain, fractional Brownian motion"

    def __init__(self, roughness=0.55, depth=7, hurst=0.3, seed=0, n=2048, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_height_field

        super().__init__(figsize=(9.0, 3.8), backend=backend)
        self.n = int(n)
        self.computations = 0
        # Two panels and a colour bar take ~0.3 s a picture inline: recompute on release.
        self.roughness = widgets.FloatSlider(value=roughness, min=0.05, max=1.0, step=0.05,
                                             description="roughness r", continuous_update=False)
        self.depth = widgets.IntSlider(value=depth, min=1, max=9, description="depth",
                                       continuous_update=False)
        self.hurst = widgets.FloatSlider(value=hurst, min=0.05, max=0.95, step=0.05,
                                         description="Hurst H", continuous_update=False)
        self.seed = widgets.IntSlider(value=seed, min=0, max=99, description="seed",
                                      continuous_update=False)
        self.readout = widgets.HTML()
        for control in (self.roughness, self.depth):
            self._observe(control, lambda change: self._refresh(terrain=True))
        self._observe(self.hurst, lambda change: self._refresh(profile=True))
        self._observe(self.seed, lambda change: self._refresh(terrain=True, profile=True))
        self.controls = [self.roughness, self.depth, self.hurst, self.seed, self.readout]
        self.ax_terrain = self.figure.add_subplot(1, 2, 1)
        self.ax_profile = self.figure.add_subplot(1, 2, 2)
        self.artists.terrain = plot_height_field(self._terrain(), ax=self.ax_terrain,
                                                 view="image")
        self.artists.profile = plot_height_field(self._profile(), ax=self.ax_profile)
        self.ax_profile.set_xlabel("$t$")
        self.ax_profile.set_ylabel("$B(t)$")
        self._describe()
        self._finish()

    def _terrain(self):
        from course.fractals import diamond_square

        self.computations += 1
        self.data = diamond_square(self.depth.value, roughness=self.roughness.value,
                                   seed=self.seed.value)
        return self.data

    def _profile(self):
        from course.fractals import fractional_brownian_motion

        self.computations += 1
        self.path = fractional_brownian_motion(self.n, hurst=self.hurst.value,
                                               seed=self.seed.value)
        return self.path

    def _refresh(self, terrain=False, profile=False):
        if terrain:
            self.artists.terrain.update(self._terrain())
        if profile:
            self.artists.profile.update(self._profile())
        self._describe()
        self.redraw()

    def _describe(self):
        r, h = self.roughness.value, self.hurst.value
        side = len(self.data)
        self.ax_terrain.set_title(f"diamond-square, {side}×{side} heights, r = {r:.2f}",
                                  fontsize=12)
        self.ax_profile.set_title(f"fBm, H = {h:.2f}: graph dimension 2 − H = {2 - h:.2f}",
                                  fontsize=12)
        self.readout.value = (f"halve the ground and the terrain's heights shrink by r, i.e. "
                              f"H = −log<sub>2</sub> r = {-np.log2(r):.2f}; stretch the fBm "
                              f"time by a and its heights stretch by a<sup>{h:.2f}</sup>: "
                              "different scalings in width and height")


def terrain_explorer(roughness=0.55, depth=7, hurst=0.3, seed=0, backend=None):
    """Explore terrain roughness and the Hurst exponent. Returns a :class:`TerrainExplorer`."""
    return TerrainExplorer(roughness, depth, hurst, seed, backend=backend)


# --------------------------------------------------------------------------- self-squaring


class JuliaExplorer(_FractalExplorer):
    """The Julia set of z -> z**2 + c for a chosen c (invariant, self-squaring).

    Attributes
    ----------
    c_re, c_im : ipywidgets.FloatSlider
        Re c and Im c (recomputed on release).
    max_iter : ipywidgets.IntSlider
    c : complex
        The current parameter.
    """

    title = "7.6.1 Self-squaring: the Julia set of z ↦ z² + c"
    WINDOW = ((-1.6, 1.6), (-1.1, 1.1))

    def __init__(self, c=-0.8 + 0.156j, max_iter=200, width=480, height=330, backend=None):
        import ipywidgets as widgets

        from course.plotting import plot_escape_time

        super().__init__(figsize=(6.6, 5.0), backend=backend)
        c = complex(c)
        self.size = (int(width), int(height))
        self.c_re = widgets.FloatSlider(value=c.real, min=-1.5, max=1.0, step=0.005,
                                        description="Re c", continuous_update=False,
                                        readout_format=".3f")
        self.c_im = widgets.FloatSlider(value=c.imag, min=-1.0, max=1.0, step=0.005,
                                        description="Im c", continuous_update=False,
                                        readout_format=".3f")
        self.max_iter = widgets.IntSlider(value=max_iter, min=20, max=2000, step=10,
                                          description="max_iter", continuous_update=False)
        self._setup([self.c_re, self.c_im, self.max_iter], "")
        self.artists.fractal = plot_escape_time(self._compute(), *self.WINDOW, ax=self.ax,
                                                max_iter=self.max_iter.value)
        self.ax.set_xlabel(r"$\mathrm{Re}\,z$")
        self.ax.set_ylabel(r"$\mathrm{Im}\,z$")
        self._describe()
        self._finish()

    @property
    def c(self):
        return complex(self.c_re.value, self.c_im.value)

    def _generate(self):
        from course.fractals import julia

        return julia(self.c, *self.WINDOW, width=self.size[0], height=self.size[1],
                     max_iter=self.max_iter.value, smooth=True)

    def _refresh(self):
        self.artists.fractal.update(self._compute(), max_iter=self.max_iter.value)
        self._describe()
        self.redraw()

    def _describe(self):
        c = self.c
        self.ax.set_title(f"$c = {c.real:.3f} {'+' if c.imag >= 0 else '-'} "
                          f"{abs(c.imag):.3f}i$", fontsize=12)
        self.readout.value = ("black: starting points whose orbit stays bounded; the set is "
                              "connected exactly when c lies in the Mandelbrot set")


def julia_explorer(c=-0.8 + 0.156j, max_iter=200, backend=None):
    """Explore the Julia set as c moves. Returns a :class:`JuliaExplorer`."""
    return JuliaExplorer(c, max_iter, backend=backend)


class MandelbrotExplorer(Explorer):
    """The Mandelbrot set, zoomed and panned: infinite detail (7.6).

    Attributes
    ----------
    zoom : ipywidgets.FloatLogSlider
        Magnification, 1 to 1e12 (recomputed once, on release).
    center_x, center_y : ipywidgets.FloatText
        The centre c of the view.
    max_iter : ipywidgets.IntSlider
        Iteration limit; deep zooms need more.
    auto_iter : ipywidgets.Checkbox
        On (the default), ``max_iter`` follows the zoom
        (:func:`course.fractals.escape_time.zoom_max_iter`); moving the slider turns it off.
    zoom_in, zoom_out, reset : ipywidgets.Button
    pan : dict of ipywidgets.Button
        ``"left"``, ``"right"``, ``"up"``, ``"down"``: a quarter of the view.
    computations : int
        Escape-time images computed so far: exactly one per change of view.
    counts : numpy.ndarray
        The image shown.

    Notes
    -----
    Under ``%matplotlib widget`` a double click recentres the view on the point clicked.
    Each image is computed with smooth counts (escape radius 256) at ``supersample`` x
    ``supersample`` samples per pixel, so edges do not alias and the bands do not show.
    """

    title = "7.6 Mandelbrot set: zoom in, and there is always more structure"
    HALF_WIDTH = 1.5  # half the width of the view at zoom 1

    def __init__(self, center=(-0.6, 0.0), zoom=1.0, max_iter=None, width=440, height=360,
                 backend=None, supersample=2):
        import ipywidgets as widgets

        from course.plotting import plot_escape_time

        super().__init__(figsize=(6.4, 5.4), backend=backend)
        from course.fractals.escape_time import zoom_max_iter

        self.size = (int(width), int(height))
        self.supersample = int(supersample)
        self.computations = 0
        self._zoom_max_iter = zoom_max_iter
        self.zoom = widgets.FloatLogSlider(value=float(zoom), base=10, min=0, max=12, step=0.05,
                                           description="zoom", continuous_update=False,
                                           readout_format=".3g")
        self.center_x = widgets.FloatText(value=float(center[0]), description="Re c")
        self.center_y = widgets.FloatText(value=float(center[1]), description="Im c")
        auto = max_iter is None
        start_iter = zoom_max_iter(max(float(zoom), 1.0)) if auto else int(max_iter)
        self.max_iter = widgets.IntSlider(value=start_iter, min=50, max=20000, step=50,
                                          description="max_iter", continuous_update=False)
        self.auto_iter = widgets.Checkbox(value=auto, description="max_iter follows the zoom",
                                          indent=False)
        self.zoom_in = widgets.Button(description="zoom in ×4")
        self.zoom_out = widgets.Button(description="zoom out ÷4")
        self.reset = widgets.Button(description="reset")
        self.pan = {name: widgets.Button(description=label) for name, label in
                    (("left", "←"), ("right", "→"), ("up", "↑"), ("down", "↓"))}
        self.readout = widgets.HTML()
        for control in (self.zoom, self.center_x, self.center_y):
            self._observe(control, lambda change: self._refresh())
        self._observe(self.max_iter, lambda change: self._manual_iter())
        self._observe(self.auto_iter, lambda change: self._refresh() if change["new"] else None)
        self.zoom_in.on_click(lambda b: self._run(self.set_view, None, self.zoom.value * 4))
        self.zoom_out.on_click(lambda b: self._run(self.set_view, None, self.zoom.value / 4))
        self.reset.on_click(lambda b: self._run(self.set_view, center, zoom))
        steps = {"left": (-1, 0), "right": (1, 0), "up": (0, 1), "down": (0, -1)}
        for name, button in self.pan.items():
            button.on_click(lambda b, step=steps[name]: self._run(self.pan_by, *step))
        self.controls = [self.zoom, widgets.HBox([self.center_x, self.center_y]),
                         widgets.HBox([self.max_iter, self.auto_iter]),
                         widgets.HBox([self.zoom_in, self.zoom_out, self.reset,
                                       *self.pan.values()]), self.readout]
        self.ax = self.figure.add_subplot()
        xlim, ylim = self.window()
        self.artists.image = plot_escape_time(self._compute(), xlim, ylim, ax=self.ax,
                                              max_iter=self.max_iter.value)
        # Plain-text labels (the same upright letters as the mathtext $\mathrm{Re}\,c$):
        # matplotlib parses mathtext again for every PNG (its cache lives in the renderer,
        # which savefig makes anew), about 70 ms of each update here.
        self.ax.set_xlabel("Re\u2009c")
        self.ax.set_ylabel("Im\u2009c")
        self._describe()
        self._cid = self.figure.canvas.mpl_connect("button_press_event", self._on_click)
        self._finish()

    def window(self):
        """The view ``(xlim, ylim)`` for the current centre and zoom."""
        half_x = self.HALF_WIDTH / self.zoom.value
        half_y = half_x * self.size[1] / self.size[0]
        x, y = self.center_x.value, self.center_y.value
        return (x - half_x, x + half_x), (y - half_y, y + half_y)

    def _compute(self):
        from course.fractals import mandelbrot

        self.computations += 1
        xlim, ylim = self.window()
        self.counts = mandelbrot(xlim, ylim, width=self.size[0], height=self.size[1],
                                 max_iter=self.max_iter.value, smooth=True,
                                 supersample=self.supersample)
        return self.counts

    def _manual_iter(self):
        """The slider moved by hand: it now decides, until the box is ticked again."""
        with self.muted():
            self.auto_iter.value = False
        self._refresh()

    def _refresh(self):
        if self.auto_iter.value:
            with self.muted():
                self.max_iter.value = min(self.max_iter.max, self._zoom_max_iter(self.zoom.value))
        counts = self._compute()
        xlim, ylim = self.window()
        self.artists.image.update(counts, xlim=xlim, ylim=ylim, max_iter=self.max_iter.value)
        self._describe()
        self.redraw()

    def set_view(self, center=None, zoom=None):
        """Move to ``center`` (x, y) and/or ``zoom`` with a single recomputation."""
        with self.muted():
            if center is not None:
                self.center_x.value, self.center_y.value = map(float, center)
            if zoom is not None:
                self.zoom.value = float(np.clip(zoom, 1.0, 1e12))
        self._refresh()

    def pan_by(self, dx, dy):
        """Shift the view by (dx, dy) quarters of its width and height."""
        (x0, x1), (y0, y1) = self.window()
        self.set_view((self.center_x.value + dx * (x1 - x0) / 4,
                       self.center_y.value + dy * (y1 - y0) / 4))

    def _on_click(self, event):
        if event.inaxes is not self.ax or not getattr(event, "dblclick", False):
            return
        self._run(self.set_view, (event.xdata, event.ydata), None)

    def _describe(self):
        (x0, x1), _ = self.window()
        inside = float(np.mean(self.counts >= self.max_iter.value))
        self.readout.value = (f"view width {x1 - x0:.3g}; {inside:.1%} of the pixels never "
                              f"escape (black); {self.computations} images computed")
        self.ax.set_title(f"zoom {self.zoom.value:.3g}×", fontsize=10)

    def close(self):
        self.figure.canvas.mpl_disconnect(self._cid)
        super().close()

    def state(self):
        """The view as plain data: its centre c, zoom and max_iter."""
        return {"center": [float(self.center_x.value), float(self.center_y.value)],
                "zoom": float(self.zoom.value), "max_iter": int(self.max_iter.value)}


def mandelbrot_explorer(center=(-0.6, 0.0), zoom=1.0, max_iter=None, backend=None):
    """Explore the Mandelbrot set's infinite detail. Returns a :class:`MandelbrotExplorer`.

    ``max_iter=None`` (the default) lets the iteration limit follow the zoom.
    """
    return MandelbrotExplorer(center, zoom, max_iter, backend=backend)


# --------------------------------------------------------------------------- self-inverse


def inversion_shape(lo=(0.5, -0.5), hi=(1.5, 0.5), lines=5, density=100):
    """A square grid of ``lines`` x ``lines`` lines as one polyline, for the inversion demo.

    The rows are walked back and forth, then the columns; every joining piece runs along
    the grid's border, so the polyline draws exactly the grid (and its image under an
    inversion is one continuous curve). About ``density`` points per unit of length.

    Returns
    -------
    numpy.ndarray, shape (m, 2)
    """
    (x0, y0), (x1, y1) = lo, hi
    xs, ys = np.linspace(x0, x1, lines), np.linspace(y0, y1, lines)
    corners = []
    for j, y in enumerate(ys):  # rows, alternately left to right and right to left
        ends = (x0, x1) if j % 2 == 0 else (x1, x0)
        corners += [(ends[0], y), (ends[1], y)]
    columns = xs[::-1] if corners[-1][0] == x1 else xs
    for j, x in enumerate(columns):  # then the columns, from the corner the rows ended at
        ends = (y1, y0) if j % 2 == 0 else (y0, y1)
        corners += [(x, ends[0]), (x, ends[1])]
    corners = np.array(corners, dtype=float)
    pieces = []
    for start, end in zip(corners[:-1], corners[1:]):
        length = np.hypot(*(end - start))
        if length == 0:  # the rows end where the columns start
            continue
        count = max(2, int(np.ceil(density * length)))
        pieces.append(start + np.linspace(0.0, 1.0, count, endpoint=False)[:, None] * (end - start))
    pieces.append(corners[-1:])
    return np.vstack(pieces)


class ApollonianExplorer(Explorer):
    """The Apollonian gasket by depth, and inversion in a circle (invariant, self-inverse).

    Attributes
    ----------
    depth : ipywidgets.IntSlider
        Rounds of inversions: 2 * 3**depth + 2 circles (recomputed on release).
    radius : ipywidgets.FloatSlider
        The radius R of the circle of inversion (centre ``CENTER``) in the right panel
        (recomputed on release).
    data : numpy.ndarray, shape (2 * 3**depth + 2, 3)
        The gasket's circles (x, y, r) drawn on the left.
    shape : numpy.ndarray, shape (m, 2)
        The grid inverted on the right (:func:`inversion_shape`).
    image : numpy.ndarray, shape (m, 2)
        Its image under inversion in the circle of radius R about ``CENTER``.
    computations : int
        Gaskets plus inversions computed so far.
    """

    title = "7.6.1 Invariant, self-inverse: the Apollonian gasket and inversion in a circle"
    CENTER = (0.0, 0.0)

    def __init__(self, depth=5, radius=1.0, backend=None):
        import ipywidgets as widgets

        from course.plotting import (
            plot_fractal_circles,
            plot_fractal_points,
            plot_fractal_polyline,
        )

        super().__init__(figsize=(9.0, 4.4), backend=backend)
        self.computations = 0
        self.shape = inversion_shape()
        # Thousands of circles, two panels: ~0.3 s a picture inline, so recompute on release.
        self.depth = widgets.IntSlider(value=depth, min=0, max=8, description="depth",
                                       continuous_update=False)
        self.radius = widgets.FloatSlider(value=radius, min=0.3, max=1.5, step=0.05,
                                          description="radius R", continuous_update=False)
        self.readout = widgets.HTML()
        self._observe(self.depth, lambda change: self._refresh_gasket())
        self._observe(self.radius, lambda change: self._refresh_inversion())
        self.controls = [self.depth, self.radius, self.readout]
        self.ax_gasket = self.figure.add_subplot(1, 2, 1)
        self.ax_inversion = self.figure.add_subplot(1, 2, 2)
        self.artists.gasket = plot_fractal_circles(self._gasket(), ax=self.ax_gasket)
        self.ax_gasket.set_axis_off()
        ax = self.ax_inversion
        self.artists.shape = plot_fractal_polyline(self.shape, ax=ax, fill=False,
                                                   linewidth=1.2, label="shape")
        self.artists.image = plot_fractal_polyline(self._inversion(), ax=ax, fill=False,
                                                   color="#D55E00", linewidth=1.2,
                                                   label="its image")
        self.artists.circle = plot_fractal_polyline(self._circle(), ax=ax, fill=False,
                                                    color="0.45", linestyle="--",
                                                    linewidth=1.0, label="circle of inversion")
        self.artists.center = plot_fractal_points(np.array([self.CENTER]), ax=ax, size=5,
                                                  color="black")
        ax.legend(loc="upper left", fontsize=11)
        self._describe()
        self._finish()

    def _gasket(self):
        from course.fractals import apollonian_gasket

        self.computations += 1
        self.data = apollonian_gasket(self.depth.value)
        return self.data

    def _inversion(self):
        from course.fractals import invert_in_circle

        self.computations += 1
        self.image = invert_in_circle(self.shape, self.CENTER, self.radius.value)
        return self.image

    def _circle(self, samples=241):
        angles = np.linspace(0.0, 2.0 * np.pi, samples)
        return np.asarray(self.CENTER) + self.radius.value * np.column_stack(
            (np.cos(angles), np.sin(angles)))

    def _refresh_gasket(self):
        self.artists.gasket.update(self._gasket())
        self._describe()
        self.redraw()

    def _refresh_inversion(self):
        self.artists.image.update(self._inversion())
        self.artists.circle.update(self._circle())
        self._describe()
        self.redraw()

    def _describe(self):
        d, radius = self.depth.value, self.radius.value
        self.ax_gasket.set_title(f"depth {d}: {len(self.data):,} circles", fontsize=12)
        self.ax_inversion.set_title(f"inversion in the circle of radius R = {radius:.2f}",
                                    fontsize=12)
        self.readout.value = ("each of the four generating inversions maps the gasket onto "
                              "itself (dimension ≈ 1.3057); an inversion sends p to the point "
                              "at distance R²/|p − c| on the same ray: lines become circles "
                              "through c, and the points on the circle stay put")


def apollonian_explorer(depth=5, radius=1.0, backend=None):
    """Explore the Apollonian gasket and inversion. Returns an :class:`ApollonianExplorer`."""
    return ApollonianExplorer(depth, radius, backend=backend)
