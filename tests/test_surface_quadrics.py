"""Exact quadrics and surfaces of revolution (course/quadrics.py), meshes and OBJ files
(course/surface_mesh.py).

The quadrics are checked against their implicit equations and their normals against the
gradient of those equations, both written here from the geometry. The mesh's chord error
is measured by dense sampling inside every triangle; the OBJ file is parsed back here.
"""

import numpy as np
import pytest

from course.bspline_surface import BSplineSurface
from course.nurbs import NURBSCurve, circle
from course.quadrics import cylinder, revolve, sphere, torus
from course.surface_mesh import Mesh, surface_size, tessellate, to_obj

EPS = np.finfo(float).eps
CENTER = np.array([1.0, -2.0, 3.0])
T100 = np.linspace(0.0, 1.0, 100)


def test_sphere_radius_to_1e13_on_a_100_by_100_grid():
    ball = sphere(CENTER, 2.0)
    points = ball(T100, T100, grid=True)
    assert np.abs(np.linalg.norm(points - CENTER, axis=-1) - 2.0).max() <= 1e-13
    # It covers the sphere: both poles and the equator are reached.
    assert np.isclose(points[..., 2].min(), CENTER[2] - 2.0)
    assert np.isclose(points[..., 2].max(), CENTER[2] + 2.0)


def test_sphere_normals_point_outwards_including_the_poles():
    ball = sphere(CENTER, 2.0)
    points = ball(T100, T100, grid=True)
    normals = ball.normal(T100, T100, grid=True)
    # The gradient of |P - c|² - R² is 2 (P - c): the outward normal is (P - c) / R.
    np.testing.assert_allclose(normals, (points - CENTER) / 2.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ball.normal(0.3, 0.0), [0, 0, -1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(ball.normal(0.7, 1.0), [0, 0, 1], rtol=0, atol=1e-12)


def test_cylinder_is_exact_and_has_its_height():
    wall = cylinder(CENTER, 1.5, 4.0)
    points = wall(T100, T100, grid=True)
    offset = points - CENTER
    assert np.abs(np.hypot(offset[..., 0], offset[..., 1]) - 1.5).max() <= 1e-13
    np.testing.assert_allclose(offset[:, 0, 2], -2.0, rtol=0, atol=1e-14)
    np.testing.assert_allclose(offset[:, -1, 2], 2.0, rtol=0, atol=1e-14)
    normals = wall.normal(T100, T100, grid=True)
    radial = offset * [1, 1, 0] / 1.5
    np.testing.assert_allclose(normals, radial, rtol=0, atol=1e-12)


def test_torus_satisfies_its_implicit_equation():
    ring = torus(CENTER, 3.0, 1.0)
    points = ring(T100, T100, grid=True)
    offset = points - CENTER
    rho = np.hypot(offset[..., 0], offset[..., 1])
    # (ρ - R)² + z² = r²; rounding in P is about 8 eps (R + r), doubled by the squares.
    residual = (rho - 3.0) ** 2 + offset[..., 2] ** 2 - 1.0
    assert np.abs(residual).max() <= 1e-13
    # Outward normal: from the tube's centre circle to the point, divided by r.
    tube_centre = offset * [1, 1, 0] * (3.0 / rho)[..., None]
    np.testing.assert_allclose(ring.normal(T100, T100, grid=True), offset - tube_centre,
                               rtol=0, atol=1e-12)


def test_revolve_turns_every_profile_point_on_a_circle():
    profile = NURBSCurve([[1.0, 0.0, 0.0], [2.0, 0.5, 1.0], [0.5, -0.3, 2.0], [1.5, 0.0, 3.0]],
                         [1.0, 2.0, 0.5, 1.0], order=3)
    vase = revolve(profile, "z")
    v = np.linspace(*vase.domain[1], 40)
    on_profile = profile(v)
    points = vase(T100, v, grid=True)  # (100, 40, 3)
    radius = np.hypot(on_profile[:, 0], on_profile[:, 1])
    np.testing.assert_allclose(np.hypot(points[..., 0], points[..., 1]),
                               np.broadcast_to(radius, (100, 40)), rtol=0, atol=1e-13)
    np.testing.assert_allclose(points[..., 2], np.broadcast_to(on_profile[:, 2], (100, 40)),
                               rtol=0, atol=1e-13)
    # u = 0 is the profile itself.
    np.testing.assert_allclose(points[0], on_profile, rtol=0, atol=1e-13)


def test_revolve_about_any_axis_and_a_planar_profile():
    planar = NURBSCurve([[1.0, 0.0], [2.0, 1.0], [1.0, 2.0]], [1.0, 1.0, 1.0], order=3)
    in_space = NURBSCurve([[1.0, 0.0, 0.0], [2.0, 0.0, 1.0], [1.0, 0.0, 2.0]],
                          [1.0, 1.0, 1.0], order=3)
    grid = (T100[::9], T100[::11])
    np.testing.assert_allclose(revolve(planar, "z")(*grid, grid=True),
                               revolve(in_space, ((0, 0, 0), (0, 0, 5)))(*grid, grid=True),
                               rtol=0, atol=1e-14)
    # About the x axis, distances to that axis are kept instead.
    about_x = revolve(in_space, "x")(*grid, grid=True)
    radius = np.hypot(in_space(grid[1])[:, 1], in_space(grid[1])[:, 2])
    np.testing.assert_allclose(np.hypot(about_x[..., 1], about_x[..., 2]),
                               np.broadcast_to(radius, about_x.shape[:2]), rtol=0, atol=1e-13)


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: sphere([0, 0], 1.0), ValueError, "center"),
        (lambda: sphere([0, 0, 0], -1.0), ValueError, "radius"),
        (lambda: sphere([0, 0, 0], "1"), TypeError, "radius"),
        (lambda: cylinder([0, 0, 0], 1.0, 0.0), ValueError, "height"),
        (lambda: torus([0, 0, 0], 1.0, 2.0), ValueError, "minor_radius"),
        (lambda: torus([0, 0, 0], 1.0, 1.0), ValueError, "ring torus"),
        (lambda: revolve(circle([0, 0], 1.0), "w"), ValueError, "axis"),
        (lambda: revolve(circle([0, 0], 1.0), ((0, 0, 0), (0, 0, 0))), ValueError, "zero"),
        (lambda: revolve(circle([0, 0], 1.0), 5), TypeError, "axis"),
        (lambda: revolve([[1, 0, 0], [1, 0, 1]], "z"), TypeError, "profile_curve"),
    ],
)
def test_bad_input(call, error, words):
    with pytest.raises(error, match=words):
        call()


