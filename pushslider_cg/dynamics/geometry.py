"""Slider shapes: the polygon, its centre of friction, its limit-surface length c and the
faces a pusher can reach.  The one module that owns slider geometry.

Body frame.  The origin is the centre of friction, which under uniform support pressure is
the area centroid; ``Shape.vertices`` are counter-clockwise about it.  A shape given in
another frame (``vertices=`` or the T) is moved there: an input point q lies at
``q + offset`` in the body frame (``offset`` = minus the centroid of the input).

Faces (``Face``) use the model's conventions (``model.py``): the model pushes the face at
p_x = -a/2 of a slider whose face frame has its x axis along the face's inward normal and
its y axis that normal turned by +90 deg.  Face k's frame is the body frame turned by
``psi_k`` (the direction of the push, the inward normal), so the model's state for face k
is [x, y, theta + psi_k, p_y] and its slider vector [c, mu_p, 2 d_k]; the contact point is
R(psi_k) [-d_k, p_y] in the body frame, p_y measured from the foot of the perpendicular
from the centre.  For a convex shape d_k > 0.  For a non-convex one d_k is signed: it is
negative when the face's line passes beyond the centre (the T's shoulders, pushed towards
the bar, lie on the far side of the centroid, which is in the stem), and a face's extent
[lo, hi] need not contain p_y = 0 (the T's bar ends): the model's equations hold for any
sign (p_x = -d), only the rectangle-kind ``SliderParams`` of ``Face.slider`` cannot
describe such a face (it raises; ``Face.vector`` serves every face).

Which edges are faces: an edge is a face when a disc of radius ``pusher_radius`` touching
the edge's midpoint from outside does not overlap the polygon.  Notches narrower than the
pusher therefore drop out (their floor and walls), and so do walls shorter than the
pusher beside a concave corner.  Limit: a cavity reachable only through a neck narrower
than the pusher still counts its inner walls as faces (the test is local).

Order: the faces follow the edges counter-clockwise, starting from the face whose push
direction psi is nearest 0 (pushing along the body's +x); on a tie the one whose midpoint
is lower (smaller body y) comes first.  The rectangle's faces are therefore x = -a/2
(psi 0), y = -b/2 (psi pi/2), x = +a/2 (psi pi), y = +b/2 (psi -pi/2).

c = m_max / f_max under uniform pressure is the mean distance |r| from the centre over the
area, integrated in closed form: the polygon is a signed fan of triangles (centre, P, Q),
one per edge (exact for any simple polygon, convex or not, centre inside or outside),
and over each such triangle, in polar coordinates about the centre,
int |r| dA = (h^3 / 3) int sec^3(alpha) d alpha = [h rho s + h^3 asinh(s / h)] / 6
evaluated between the edge's ends, with h the distance from the centre to the edge's line,
s the coordinate along it from the foot of the perpendicular and rho = sqrt(h^2 + s^2).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from ..user_input import check_finite, did_you_mean

if TYPE_CHECKING:  # the type only: params imports this module
    from .params import SliderParams

__all__ = ["SHAPES", "Face", "Shape", "make_shape", "shape_of", "parse_vertices", "polygon_c", "polygon_centroid"]

SHAPES = ("rectangle", "triangle", "hexagon", "T", "polygon")
DEFAULT_PUSHER_RADIUS = 0.005  # m
# Relative tolerances (to the polygon's size) of the validity checks: well above rounding,
# well below any shape a person means.
_REL_TOL = 1e-9


@dataclass(frozen=True)
class Face:
    """One pushable edge: its push direction psi (the inward normal, body frame), its signed
    distance d from the centre (p_x = -d in its face frame) and its extent lo < p_y < hi."""

    index: int
    psi: float
    distance: float
    lo: float
    hi: float

    @property
    def length(self) -> float:
        return self.hi - self.lo

    @property
    def half_width(self) -> float:
        """Half the widest interval |p_y| <= w on the face; <= 0 when the foot of the
        perpendicular from the centre lies off the face."""
        return min(-self.lo, self.hi)

    @property
    def normal(self) -> np.ndarray:
        """The inward normal (the push direction) in the body frame."""
        return np.array([math.cos(self.psi), math.sin(self.psi)])

    def contact_point(self, p_y) -> np.ndarray:
        """The body-frame point R(psi) [-d, p_y] of the face."""
        c, s = math.cos(self.psi), math.sin(self.psi)
        return np.array([-c * self.distance - s * p_y, -s * self.distance + c * p_y])

    def vector(self, params: "SliderParams") -> np.ndarray:
        """The model's slider input for this face, [c, mu_p, 2 d] (c in force in ``params``);
        valid for every face, also those ``slider`` cannot describe."""
        return np.array([params.c, params.mu_p, 2.0 * self.distance], dtype=float)

    def slider(self, params: "SliderParams") -> "SliderParams":
        """The rectangle-kind parameters that model this face: a = 2 d, b = 2 half_width and
        the c in force in ``params`` (the shape's c, or the user's override), the shape keys
        reset to the rectangle.  ValueError for a face no rectangle describes (d <= 0, or the
        foot of the perpendicular off the face): use ``vector`` and lo / hi there."""
        if self.distance <= 0.0 or self.half_width <= 0.0:
            why = (f"its line passes {'through' if self.distance == 0 else 'beyond'} the centre (d = {self.distance:.6g} m)"
                   if self.distance <= 0.0 else
                   f"the foot of the perpendicular from the centre lies off it (p_y in [{self.lo:.6g}, {self.hi:.6g}] m)")
            raise ValueError(f"face {self.index}: no rectangle describes it, {why}; use Face.vector and lo, hi")
        return params.with_(a=2.0 * self.distance, b=2.0 * self.half_width, c=params.c,
                            shape="rectangle", vertices=None)


@dataclass(frozen=True, eq=False)
class Shape:
    """A slider's footprint in its body frame (origin at the centre of friction, CCW)."""

    kind: str
    vertices: np.ndarray = field(repr=False)
    offset: np.ndarray
    faces: tuple
    c: float
    area: float

    def outline(self) -> np.ndarray:
        """The closed polygon (first vertex repeated), shape (n + 1, 2), for plots."""
        return np.vstack([self.vertices, self.vertices[:1]])

    def contains(self, pts) -> np.ndarray:
        """Whether each body-frame point (..., 2) lies inside (even-odd rule; a point on
        the boundary may go either way)."""
        return _contains(self.vertices, pts)


