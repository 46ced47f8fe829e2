"""Slider geometry (dynamics/geometry.py and the shape keys of SliderParams), each checked
against a computation that does not use the code under test:

* c and the centroid against a fine quadrature over an independent triangulation written
  here (no closed form, no fan from the centroid), and the rectangle's closed form;
* each face's model twist (the compiled pscg_dynamics) against the ellipsoidal limit
  surface written directly in the body frame;
* the ellipsoid's pure-translation / pure-rotation resistances against the exact limit
  surface summed over support points;
* point-in-polygon against matplotlib's Path; the faces of the rectangle against the
  model's convention by hand.
"""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from matplotlib.path import Path as MplPath

from pushslider_cg.dynamics import geometry, native
from pushslider_cg.dynamics.geometry import Face, make_shape, shape_of
from pushslider_cg.dynamics.params import SliderParams, mean_radius_rectangle

U = 0.025  # the T's unit (default scale)
# The T in the frame of gym-pusht's add_tee turned by 180 deg (stem along -y), two rectangles.
T_PARTS = [(-2 * U, 2 * U, -U, 0.0), (-0.5 * U, 0.5 * U, -4 * U, -U)]  # (x0, x1, y0, y1)
L_VERTICES = [[0.0, 0.0], [0.08, 0.0], [0.08, 0.03], [0.03, 0.03], [0.03, 0.10], [0.0, 0.10]]
L_PARTS = [(0.0, 0.08, 0.0, 0.03), (0.0, 0.03, 0.03, 0.10)]


# ----------------------------------------------------------------------------
# Independent quadrature: a triangle split into m^2 congruent sub-triangles, one point
# (the sub-triangle's centroid) each.  For a smooth integrand the error is O(h^2) with
# h = side / m; |r| has one kink (at the centre), which adds O(h^3).  Measured against the
# closed form, the relative error of c falls 9x per tripling of m (1.2e-5 to 4.2e-5 at
# m = 100, 1.4e-6 to 4.6e-6 at m = 300, 1.5e-7 to 5.1e-7 at m = 900 over the four shapes):
# m = 300 and a tolerance of 1e-5.
# ----------------------------------------------------------------------------
M_SUB = 300
QUAD_TOL = 1e-5


def _triangle_points(A, B, C, m=M_SUB):
    A, B, C = (np.asarray(p, float) for p in (A, B, C))
    i, j = np.meshgrid(np.arange(m), np.arange(m), indexing="ij")
    ok = i + j <= m - 1
    i, j = i[ok], j[ok]
    up = np.stack([(i + 1 / 3) / m, (j + 1 / 3) / m], axis=-1)  # centroids of the upward sub-triangles
    ok2 = i + j <= m - 2
    down = np.stack([(i[ok2] + 2 / 3) / m, (j[ok2] + 2 / 3) / m], axis=-1)
    bary = np.vstack([up, down])
    pts = A + bary[:, :1] * (B - A) + bary[:, 1:] * (C - A)
    area = 0.5 * abs((B - A)[0] * (C - A)[1] - (B - A)[1] * (C - A)[0])
    return pts, np.full(len(pts), area / m**2)


def support(triangles):
    """Points and area weights over a union of triangles (an independent triangulation)."""
    parts = [_triangle_points(*t) for t in triangles]
    return np.vstack([p for p, _ in parts]), np.concatenate([w for _, w in parts])


def rect_triangles(parts):
    return [t for (x0, x1, y0, y1) in parts
            for t in (((x0, y0), (x1, y0), (x1, y1)), ((x0, y0), (x1, y1), (x0, y1)))]


def fan_from_first(vertices):
    """Triangles (v0, v_k, v_k+1): a fan from a vertex, valid for a convex polygon."""
    V = np.asarray(vertices, float)
    return [(V[0], V[k], V[k + 1]) for k in range(1, len(V) - 1)]