# --------------------------------------------------------------------------------- meshes


def chord_error(surface, mesh, samples=6):
    """The largest |P(u, v) - triangle(u, v)| over a dense barycentric sampling of each triangle."""
    weights = np.array([(i, j, samples - i - j) for i in range(samples + 1)
                        for j in range(samples + 1 - i)], dtype=float) / samples
    corners = mesh.parameters[mesh.triangles]  # (T, 3, 2)
    params = np.einsum("sk,tkd->tsd", weights, corners)
    flat = np.einsum("sk,tkd->tsd", weights, mesh.vertices[mesh.triangles])
    on_surface = surface(params[..., 0], params[..., 1])
    return np.linalg.norm(on_surface - flat, axis=-1).max()


def height_field():
    """A bicubic patch over a square with random heights: regular (P_u x P_v never 0)."""
    x, y = np.meshgrid(np.linspace(0, 5, 6), np.linspace(0, 4, 5), indexing="ij")
    heights = np.random.default_rng(9).uniform(-1, 1, (6, 5))
    return BSplineSurface(np.stack([x, y, heights], axis=-1), 4, 3)


MESHED = {
    "torus": lambda: torus([0, 0, 0], 3.0, 1.0),
    "sphere": lambda: sphere(CENTER, 2.0),
    "bspline": height_field,
}


@pytest.mark.parametrize("kind", MESHED)
@pytest.mark.parametrize("tol", [1e-2, 1e-3])
def test_tessellation_meets_the_chord_height(kind, tol):
    surface = MESHED[kind]()
    mesh = tessellate(surface, tol)
    assert chord_error(surface, mesh) <= tol * surface_size(surface)
    assert mesh.triangles.min() >= 0 and mesh.triangles.max() < len(mesh.vertices)
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, rtol=0, atol=1e-13)
    # Each triangle turns counter-clockwise about the normals at its corners.
    corners = mesh.vertices[mesh.triangles]
    face = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    assert np.all(np.einsum("tk,tk->t", face, mesh.normals[mesh.triangles].mean(axis=1)) > 0)


def test_finer_tolerance_gives_more_triangles():
    ring = torus([0, 0, 0], 3.0, 1.0)
    assert len(tessellate(ring, 1e-3).triangles) > len(tessellate(ring, 1e-2).triangles)


def read_obj(path):
    """A small OBJ reader: v, vn and f lines with a//a indices (1-based)."""
    vertices, normals, faces = [], [], []
    for line in path.read_text(encoding="ascii").splitlines():
        parts = line.split()
        if not parts or parts[0] == "#":
            continue
        if parts[0] == "v":
            vertices.append([float(x) for x in parts[1:]])
        elif parts[0] == "vn":
            normals.append([float(x) for x in parts[1:]])
        elif parts[0] == "f":
            pairs = [p.split("//") for p in parts[1:]]
            assert all(a == b for a, b in pairs), "each vertex uses the normal of its number"
            faces.append([int(a) for a, _ in pairs])
        else:
            raise AssertionError(f"unexpected OBJ line {line!r}")
    return np.array(vertices), np.array(normals), np.array(faces)


def test_obj_file_reads_back(tmp_path):
    mesh = tessellate(sphere(CENTER, 2.0), 1e-2)
    path = to_obj(mesh, tmp_path / "sphere.obj")
    vertices, normals, faces = read_obj(path)
    np.testing.assert_array_equal(vertices, mesh.vertices)
    np.testing.assert_array_equal(normals, mesh.normals)
    assert faces.min() == 1 and faces.max() <= len(vertices)
    np.testing.assert_array_equal(faces - 1, mesh.triangles)


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: tessellate(sphere(CENTER, 1.0), 0.0), ValueError, "tol"),
        (lambda: tessellate(sphere(CENTER, 1.0), 1.5), ValueError, "tol"),
        (lambda: tessellate(sphere(CENTER, 1.0), "fine"), TypeError, "tol"),
        (lambda: tessellate("sphere", 1e-2), TypeError, "surface"),
        (lambda: tessellate(BSplineSurface(np.zeros((3, 3, 2)), 2, 2), 1e-2), ValueError,
         "dim 3"),
        (lambda: to_obj("mesh", "x.obj"), TypeError, "mesh"),
    ],
)
def test_mesh_bad_input(call, error, words):
    with pytest.raises(error, match=words):
        call()


def test_mesh_is_a_plain_record():
    mesh = tessellate(cylinder(CENTER, 1.0, 2.0), 1e-2)
    assert isinstance(mesh, Mesh)
    assert mesh.vertices.shape == mesh.normals.shape == (len(mesh.parameters), 3)
