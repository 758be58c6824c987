"""course.gallery: every registered figure renders to a PNG that is not blank."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
import pytest

from course import gallery
from course.gallery import GALLERY, GalleryError, main_gallery, register, render_gallery


@pytest.fixture
def scratch_registry(monkeypatch):
    """A private copy of the registry, so tests can add entries without leaking them."""
    monkeypatch.setattr(gallery, "GALLERY", list(GALLERY))
    return gallery.GALLERY


def test_main_gallery_writes_every_registered_figure_and_none_is_blank(tmp_path, capsys):
    assert main_gallery(["--out", str(tmp_path), "--dpi", "60"]) == 0
    names = [entry.name for entry in gallery.GALLERY]  # after widgets, if any, registered
    assert len(names) == len(set(names)) >= 20
    written = sorted(path.stem for path in tmp_path.glob("*.png"))
    assert written == sorted(names)
    for path in tmp_path.glob("*.png"):
        image = mpimg.imread(path)
        rgb = image[..., :3].reshape(-1, 3)
        colours = np.unique(np.round(rgb * 255).astype(np.uint8), axis=0)
        assert rgb.std() > 0.01, f"{path.name} is blank"
        assert len(colours) > 8, f"{path.name} has only {len(colours)} colours"
        assert min(image.shape[:2]) > 100, f"{path.name} is tiny"
    out = capsys.readouterr().out
    assert out.count(".png") == len(names)
    assert plt.get_fignums() == []  # every figure was closed


def test_render_gallery_renders_only_the_names_asked(tmp_path):
    paths = render_gallery(tmp_path, names=["control-graph", "cantor"])
    assert [p.name for p in paths] == ["control-graph.png", "cantor.png"]
    with pytest.raises(ValueError, match="names"):
        render_gallery(tmp_path, names=["no-such-figure"])


def test_register_adds_replaces_and_accepts_objects_with_a_figure(tmp_path, scratch_registry):
    class Explorer:  # the shape of a widgets explorer: it holds its figure
        def __init__(self):
            self.figure, ax = plt.subplots()
            ax.plot([0, 1], [0, 1])

    register("test-explorer", "An explorer")(Explorer)
    register("test-explorer", "Replaced")(Explorer)
    assert [e.name for e in scratch_registry].count("test-explorer") == 1
    assert scratch_registry[-1].title == "Replaced"
    paths = render_gallery(tmp_path, names=["test-explorer"])
    assert paths[0].exists()
    with pytest.raises(ValueError, match="name"):
        register("Bad Name!")


def test_failures_are_collected_and_reported(tmp_path, scratch_registry, capsys):
    @register("test-broken")
    def broken():
        plt.figure()
        raise RuntimeError("boom")

    @register("test-not-a-figure")
    def not_a_figure():
        return 42

    with pytest.raises(GalleryError) as caught:
        render_gallery(tmp_path, names=["control-graph", "test-broken", "test-not-a-figure"])
    names = [name for name, _ in caught.value.failures]
    assert names == ["test-broken", "test-not-a-figure"]
    assert "boom" in str(caught.value) and "Figure" in str(caught.value)
    assert [p.name for p in caught.value.paths] == ["control-graph.png"]
    assert plt.get_fignums() == []  # the broken entry's figure was closed too
    status = main_gallery(["--out", str(tmp_path), "--only", "test-broken"])
    assert status == 1
    assert "boom" in capsys.readouterr().err


def test_main_gallery_lists_and_rejects_unknown_names(tmp_path, capsys):
    assert main_gallery(["--list"]) == 0
    listed = capsys.readouterr().out
    assert all(entry.name in listed for entry in gallery.GALLERY)
    with pytest.raises(SystemExit):
        main_gallery(["--out", str(tmp_path), "--only", "no-such-figure"])


def _imported_modules(path):
    import ast

    modules = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            modules.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            modules.add(node.module)
            modules.update(f"{node.module}.{alias.name}" for alias in node.names)
    return modules


def test_widgets_and_plotting_never_import_the_gallery():
    """The tie runs one way: the gallery imports widgets and plotting, never the reverse."""
    import pathlib

    import course

    root = pathlib.Path(course.__file__).parent
    files = sorted((root / "widgets").glob("*.py")) + sorted((root / "plotting").glob("*.py"))
    assert len(files) > 10
    for path in files:
        imported = _imported_modules(path)
        assert not any(name.startswith("course.gallery") for name in imported), path.name
    assert "course.widgets" in _imported_modules(root / "gallery.py")


def test_a_fresh_gallery_lists_every_explorer_without_importing_widgets_first():
    import subprocess
    import sys

    code = ("import course.gallery as g, course.widgets as w; "
            "names = {e.name for e in g.GALLERY}; "
            "assert all('explorer-' + n.replace('_explorer', '').replace('_', '-') in names "
            "for n in w.EXPLORERS), names; print(len(names))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert int(result.stdout) >= 20 + len(__import__("course.widgets").widgets.EXPLORERS)


def test_a_frozen_explorer_layout_moves_with_the_gallery_height(tmp_path):
    """fit_figure_height shrinks the knot-insertion explorer (an equal-aspect curve panel over
    a basis panel); the explorer's frozen layout would make the panels overlap."""
    render_gallery(tmp_path, names=["explorer-knot-insertion"], dpi=60)
    from course.plotting import fit_figure_height
    from course.widgets import knot_insertion_explorer

    explorer = knot_insertion_explorer(backend="static")
    figure = explorer.figure
    gallery._thaw_layout(figure)
    fit_figure_height(figure)
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    curve_panel = explorer.ax.get_tightbbox(renderer)
    basis_panel = explorer.basis_ax.get_tightbbox(renderer)
    assert curve_panel.y0 > basis_panel.y1  # the curve's x labels clear the basis panel
    plt.close(figure)