def moments(pts, w):
    """(area, centroid, mean |r - centroid|) of the weighted points."""
    A = w.sum()
    cen = (pts * w[:, None]).sum(axis=0) / A
    return A, cen, float((np.hypot(*(pts - cen).T) * w).sum() / A)


def equilateral(a):
    return [(0.0, 0.0), (a, 0.0), (0.5 * a, 0.5 * math.sqrt(3.0) * a)]


def regular_hexagon(flat_to_flat):
    R = flat_to_flat / math.sqrt(3.0)
    return [(R * math.cos(k * math.pi / 3), R * math.sin(k * math.pi / 3)) for k in range(6)]


# ----------------------------------------------------------------------------
# c, area, centroid
# ----------------------------------------------------------------------------
@pytest.mark.parametrize("a,b", [(0.09, 0.09), (0.09, 0.06), (0.02, 0.15), (1.0, 1e-3)])
def test_rectangle_c_is_the_closed_form(a, b):
    s = make_shape("rectangle", a=a, b=b)
    assert abs(s.c / mean_radius_rectangle(a, b) - 1) < 1e-9
    assert abs(s.area - a * b) < 1e-12 * a * b


def test_default_slider_numbers_are_unchanged():
    """The rectangle default: the numbers of before the shapes (c of the closed form, the
    same vector), hashable and equal to an explicit rectangle."""
    p = SliderParams()
    assert p.c == mean_radius_rectangle(0.09, 0.09) == 0.03443380724088957
    assert p.vector().tolist() == [0.03443380724088957, 0.3, 0.09] and p.p_x == -0.045
    assert p == SliderParams(0.3, 0.35, 1.05, 0.09, 0.09, 9.81, shape="rectangle") and hash(p) == hash(SliderParams())
    assert SliderParams(a=0.07, b=0.05).c == mean_radius_rectangle(0.07, 0.05)


@pytest.mark.parametrize("name", ["triangle", "hexagon", "L", "T"])
def test_c_area_and_centroid_against_quadrature(name):
    a = 0.09
    if name == "triangle":
        shape, tris, frame_shift = make_shape("triangle", a=a), fan_from_first(equilateral(a)), None
    elif name == "hexagon":
        shape, tris, frame_shift = make_shape("hexagon", a=a), fan_from_first(regular_hexagon(a)), None
    elif name == "L":
        shape, tris, frame_shift = make_shape(vertices=L_VERTICES), rect_triangles(L_PARTS), "input"
    else:
        shape, tris, frame_shift = make_shape("T", scale=U), rect_triangles(T_PARTS), "input"
    A, cen, c = moments(*support(tris))
    assert abs(shape.area / A - 1) < 1e-12  # the sub-triangles tile each triangle exactly
    assert abs(shape.c / c - 1) < QUAD_TOL, (shape.c, c)
    if frame_shift == "input":  # the body origin is the input's centroid: q -> q + offset
        assert np.allclose(shape.offset, -cen, rtol=0, atol=1e-12)
        body_A, body_cen, _ = moments(*support([tuple(np.asarray(t) + shape.offset) for t in tris]))
    else:  # centred by construction: the body vertices' own centroid is the origin
        assert np.allclose(shape.offset, 0.0)
        body_A, body_cen, body_c = moments(*support(fan_from_first(shape.vertices)))
        assert abs(body_c / c - 1) < QUAD_TOL  # the same shape (side / width a) as the one built here
    assert np.allclose(body_cen, 0.0, rtol=0, atol=1e-12)


def test_t_centroid_is_9_5_sevenths_of_a_unit_from_the_bar_edge():
    # bar area 4 at y = -0.5 u, stem area 3 at y = -2.5 u: (4 (-0.5) + 3 (-2.5)) / 7 = -9.5 / 7 u
    assert np.allclose(make_shape("T", scale=U).offset, [0.0, 9.5 / 7 * U], rtol=0, atol=1e-15)
    assert abs(make_shape("T", scale=U).area - 7 * U**2) < 1e-15


