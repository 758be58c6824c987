"""The inline explorers' drawing path (course/widgets/_frames.py): fast, and the same picture.

Each frame is the still part of the figure (drawn once) with only the moving artists drawn
over it. These tests compare it with what a full draw of the same figure shows, pixel by
pixel, after the changes that move artists, that change the limits, the titles and the
legends, and check that the still part is drawn again exactly when it must be.
"""

import io

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from PIL import Image

from course.widgets import (
    EXPLORERS,
    basis_explorer,
    bezier_explorer,
    bezier_surface_explorer,
    bspline_explorer,
)
from course.widgets._frames import (
    FrameRenderer,
    display_metadata,
    encode_png,
)

SAMPLES = 200

#: Largest difference, in 8-bit levels, between a frame and a full draw: the still layers
#: are blended in floating point, Agg blends each primitive in 8 bits.
LEVELS = 3


def frame_and_full(explorer):
    renderer = explorer.frame_renderer
    frame = renderer.render().copy()
    full = renderer.full_render()
    return frame, full


def assert_same_picture(frame, full):
    assert frame.shape == full.shape
    difference = np.abs(frame.astype(int) - full.astype(int)).max(axis=2)
    assert difference.max() <= LEVELS, (
        f"the frame differs from a full draw by up to {difference.max()} levels at "
        f"{np.count_nonzero(difference > LEVELS)} pixels")


def decode(png):
    return np.asarray(Image.open(io.BytesIO(png)))


# --------------------------------------------------------------------------- the encoder


def test_encode_png_round_trips_opaque_and_transparent_pixels():
    rng = np.random.default_rng(1)
    rgba = rng.integers(0, 256, size=(7, 5, 4), dtype=np.uint8)
    rgba[..., 3] = 255
    png = encode_png(rgba, dpi=200)
    image = Image.open(io.BytesIO(png))
    assert image.mode == "RGB" and image.size == (5, 7)
    assert np.array_equal(np.asarray(image), rgba[..., :3])
    assert round(image.info["dpi"][0]) == 200
    rgba[2, 3, 3] = 10
    image = Image.open(io.BytesIO(encode_png(rgba)))
    assert image.mode == "RGBA" and np.array_equal(np.asarray(image), rgba)


@pytest.mark.parametrize("bad", [np.zeros((4, 4, 3), np.uint8), np.zeros((4, 4, 4)),
                                 np.zeros((4, 4), np.uint8)])
def test_encode_png_refuses_what_is_not_rgba_bytes(bad):
    with pytest.raises(ValueError, match="rgba must be an"):
        encode_png(bad)


# --------------------------------------------------------------------------- retina


def test_inline_picture_has_twice_the_pixels_it_is_shown_at():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    (output,) = explorer.output.outputs
    import base64

    image = decode(base64.b64decode(output["data"]["image/png"]))
    shown = output["metadata"]["image/png"]
    assert shown == display_metadata(explorer.figure)
    width, height = explorer.figure.get_size_inches() * 100
    assert shown["width"] == round(width) and shown["height"] == round(height)
    assert abs(image.shape[1] - 2 * shown["width"]) <= 1
    assert abs(image.shape[0] - 2 * shown["height"]) <= 1


def test_static_figures_keep_their_resolution():
    assert bezier_explorer(samples=SAMPLES, backend="static").figure.dpi == 100
    assert bezier_explorer(samples=SAMPLES, backend="static").frame_renderer is None


# --------------------------------------------------------------------------- same picture


def test_bezier_frames_equal_a_full_draw_as_lambda_moves():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    renderer = explorer.frame_renderer
    assert renderer.blitting
    for lam in (0.1, 0.37, 0.8, 0.55):
        explorer.lam.value = lam
        assert_same_picture(*frame_and_full(explorer))
    explorer.hull.value = False  # a moving artist hidden
    assert_same_picture(*frame_and_full(explorer))