def _contains(V: np.ndarray, pts) -> np.ndarray:
    """Even-odd rule: a ray from each point towards +x crosses the outline an odd number of times."""
    pts = np.asarray(pts, dtype=float)
    x, y = pts[..., 0][..., None], pts[..., 1][..., None]
    P, Q = V, np.roll(V, -1, axis=0)
    straddles = (P[:, 1] > y) != (Q[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):  # horizontal edges never straddle
        x_cross = P[:, 0] + (y - P[:, 1]) * (Q[:, 0] - P[:, 0]) / (Q[:, 1] - P[:, 1])
    return (np.count_nonzero(straddles & (x < x_cross), axis=-1) % 2) == 1


# ----------------------------------------------------------------------------
# Integrals over a polygon
# ----------------------------------------------------------------------------
def _signed_area(V: np.ndarray) -> float:
    x, y = V[:, 0], V[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def polygon_centroid(V) -> np.ndarray:
    """The area centroid of a simple polygon (either orientation), by the shoelace sums."""
    V = np.asarray(V, dtype=float)
    ref = V[0]  # about a vertex: fewer cancellations for a polygon far from the origin
    x, y = (V - ref).T
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    A = 0.5 * cross.sum()
    return ref + np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6.0 * A)


def polygon_c(V, centre=(0.0, 0.0)) -> float:
    """Mean |r - centre| over a simple polygon's area (uniform pressure), in closed form
    (module docstring)."""
    V = np.asarray(V, dtype=float) - np.asarray(centre, dtype=float)
    total = 0.0
    for P, Q in zip(V, np.roll(V, -1, axis=0)):
        L = math.hypot(*(Q - P))
        e = (Q - P) / L
        cross = P[0] * e[1] - P[1] * e[0]  # h with the sign of the triangle (centre, P, Q)
        h = abs(cross)
        if h <= 1e-15 * L:  # the edge's line passes through the centre: a triangle of zero area
            continue
        sP, sQ = float(P @ e), float(Q @ e)
        G = lambda s: (h * math.hypot(h, s) * s + h**3 * math.asinh(s / h)) / 6.0  # noqa: E731
        total += math.copysign(G(sQ) - G(sP), cross)
    return total / abs(_signed_area(V))


# ----------------------------------------------------------------------------
# Validation of a user's polygon
# ----------------------------------------------------------------------------
def parse_vertices(vertices) -> tuple:
    """``vertices`` as a tuple of (x, y) float pairs (hashable), or ValueError naming them."""
    if isinstance(vertices, (str, bytes, dict)) or not hasattr(vertices, "__iter__"):
        raise ValueError(f"vertices must be a list of [x, y] points, got {vertices!r}")
    out = []
    for i, p in enumerate(vertices):
        if isinstance(p, (str, bytes, dict)) or not hasattr(p, "__iter__") or len(list(p)) != 2:
            raise ValueError(f"vertices[{i}] must be a point [x, y], got {p!r}")
        out.append(tuple(check_finite(f"vertices[{i}][{j}]", v) for j, v in enumerate(p)))
    if len(out) < 3:
        raise ValueError(f"vertices: a polygon needs at least 3 vertices, got {len(out)}")
    return tuple(out)


def _point_segment_distance(p, a, b) -> float:
    ab = b - a
    t = min(1.0, max(0.0, float((p - a) @ ab) / float(ab @ ab)))
    return math.hypot(*(p - a - t * ab))


def _segment_distance(p1, p2, q1, q2) -> float:
    """The distance between the segments p1p2 and q1q2 (0 when they cross)."""
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2, d3, d4 = orient(q1, q2, p1), orient(q1, q2, p2), orient(p1, p2, q1), orient(p1, p2, q2)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and 0 not in (d1, d2, d3, d4):
        return 0.0

    return min(_point_segment_distance(p1, q1, q2), _point_segment_distance(p2, q1, q2),
               _point_segment_distance(q1, p1, p2), _point_segment_distance(q2, p1, p2))


def _checked_polygon(vertices) -> np.ndarray:
    """A user's polygon, validated (repeats, self-intersection, fold-backs, zero area), its
    collinear vertices merged, counter-clockwise; in the input's frame."""
    V = np.array(parse_vertices(vertices), dtype=float)
    n = len(V)
    size = float(np.max(np.ptp(V, axis=0)))
    tol = _REL_TOL * max(size, 1e-300)
    for i in range(n):
        for j in range(i + 1, n):
            if math.hypot(*(V[i] - V[j])) <= tol:
                close = " (do not close the polygon by repeating the first vertex)" if (i, j) == (0, n - 1) else ""
                raise ValueError(f"vertices: vertex {j} repeats vertex {i} {V[i].tolist()}{close}")
    if size <= 0.0:
        raise ValueError("vertices: the polygon has zero area")
    for i in range(n):  # non-adjacent edges (edge k joins vertices k and k + 1)
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            if _segment_distance(V[i], V[(i + 1) % n], V[j], V[(j + 1) % n]) <= tol:
                raise ValueError(f"vertices: the polygon intersects itself: edge {i} (vertex {i} to {(i + 1) % n}) "
                                 f"meets edge {j} (vertex {j} to {(j + 1) % n})")
    if abs(_signed_area(V)) <= _REL_TOL * size**2:  # before the folds: collinear points fold everywhere
        raise ValueError("vertices: the polygon has zero area (its vertices are collinear)")
    keep = list(range(n))
    changed = True
    while changed and len(keep) >= 3:  # merge collinear neighbours; a reversal is a fold
        changed = False
        for k in range(len(keep)):
            a, b, c = (V[keep[(k + m) % len(keep)]] for m in (-1, 0, 1))
            u, w = b - a, c - b
            if abs(u[0] * w[1] - u[1] * w[0]) <= _REL_TOL * math.hypot(*u) * math.hypot(*w):
                if float(u @ w) < 0.0:
                    raise ValueError(f"vertices: the polygon folds back on itself at vertex {keep[k]} {V[keep[k]].tolist()}")
                del keep[k]
                changed = True
                break
    V = V[keep]
    if len(V) < 3 or abs(_signed_area(V)) <= _REL_TOL * size**2:
        raise ValueError("vertices: the polygon has zero area (its vertices are collinear)")
    return V if _signed_area(V) > 0 else V[::-1].copy()


# ----------------------------------------------------------------------------
# Faces
# ----------------------------------------------------------------------------
def _reachable(V: np.ndarray, i: int, radius: float) -> bool:
    """Whether a disc of ``radius`` touching edge i's midpoint from outside stays clear of
    the polygon (module docstring)."""
    if radius <= 0.0:
        return True
    n = len(V)
    P, Q = V[i], V[(i + 1) % n]
    e = (Q - P) / math.hypot(*(Q - P))
    inward = np.array([-e[1], e[0]])
    centre = 0.5 * (P + Q) - radius * inward
    clear = radius * (1.0 - 1e-9)  # the disc touches edge i itself at distance = radius
    for j in range(n):
        if _point_segment_distance(centre, V[j], V[(j + 1) % n]) < clear:
            return False
    return not bool(_contains(V, centre))


def _faces(V: np.ndarray, radius: float) -> tuple:
    """The reachable edges of the CCW body-frame polygon V as Faces, in the module's order."""
    n = len(V)
    rows = []
    for i in range(n):
        if not _reachable(V, i, radius):
            continue
        P, Q = V[i], V[(i + 1) % n]
        d = Q - P
        e = d / math.hypot(d[0], d[1])
        nx, ny = -e[1], e[0]  # inward normal of a CCW polygon: the edge direction turned +90 deg
        tx, ty = -ny, nx  # the face frame's y axis: the normal turned +90 deg (= -e)
        psi = math.atan2(ny, nx)
        if psi <= -math.pi:  # (-pi, pi]
            psi += 2.0 * math.pi
        dist = -(P[0] * nx + P[1] * ny)
        rows.append((i, psi, dist, Q[0] * tx + Q[1] * ty, P[0] * tx + P[1] * ty, 0.5 * (P[1] + Q[1])))
    if not rows:
        raise ValueError(f"vertices: no edge of the polygon can be reached by a pusher of radius {radius} m")
    near = min(abs(r[1]) for r in rows)
    tied = [k for k, r in enumerate(rows) if abs(r[1]) <= near + 1e-9]
    start = min(tied, key=lambda k: (rows[k][5], k))
    ordered = rows[start:] + rows[:start]
    return tuple(Face(k, float(psi), float(dist), float(lo), float(hi)) for k, (_, psi, dist, lo, hi, _) in enumerate(ordered))


# ----------------------------------------------------------------------------
# The shapes
# ----------------------------------------------------------------------------
def _positive(name: str, v) -> float:
    if isinstance(v, (bool, str, bytes)) or v is None:
        raise ValueError(f"{name} must be a number, got {v!r}")
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {v!r}") from None
    if not math.isfinite(x) or x <= 0.0:
        raise ValueError(f"{name} must be positive and finite, got {v!r}")
    return x


def t_vertices(scale: float) -> np.ndarray:
    """The Push-T outline (gym-pusht's ``add_tee``: a 4 x 1 bar and a 1 x 3 stem, unit =
    scale), CCW, in gym-pusht's body frame turned by 180 deg so the stem points along -y
    (the T reads upright in a plot with y up): the origin is the middle of the bar's outer
    edge, the bar spans y in [-1, 0], the stem y in [-4, -1].  A gym-pusht pose (origin,
    angle) is ours with heading angle + pi.  (gym-pusht's ``center_of_gravity`` is the mean
    of the two rectangles' centres, 1.5 units from the origin; the area centroid used here
    is 9.5 / 7 = 1.357 units.)"""
    u = scale
    return u * np.array([[-2.0, 0.0], [-2.0, -1.0], [-0.5, -1.0], [-0.5, -4.0],
                         [0.5, -4.0], [0.5, -1.0], [2.0, -1.0], [2.0, 0.0]])


def _named_vertices(kind: str, a: float, b: float) -> np.ndarray:
    """The centred shapes, CCW about their centroid (by symmetry), a flat face at the back."""
    if kind == "rectangle":  # a along x, b along y
        A, B = 0.5 * a, 0.5 * b
        return np.array([[-A, B], [-A, -B], [A, -B], [A, B]])
    if kind == "triangle":  # equilateral, side a, the back edge at x = -a / (2 sqrt 3), apex on +x
        r = a / (2.0 * math.sqrt(3.0))
        return np.array([[-r, 0.5 * a], [-r, -0.5 * a], [2.0 * r, 0.0]])
    # hexagon: regular, flat-to-flat width a (circumradius a / sqrt 3), flats at x = +-a/2
    R = a / math.sqrt(3.0)
    ang = np.deg2rad(150.0 + 60.0 * np.arange(6))
    return np.column_stack([R * np.cos(ang), R * np.sin(ang)])


def make_shape(kind: str = "rectangle", a: float = 0.09, b: float = 0.09, scale: float = 0.025,
               vertices=None, pusher_radius: float = DEFAULT_PUSHER_RADIUS, centre=None) -> Shape:
    """A validated Shape.  kind "rectangle" (a along x, b along y), "triangle" (equilateral,
    side a), "hexagon" (regular, flat-to-flat width a), "T" (``t_vertices(scale)``) or
    "polygon" (``vertices`` [[x, y], ...] in metres, any simple polygon, either orientation;
    ``vertices`` alone implies "polygon").  ValueError with one sentence naming the key.

    ``centre`` [x, y] (m, in the frame the shape is given in: ``t_vertices``' for the T, the
    vertices' own for a polygon, the centred frame for the named shapes): the centre of friction
    when the support pressure is not uniform, so that it is not the area centroid (gym-pusht's T
    turns about the mean of its two rectangles' centres, 1.5 units from the bar's edge: the
    pusht adapter).  The body origin is put there, the faces are measured from it, and ``c`` is
    the mean distance from it over the area (give the limit surface's own c with SliderParams'
    ``c`` when the pressure is not uniform)."""
    if vertices is not None and kind == "rectangle":
        kind = "polygon"
    if kind not in SHAPES:
        raise ValueError(f"shape must be one of {list(SHAPES)}, got {kind!r}" + did_you_mean(str(kind), SHAPES))
    if kind == "polygon" and vertices is None:
        raise ValueError('shape: "polygon" needs vertices = [[x, y], ...]')
    if kind != "polygon" and vertices is not None:
        raise ValueError(f'vertices: give vertices only with shape = "polygon" (or no shape), not {kind!r}')
    radius = 0.0 if pusher_radius == 0 else _positive("pusher_radius", pusher_radius)  # 0: every edge
    if centre is not None:
        centre = tuple(check_finite(f"centre[{i}]", v) for i, v in enumerate(_pair("centre", centre)))
    key = (kind, _positive("a", a), _positive("b", b), _positive("scale", scale),
           parse_vertices(vertices) if vertices is not None else None, radius, centre)
    return _shape(*key)


def _pair(name: str, value) -> list:
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__") or len(list(value)) != 2:
        raise ValueError(f"{name} must be a point [x, y], got {value!r}")
    return list(value)


@lru_cache(maxsize=256)
def _shape(kind: str, a: float, b: float, scale: float, vertices, pusher_radius: float, centre=None) -> Shape:
    if kind in ("rectangle", "triangle", "hexagon"):
        V, offset = _named_vertices(kind, a, b), np.zeros(2)
    else:
        given = t_vertices(scale) if kind == "T" else _checked_polygon(vertices)
        offset = -polygon_centroid(given)
        V = given + offset
    if centre is not None:  # a centre of friction other than the area centroid (make_shape)
        shift = np.asarray(centre, float) + (offset if kind not in ("rectangle", "triangle", "hexagon") else 0.0)
        V, offset = V - shift, offset - shift
    V.setflags(write=False)
    offset.setflags(write=False)
    return Shape(kind, V, offset, _faces(V, pusher_radius), polygon_c(V), _signed_area(V))


def shape_of(params: "SliderParams", pusher_radius: float = DEFAULT_PUSHER_RADIUS) -> Shape:
    """The Shape of a SliderParams' shape keys (shape, a, b, scale, vertices); cached."""
    return _shape_of_keys(params.shape, params.a, params.b, params.scale, params.vertices, pusher_radius)


@lru_cache(maxsize=256)
def _shape_of_keys(kind, a, b, scale, vertices, pusher_radius) -> Shape:
    # keyed by the (hashable) keys themselves: a lookup, not a validation, per call of params.c
    return make_shape(kind, a, b, scale, vertices, pusher_radius)