def test_contains_matches_matplotlib():
    rng = np.random.default_rng(3)
    for shape in (make_shape("T"), make_shape(vertices=L_VERTICES), make_shape("hexagon")):
        pts = rng.uniform(-0.12, 0.12, size=(4000, 2))
        expect = MplPath(shape.vertices).contains_points(pts)
        assert np.array_equal(shape.contains(pts), expect)
        assert np.array_equal(shape.contains(pts.reshape(40, 100, 2)), expect.reshape(40, 100))
        assert np.array_equal(shape.outline()[0], shape.outline()[-1])


# ----------------------------------------------------------------------------
# Faces
# ----------------------------------------------------------------------------
def test_rectangle_faces_follow_the_model_convention():
    a, b = 0.09, 0.06
    faces = make_shape("rectangle", a=a, b=b).faces
    assert faces == (Face(0, 0.0, a / 2, -b / 2, b / 2), Face(1, math.pi / 2, b / 2, -a / 2, a / 2),
                     Face(2, math.pi, a / 2, -b / 2, b / 2), Face(3, -math.pi / 2, b / 2, -a / 2, a / 2))
    assert faces[0].length == b and faces[1].half_width == a / 2
    default = SliderParams()  # face 0 of the default rectangle is today's model, number for number
    assert np.array_equal(shape_of(default).faces[0].slider(default).vector(), default.vector())
    # face 0's contact point is the model's (p_x, p_y) = (-a/2, p_y); face 1 is the edge y = -b/2
    assert np.array_equal(faces[0].contact_point(0.01), [-a / 2, 0.01])
    assert np.allclose(faces[1].contact_point(0.01), [-0.01, -b / 2], rtol=0, atol=1e-16)  # cos(pi/2) ~ 6e-17


def _on_boundary_pushing_inward(shape, face, p_y):
    """The contact point lies on the outline and the normal points into the shape (by
    matplotlib's Path, not the code under test)."""
    r = face.contact_point(p_y)
    V, W = shape.vertices, np.roll(shape.vertices, -1, axis=0)
    t = np.clip(np.einsum("ij,ij->i", r - V, W - V) / np.einsum("ij,ij->i", W - V, W - V), 0, 1)
    assert np.min(np.hypot(*(V + t[:, None] * (W - V) - r).T)) < 1e-12
    n, eps = face.normal, 1e-6
    path = MplPath(shape.vertices)
    assert path.contains_point(r + eps * n) and not path.contains_point(r - eps * n)
    return r


def _body_frame_twist(r, f, c):
    """The ellipsoidal limit surface in the body frame: force f at r gives the wrench
    [f, r x f]; the twist is along diag(1, 1, 1/c^2) w."""
    w = np.array([f[0], f[1], r[0] * f[1] - r[1] * f[0]])
    return w * np.array([1.0, 1.0, 1.0 / c**2])


def _faces_cases():
    rect = SliderParams(a=0.09, b=0.06)
    tri = SliderParams(shape="triangle", a=0.08)
    tee = SliderParams(shape="T", scale=U)
    return [("rectangle", rect, 4), ("triangle", tri, 3), ("T", tee, 8)]


