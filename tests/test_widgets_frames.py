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
    BAND_ROWS,
    FrameRenderer,
    PngEncoder,
    _adler32_combine,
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


def test_adler32_of_joined_bands_is_zlibs_adler32_of_the_whole():
    import zlib

    rng = np.random.default_rng(3)
    for first, second in [(0, 0), (1, 0), (0, 7), (5000, 70000), (65521, 65522)]:
        a = rng.integers(0, 256, first, dtype=np.uint8).tobytes()
        b = rng.integers(0, 256, second, dtype=np.uint8).tobytes()
        assert _adler32_combine(zlib.adler32(a), zlib.adler32(b), len(b)) == \
            zlib.adler32(a + b)


def test_png_encoder_decodes_to_every_frame_and_reuses_the_bands_that_did_not_change():
    rng = np.random.default_rng(2)
    encoder = PngEncoder()
    rgba = np.full((5 * BAND_ROWS + 3, 37, 4), 255, dtype=np.uint8)
    for k in range(24):
        rgba = rgba.copy()
        height, width = rgba.shape[:2]
        y = int(rng.integers(0, height))
        rgba[y:y + 5, :, :3] = rng.integers(0, 256, (min(5, height - y), width, 3))
        if k == 7:  # one transparent pixel: the whole image becomes RGBA
            rgba[3, 3, 3] = 10
        if k == 9:  # and opaque again
            rgba[3, 3, 3] = 255
        if k == 12:  # a new size: nothing to reuse
            rgba = np.full((4 * BAND_ROWS, 41, 4), 255, dtype=np.uint8)
            rgba[..., :3] = 200
        before = encoder.bands_reused
        image = Image.open(io.BytesIO(encoder.encode(rgba, dpi=200)))
        assert image.mode == ("RGBA" if k in (7, 8) else "RGB"), (k, image.mode)
        assert np.array_equal(np.asarray(image.convert("RGBA")), rgba), k
        if k not in (0, 7, 9, 12):  # a change of size or opacity compresses every band
            assert encoder.bands_reused > before, f"frame {k} reused no band"
    assert round(image.info["dpi"][0]) == 200


def test_png_encoder_refuses_what_is_not_rgba_bytes():
    with pytest.raises(ValueError, match="rgba must be an"):
        PngEncoder().encode(np.zeros((4, 4, 3), np.uint8))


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


def test_static_and_ipympl_figures_keep_their_resolution():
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


# --------------------------------------------------------------------------- ipympl drag

DRAG_SCRIPT = r"""
import matplotlib; matplotlib.use("module://ipympl.backend_nbagg")
import numpy as np
from course.widgets import _drag, bezier_explorer

explorer = bezier_explorer(samples=200)
canvas = explorer.figure.canvas
sent, asked, full_draws = [], [], []
canvas.send_binary = lambda data: sent.append(bytes(data))
send_event = canvas.send_event
canvas.send_event = lambda kind, **kw: (asked.append(kind), send_event(kind, **kw))
draw = canvas.draw
canvas.draw = lambda: (full_draws.append(1), draw())
height = canvas.get_renderer().height
requests = _drag.DrawRequests.install(canvas, [])  # the one the explorer installed


def message(kind, **content):
    canvas._handle_message(canvas, dict(type=kind, **content), [])


def mouse(kind, x, y):
    message(kind, x=x, y=height - y, button=0, buttons=1, step=0, modifiers=[], guiEvent={})


def data(x, y):
    return explorer.ax.transData.inverted().transform((x, y))


def same_as_full_draw():
    frame = np.asarray(canvas.get_renderer().buffer_rgba()).copy()
    full = explorer.frame_renderer.full_render()
    return np.abs(frame.astype(int) - full.astype(int)).max() <= 3


message("initialized")
message("draw")
dragger = explorer.draggers[0]
assert dragger.draw_frame is not None, "no blitting under ipympl"
x0, y0 = explorer.ax.transData.transform(explorer.points[2])
draws = len(full_draws)
mouse("button_press", x0, y0)
assert dragger.dragging == 2
assert explorer.frame_renderer is not None and explorer.frame_renderer.backgrounds == 1, \
    "the still part was not prepared at the press"
assert asked[-1] == "draw", asked  # the new selection asks the browser to ask for it
pictures = len(sent)
message("draw")  # the browser asks for the picture of the selection: a frame, not a full draw
assert len(full_draws) == draws and len(sent) == pictures + 1 and dragger.frames == 1
assert asked[-1] == "draw", "no prompt for the next request after a frame"
assert same_as_full_draw(), "the selection's frame differs from a full draw"

# Six motions while that prompt is on its way: nothing sent, nothing moved yet.
start, before = explorer.points.copy(), len(asked)
message_before = canvas._message
for k in range(1, 7):
    mouse("motion_notify", x0 + 3 * k, y0 + 2 * k)
assert len(asked) == before, f"motions sent {asked[before:]} while a request was coming"
assert canvas._message == message_before, "the hidden footer's read-out was sent"
assert np.array_equal(explorer.points, start) and dragger.frames == 1
message("draw")  # the request: one frame, at the latest motion
assert dragger.frames == 2 and len(full_draws) == draws, "a drag frame was a full draw"
assert np.allclose(explorer.points[2], data(x0 + 18, y0 + 12))
assert sent[-1].startswith(b"\x89PNG") and asked[-1] == "draw"
assert same_as_full_draw(), "frame != full draw"

# A request with no motion waiting is held; the next motion answers it at once.
pictures = len(sent)
message("draw")
assert len(sent) == pictures and requests.held == 1, "a request without a motion was answered"
mouse("motion_notify", x0 + 21, y0 + 14)
assert len(sent) == pictures + 1 and dragger.frames == 3 and len(full_draws) == draws
assert np.allclose(explorer.points[2], data(x0 + 21, y0 + 14))

# The release answers a held request with a full draw, the point where it was let go.
message("draw")
assert requests.held == 2
mouse("button_release", x0 + 30, y0 + 20)
assert dragger.dragging is None and np.allclose(explorer.points[2], data(x0 + 30, y0 + 20))
assert len(full_draws) == draws + 1 and dragger.frames == 3, "the release was not drawn in full"
assert same_as_full_draw()

# Outside a drag: ipympl's own protocol.
before = len(asked)
explorer.redraw()
assert asked[before:] == ["draw"], asked[before:]
message("draw")
assert len(full_draws) == draws + 2

# A prompt whose request never comes (the page went away) stops blocking draw_idle.
mouse("button_press", *explorer.ax.transData.transform(explorer.points[2]))
message("draw")  # answered by a frame, with a prompt
before = len(asked)
_drag.PROMPT_TIMEOUT = 0.0
explorer.redraw()
assert asked[before:] == ["draw"], asked[before:]
mouse("button_release", *explorer.ax.transData.transform(explorer.points[2]))

# A frame that fails is reported, and the browser still gets a picture.
message("draw")
explorer.draggers[0].draw_frame = lambda: 1 / 0
mouse("button_press", *explorer.ax.transData.transform(explorer.points[2]))
pictures = len(sent)
message("draw")
assert len(sent) == pictures + 1 and explorer.error.startswith("ZeroDivisionError"), explorer.error
print("ok")
"""


def test_ipympl_drag_frames_answer_draw_requests_pipelined_and_the_release_in_full():
    import subprocess
    import sys

    result = subprocess.run([sys.executable, "-c", DRAG_SCRIPT], capture_output=True,
                            text=True, timeout=300)
    assert result.returncode == 0 and result.stdout.strip().endswith("ok"), \
        result.stdout + result.stderr