def _entry(name):
    return next(entry for entry in GALLERY if entry.name == name)


def test_the_terrain_height_axis_has_few_ticks():
    """The 3-D terrain's height axis is short on screen: seven ticks (0.5 apart) ran
    together; at most four, at round steps, read apart."""
    figure = gallery._figure_of(_entry("terrain").function(), "terrain")
    figure.canvas.draw()
    ax3 = next(ax for ax in figure.axes if ax.name == "3d")
    low, high = ax3.get_zlim()
    shown = [tick for tick in ax3.get_zticks() if low <= tick <= high]
    assert 2 <= len(shown) <= 4, shown
    steps = np.diff(shown)
    assert np.allclose(steps, steps[0]) and steps[0] in (0.5, 1.0, 2.0, 5.0), steps
    plt.close(figure)


def test_the_de_casteljau_legend_sits_below_both_panels_and_leaves_them_the_width():
    figure = gallery._figure_of(_entry("de-casteljau").function(), "de-casteljau")
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    legend = figure.legends[0].get_window_extent(renderer)
    panels = [ax.get_window_extent(renderer) for ax in figure.axes]
    assert all(legend.y1 <= panel.y0 for panel in panels)
    assert all(panel.width > 0.4 * figure.bbox.width for panel in panels)
    assert all(not ax.get_legend() for ax in figure.axes)
    plt.close(figure)


@pytest.mark.parametrize("name", ["mandelbrot", "julia"])
def test_escape_time_figures_use_smooth_counts_so_no_iteration_bands_show(name):
    """Whole-number counts draw the bands of equal count; smooth counts do not."""
    from matplotlib.image import AxesImage

    figure = gallery._figure_of(_entry(name).function(), name)
    images = [artist for ax in figure.axes for artist in ax.get_children()
              if isinstance(artist, AxesImage) and artist.get_array().ndim == 2]
    assert images
    for image in images:
        values = np.ma.compressed(image.get_array()).astype(float)
        outside = values[np.isfinite(values)]
        fractional = np.mean(np.abs(outside - np.round(outside)) > 1e-9)
        assert fractional > 0.5, f"{fractional:.0%} of the values are smooth"
    plt.close(figure)