@pytest.mark.parametrize("name,params,n_faces", _faces_cases(), ids=lambda v: v if isinstance(v, str) else "")
def test_each_face_twist_matches_a_body_frame_limit_surface(name, params, n_faces):
    """pscg_dynamics at [0, 0, psi_k, p_y] with the face's slider vector, sticking input:
    its (x', y', theta') is the body-frame twist (heading 0 after turning the face frame by
    psi_k) and must equal the limit surface computed in the body frame for the force that
    this input needs: a push along the normal, and one inside the friction cone."""
    dyn = native.load().fn["pscg_dynamics"]
    shape = shape_of(params)
    assert len(shape.faces) == n_faces
    for face in shape.faces:
        s = face.vector(params)
        if face.distance > 0 and face.half_width > 0:
            assert np.array_equal(face.slider(params).vector(), s)  # the rectangle-kind view
        R = np.array([[math.cos(face.psi), -math.sin(face.psi)], [math.sin(face.psi), math.cos(face.psi)]])
        for frac in (0.1, 0.5, 0.93):
            p_y = face.lo + frac * face.length
            r = _on_boundary_pushing_inward(shape, face, p_y)
            n, t = face.normal, np.array([-face.normal[1], face.normal[0]])
            for f in (n, n + 0.6 * params.mu_p * t):
                V = _body_frame_twist(r, f, params.c)
                v_contact = V[:2] + V[2] * np.array([-r[1], r[0]])  # the body point r's velocity
                u = R.T @ v_contact  # the same velocity in the face frame: [v_n, v_t]
                assert u[0] > 0
                F = np.array(dyn(np.array([0.0, 0.0, face.psi, p_y]), u, s)[0])
                got = F[:3, 0]
                assert np.max(np.abs(got - V)) <= 1e-10 * np.max(np.abs(V)), (name, face, p_y, got, V)


def test_t_faces_signed_distances_and_extents():
    """The T's shoulders lie beyond the centroid (d < 0), its bar ends beside it (the foot of
    the perpendicular off the face): kept as faces, refused by Face.slider with one line."""
    faces = make_shape("T", scale=U).faces
    y_c = -9.5 / 7 * U  # the centroid in the input frame
    psis = [round(math.degrees(f.psi)) for f in faces]
    assert psis == [0, 90, 180, 90, 180, -90, 0, 90]  # stem left first (lower than the bar's end)
    assert math.isclose(faces[0].distance, 0.5 * U) and math.isclose(faces[0].hi, -U - y_c)
    shoulders = [faces[3], faces[7]]
    assert all(math.isclose(f.distance, -(-U - y_c)) and f.distance < 0 for f in shoulders)
    ends = [faces[4], faces[6]]
    assert all(f.half_width < 0 and math.isclose(f.distance, 2 * U) for f in ends)
    for f in shoulders + ends:
        with pytest.raises(ValueError, match=r"^face \d: no rectangle describes it") as e:
            f.slider(SliderParams(shape="T"))
        assert "\n" not in str(e.value)


def test_face_slider_keeps_the_c_in_force():
    tri = SliderParams(shape="triangle")
    face = shape_of(tri).faces[1]
    s = face.slider(tri)
    assert s.shape == "rectangle" and s.vertices is None
    assert s.c == tri.c == shape_of(tri).c and s.a == 2 * face.distance and s.b == 2 * face.half_width
    assert face.slider(tri.with_(c=0.05)).c == 0.05  # a user's override wins


def test_reachable_faces_drop_a_notch_narrower_than_the_pusher():
    """A 0.1 m square with a notch 0.03 deep in its bottom edge: 6 mm wide, the pusher
    (radius 5 mm) cannot touch its floor or walls at their midpoints; 30 mm wide, it can."""
    def notched(width):
        h = 0.5 * width
        return [[0, 0], [0.05 - h, 0], [0.05 - h, 0.03], [0.05 + h, 0.03], [0.05 + h, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]]

    def in_notch(shape, f):  # the face's midpoint, in the input frame, within the notch's box
        x, y = f.contact_point(0.5 * (f.lo + f.hi)) - shape.offset
        return abs(x - 0.05) < 0.0151 and abs(y - 0.015) < 0.0151

    narrow, wide = make_shape(vertices=notched(0.006)), make_shape(vertices=notched(0.03))
    assert len(wide.faces) == 8 and len(narrow.faces) == 5
    assert not any(in_notch(narrow, f) for f in narrow.faces)
    assert sum(in_notch(wide, f) for f in wide.faces) == 3
    # a thinner pusher reaches the narrow notch's floor and walls
    assert len(make_shape(vertices=notched(0.006), pusher_radius=0.002).faces) == 8
    # the two bottom segments beside the notch push along +y: psi = pi/2, d = half the square
    bottoms = [f for f in narrow.faces if math.isclose(f.psi, math.pi / 2)]
    assert len(bottoms) == 2 and all(math.isclose(f.distance, -narrow.offset[1]) for f in bottoms)