def test_lambda_moves_do_not_draw_the_still_part_again():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    renderer = explorer.frame_renderer
    for lam in (0.2, 0.3, 0.4):  # the legend prints λ: it becomes a moving artist
        explorer.lam.value = lam
    backgrounds, frames = renderer.backgrounds, renderer.frames
    for lam in (0.45, 0.5, 0.6, 0.7, 0.75):
        explorer.lam.value = lam
    assert renderer.frames == frames + 5
    assert renderer.backgrounds == backgrounds, "λ moved and the axes were drawn again"


def test_the_still_part_is_drawn_again_when_the_limits_change():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    renderer = explorer.frame_renderer
    explorer.lam.value = 0.3
    backgrounds = renderer.backgrounds
    xlim = explorer.ax.get_xlim()
    explorer.index.value = 4
    explorer.x.value = explorer.x.max  # far right: the view grows, new ticks
    assert explorer.ax.get_xlim()[1] > xlim[1]
    assert renderer.backgrounds > backgrounds
    assert_same_picture(*frame_and_full(explorer))


def test_the_still_part_follows_a_new_title_and_a_new_legend():
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    explorer.lam.value = 0.3
    backgrounds = explorer.frame_renderer.backgrounds
    explorer.add.click()  # degree 5: a new title, new construction lines and legend entries
    assert "degree n = 5" in explorer.ax.get_title()
    assert explorer.frame_renderer.backgrounds > backgrounds
    assert_same_picture(*frame_and_full(explorer))
    explorer.remove.click()
    assert_same_picture(*frame_and_full(explorer))


def test_a_changed_still_artist_is_never_left_stale():
    """Change a title behind the explorer's back: the next frame must show it."""
    explorer = bezier_explorer(samples=SAMPLES, backend="inline")
    explorer.lam.value = 0.3
    explorer.ax.set_title("a title set from a notebook cell")
    explorer.redraw()
    assert_same_picture(*frame_and_full(explorer))
    explorer.ax.set_xlim(-3, 9)
    explorer.redraw()
    assert_same_picture(*frame_and_full(explorer))


def test_two_axes_and_their_legends_equal_a_full_draw():
    bspline = bspline_explorer(samples=SAMPLES, backend="inline")
    bspline.index.value = 3
    bspline.y.value = bspline.y.value + 0.4
    bspline.order.value = 3
    assert_same_picture(*frame_and_full(bspline))
    basis = basis_explorer(backend="inline")
    basis.lam.value = 0.7
    basis.degree.value = 5  # the legend gains entries: relayout
    assert_same_picture(*frame_and_full(basis))


def test_a_3d_figure_is_drawn_in_full_each_time():
    explorer = bezier_surface_explorer(backend="inline")
    renderer = explorer.frame_renderer
    assert not renderer.blitting
    frames, backgrounds = renderer.frames, renderer.backgrounds
    sliders = [c for c in explorer.controls if hasattr(c, "step") and hasattr(c, "max")]
    sliders[-1].value = sliders[-1].max
    assert renderer.frames > frames and renderer.backgrounds - backgrounds == \
        renderer.frames - frames
    assert_same_picture(*frame_and_full(explorer))


def _numeric_controls(explorer):
    found, stack = [], list(explorer.controls)
    while stack:
        widget = stack.pop(0)
        stack.extend(getattr(widget, "children", ()))
        if hasattr(widget, "min") and hasattr(widget, "max") and hasattr(widget, "value") \
                and not getattr(widget, "disabled", False):
            found.append(widget)
    return found


@pytest.mark.parametrize("name", sorted(EXPLORERS))
def test_every_inline_explorer_draws_what_a_full_draw_draws(name):
    explorer = EXPLORERS[name](backend="inline")
    assert isinstance(explorer.frame_renderer, FrameRenderer)
    assert_same_picture(*frame_and_full(explorer))
    control = _numeric_controls(explorer)[-1]
    value = control.value
    for target in (control.min + 0.7 * (control.max - control.min), value):
        control.value = type(value)(target)
        assert explorer.error is None, explorer.error
        assert_same_picture(*frame_and_full(explorer))
