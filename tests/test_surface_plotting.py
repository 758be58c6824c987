"""course.plotting.surfaces through the surface interface: any surface kind draws, the
shading is Lambert's law of the surface's own normals, and the arrows are those normals."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgb

from course.bspline_surface import BSplineSurface, NURBSSurface
from course.plotting import lambert, plot_normals, plot_shaded_surface, plot_surface
from course.quadrics import sphere, torus


@pytest.fixture
def ax3d():
    fig = plt.figure()
    yield fig.add_subplot(projection="3d")
    plt.close(fig)


def hill():
    x, y = np.meshgrid(np.linspace(0, 4, 5), np.linspace(0, 3, 4), indexing="ij")
    heights = np.random.default_rng(3).uniform(0, 2, (5, 4))
    return BSplineSurface(np.stack([x, y, heights], axis=-1), 3, 3)


def test_lambert_follows_the_cosine_law():
    up = np.array([0.0, 0.0, 1.0])
    assert lambert(up, light=(0, 0, 7), ambient=0.2) == pytest.approx(1.0)
    assert lambert(up, light=(1, 0, 0), ambient=0.2) == pytest.approx(0.2)  # edge-on
    assert lambert(up, light=(0, 0, -1), ambient=0.2) == pytest.approx(0.2)  # turned away
    assert lambert(up, light=(1, 0, 1), ambient=0.0) == pytest.approx(np.sqrt(0.5))
    many = lambert(np.array([[0, 0, 1.0], [1.0, 0, 0]]), light=(0, 0, 1), ambient=0.5)
    np.testing.assert_allclose(many, [1.0, 0.5])


@pytest.mark.parametrize("make", [hill, lambda: sphere([0, 0, 0], 1.0),
                                  lambda: torus([0, 0, 0], 2.0, 0.5)])
def test_shading_is_lambert_of_the_normals(ax3d, make):
    surface = make()
    color = (0.2, 0.6, 0.8)
    patch = plot_shaded_surface(surface, ax=ax3d, samples=(9, 7), light=(1, -1, 2),
                                ambient=0.25, color=color)
    faces = patch.get_facecolor()
    assert len(faces) == 8 * 6  # one quadrilateral per cell of the 9 x 7 grid
    # matplotlib colours each cell by its first corner's value.
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 9), np.linspace(v0, v1, 7)
    expected = lambert(surface.normal(u, v, grid=True), (1, -1, 2), 0.25)[:-1, :-1]
    ratios = faces[:, :3] / np.array(to_rgb(color))
    np.testing.assert_allclose(np.sort(ratios[:, 0]), np.sort(expected.ravel()), atol=1e-6)


def test_normal_arrows_are_the_unit_normals(ax3d):
    surface = hill()
    arrows = plot_normals(surface, ax=ax3d, samples=(3, 4), length=0.5)
    # quiver keeps the shafts first, each from its tip to its tail, then the heads.
    shafts = np.asarray(arrows._segments3d[:12])
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 3), np.linspace(v0, v1, 4)
    points = surface(u, v, grid=True).reshape(-1, 3)
    normals = surface.normal(u, v, grid=True).reshape(-1, 3)
    np.testing.assert_allclose(shafts[:, 1], points, atol=1e-12)
    np.testing.assert_allclose(shafts[:, 0], points + 0.5 * normals, atol=1e-12)


def test_plot_surface_draws_any_surface_kind(ax3d):
    rng = np.random.default_rng(4)
    surface = NURBSSurface(rng.uniform(-1, 1, (4, 5, 3)), rng.uniform(0.5, 2, (4, 5)), 3, 3)
    artists = plot_surface(surface, ax=ax3d, samples=(6, 5))
    np.testing.assert_allclose(np.stack(artists.mesh, axis=-1),
                               surface(np.linspace(*surface.domain[0], 6),
                                       np.linspace(*surface.domain[1], 5), grid=True))
    assert len(artists.net._segments3d) == 4 + 5  # rows and columns of the grid


@pytest.mark.parametrize("draw", [plot_surface, plot_shaded_surface, plot_normals])
def test_non_surfaces_are_refused(ax3d, draw):
    with pytest.raises(TypeError, match="course.surface.Surface"):
        draw(np.zeros((3, 3, 3)), ax=ax3d)