def test_face_order_starts_near_psi_0_and_runs_ccw():
    # a square turned by 30 deg, given clockwise from an arbitrary vertex
    th = math.radians(30)
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    sq = (np.array([[0.05, 0.05], [0.05, -0.05], [-0.05, -0.05], [-0.05, 0.05]]) @ R.T).tolist()
    faces = make_shape(vertices=sq).faces
    assert [round(math.degrees(f.psi)) for f in faces] == [30, 120, -150, -60]
    s = make_shape(vertices=sq)
    assert geometry._signed_area(s.vertices) > 0  # CCW in the body frame
    assert abs(s.c / mean_radius_rectangle(0.1, 0.1) - 1) < 1e-9  # c does not depend on the turn


def test_collinear_vertices_merge():
    sq = make_shape(vertices=[[0, 0], [0.05, 0], [0.09, 0], [0.09, 0.03], [0.09, 0.09], [0.0, 0.09]])
    assert len(sq.vertices) == 4 and len(sq.faces) == 4
    assert [f.distance for f in sq.faces] == pytest.approx([0.045] * 4, abs=1e-15)


# ----------------------------------------------------------------------------
# The limit surface: the ellipsoid's resistances against the exact one over supports
# ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["triangle", "hexagon", "L", "T"])
def test_ellipsoid_resistances_against_the_exact_limit_surface(name):
    """Support points (the quadrature's, pressure m g in proportion to area): sliding in any
    direction takes mu m g = f_max and no moment about the centre of friction; spinning about
    it takes mu sum p_i |r_i| = m_max = f_max c, to the quadrature's accuracy."""
    params = {"triangle": SliderParams(shape="triangle"), "hexagon": SliderParams(shape="hexagon"),
              "L": SliderParams(vertices=L_VERTICES), "T": SliderParams(shape="T")}[name]
    shape = shape_of(params)
    tris = fan_from_first(shape.vertices) if name in ("triangle", "hexagon") else \
        [tuple(np.asarray(t) + shape.offset) for t in rect_triangles(L_PARTS if name == "L" else T_PARTS)]
    pts, w = support(tris)
    p = params.m * params.g * w / w.sum()  # normal force of each support point
    mu = params.mu_g
    for ang in np.linspace(0, 2 * np.pi, 7):
        v = np.array([math.cos(ang), math.sin(ang)])  # every point slides along v: friction -mu p v
        force = -mu * p.sum() * v
        moment = -mu * float(np.sum(p * (pts[:, 0] * v[1] - pts[:, 1] * v[0])))
        assert abs(np.linalg.norm(force) / params.f_max - 1) < 1e-12
        assert abs(moment) < 1e-12 * params.m_max
    spin = mu * float(np.sum(p * np.hypot(pts[:, 0], pts[:, 1])))  # each point's friction is tangential
    assert abs(spin / params.m_max - 1) < QUAD_TOL


# ----------------------------------------------------------------------------
# SliderParams' shape keys and bad shapes
# ----------------------------------------------------------------------------
def test_params_shape_keys_roundtrip_and_vector():
    p = SliderParams.from_dict({"vertices": L_VERTICES, "mu_p": 0.2}, "plant")
    assert p.shape == "polygon" and isinstance(p.vertices, tuple) and hash(p) == hash(SliderParams(vertices=L_VERTICES, mu_p=0.2))
    d = p.to_dict()
    assert d["vertices"] == L_VERTICES and d["shape"] == "polygon" and d["c_overridden"] is False
    back = SliderParams.from_dict({k: v for k, v in d.items() if k not in ("c", "c_overridden")}, "plant")
    assert back == p
    assert p.vector()[2] == 2 * shape_of(p).faces[0].distance and p.p_x == -shape_of(p).faces[0].distance
    assert p.c == shape_of(p).c and p.with_(c=0.04).c == 0.04
    cw = SliderParams(vertices=L_VERTICES[::-1])
    assert cw.c == pytest.approx(p.c, rel=1e-12)


BAD_SHAPES = [
    ({"vertices": [[0, 0], [1, 1], [1, 0], [0, 1]]}, "plant.vertices: the polygon intersects itself"),
    ({"vertices": [[0, 0], [1, 0]]}, "plant.vertices: a polygon needs at least 3 vertices"),
    ({"vertices": [[0, 0], [1, 0], [2, 0]]}, "plant.vertices: the polygon has zero area"),
    ({"vertices": [[0, 0], [1, 0], [float("nan"), 1]]}, r"plant.vertices\[2\]\[0\] must be finite"),
    ({"vertices": [[0, 0], [1, 0], [1, float("inf")]]}, r"plant.vertices\[2\]\[1\] must be finite"),
    ({"vertices": [[0, 0], [1, 0], [1, 1], [0, 0]]}, "plant.vertices: vertex 3 repeats vertex 0"),
    ({"vertices": [[0, 0], [1, 0], [1, 1], [1, 0], [0, 1]]}, "plant.vertices: vertex 3 repeats vertex 1"),
    ({"vertices": [[0, 0], [2, 0], [1, 0], [1, 1]]}, "plant.vertices: the polygon"),
    ({"vertices": "square"}, "plant.vertices must be a list of"),
    ({"vertices": [[0, 0], [1, 0], [1]]}, r"plant.vertices\[2\] must be a point"),
    ({"shape": "trianlge"}, "plant.shape must be one of .*did you mean 'triangle'"),
    ({"shape": "polygon"}, 'plant.shape: "polygon" needs vertices'),
    ({"shape": "T", "vertices": [[0, 0], [1, 0], [0, 1]]}, "plant.vertices: give vertices only"),
    ({"shape": "T", "scale": -0.01}, "plant.scale must be positive"),
]


@pytest.mark.parametrize("d,msg", BAD_SHAPES)
def test_bad_shapes_give_one_line(d, msg):
    with pytest.raises(ValueError, match="^" + msg) as e:
        SliderParams.from_dict(d, "plant")
    assert "\n" not in str(e.value)


def test_bad_shape_on_the_command_line_is_one_line_and_exit_2():
    r = subprocess.run([sys.executable, "-m", "pushslider_cg.run", "--scenario", "line", "--print-config",
                        "--set", "plant.vertices=[[0,0],[1,1],[1,0],[0,1]]"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "plant.vertices: the polygon intersects itself" in lines[0], r.stderr


def test_a_centre_other_than_the_centroid_moves_the_origin_and_the_faces():
    """gym-pusht's T turns about (0, -1.5 units) of t_vertices' frame, not its area centroid:
    the body origin goes there, faces are measured from it (the bar's outer edge 1.5 units
    away, the stem's end 2.5), and the default is unchanged."""
    from pushslider_cg.dynamics.geometry import t_vertices

    u = 0.03
    s = make_shape("T", scale=u, pusher_radius=0.015, centre=(0.0, -1.5 * u))
    np.testing.assert_allclose(s.vertices, t_vertices(u) - [0.0, -1.5 * u], atol=1e-15)
    np.testing.assert_allclose(s.offset, [0.0, 1.5 * u], atol=1e-15)
    d = {round(math.degrees(f.psi)): f.distance for f in s.faces if f.half_width > 0}
    assert d[-90] == pytest.approx(1.5 * u) and d[90] == pytest.approx(2.5 * u)
    assert make_shape("T", scale=u).offset[1] == pytest.approx(9.5 / 7 * u)  # the centroid, as before
    with pytest.raises(ValueError, match="centre must be a point"):
        make_shape("T", centre=(0.0,))
