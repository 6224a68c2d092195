"""Hypothesis strategies for nvis and for projects that test against it.

Every strategy draws exact inputs: coordinates are small dyadic rationals
(integers over powers of two), so each is a double, and every incidence a
strategy builds (a point on a face's hyperplane, a flat point on a line, a
vertex of one face on the other's hyperplane) holds exactly in the doubles,
not only up to rounding. The transforms applied on top (axis permutations
and reflections, per-axis power-of-two scalings, far integer translations)
are exact too, so they keep every incidence and every sign.

Faces are lists of points (lists of floats); ``n`` is 2..5. Strategies that
take ``n`` accept an int or a strategy of ints (default: all of 2..5).

Public strategies, with what each aims at:

- ``dimensions()``: n in 2..5.
- ``simplices(n)``: n affinely independent points spanning a hyperplane
  (the smallest faces; for n = 2 a segment).
- ``convex_polygons(n)``: faces of n + 1 to n + 4 points in one hyperplane,
  some of them not extreme (the protocol allows and ignores those).
- ``faces(n)``: either, in a random hyperplane (tilted, exact).
- ``face_pairs(n, configuration)``: two faces in the configuration of the
  paper's Sect. 4.3.5: "regular" (neither supporting hyperplane meets the
  other face), "boundary" (one meets the other face on its relative
  boundary only: a shared vertex or edge on it), "interior" (one cuts the
  other face's relative interior, so minimal_polytope splits the pair).
  Faces of n >= 4 are simplices here and in the scenes: the line-space
  polytopes grow fast with the vertex count (seconds per pair).
- ``side_cases(n)``: (line, flat) pairs, generic and degenerate (flat points
  on the line, coplanar, sign exactly 0, 2^-k off degenerate).
- ``stabs_cases(n)``: (line, face) pairs aimed at every answer: through an
  interior point, a vertex, a boundary point, outside, parallel, in the
  face's hyperplane.
- ``degenerate(case)``: wraps a strategy of point structures in the
  degenerate frames: integer grids, 2^-k perturbations, far frames
  (translated by up to 2^40), per-axis scalings by 2^-60..2^60, and
  magnitudes near 1e-300 and 1e+300 (2^-990, 2^990).
- ``visibility_scenes(n)``: (a, b, occluders) with A and B facing each
  other and occluders between them: none, small blockers (partial), a wall
  (none), holes, and occluders in A's hyperplane (which occlude nothing).
"""
from fractions import Fraction

from hypothesis import strategies as st

__all__ = [
    "dimensions", "simplices", "convex_polygons", "faces", "face_pairs", "side_cases", "stabs_cases",
    "degenerate", "visibility_scenes", "transform", "CONFIGURATIONS",
]

CONFIGURATIONS = ("regular", "boundary", "interior")


def dimensions():
    """n in 2..5."""
    return st.integers(2, 5)


def _dims(n):
    return dimensions() if n is None else (st.just(n) if isinstance(n, int) else n)


def _dyadic(lo, hi, bits=2):
    """A rational in [lo, hi] with denominator 2^bits, as a float (exact)."""
    return st.integers(lo * 2 ** bits, hi * 2 ** bits).map(lambda k: k / 2 ** bits)


def _rank(points):
    """The affine rank of points, exactly (Gaussian elimination over Fractions)."""
    if not points:
        return -1
    rows = [[Fraction(x) - Fraction(y) for x, y in zip(p, points[0])] for p in points[1:]]
    rank, cols = 0, len(points[0])
    for c in range(cols):
        pivot = next((r for r in range(rank, len(rows)) if rows[r][c] != 0), None)
        if pivot is None:
            continue
        rows[rank], rows[pivot] = rows[pivot], rows[rank]
        for r in range(len(rows)):
            if r != rank and rows[r][c] != 0:
                f = rows[r][c] / rows[rank][c]
                rows[r] = [x - f * y for x, y in zip(rows[r], rows[rank])]
        rank += 1
    return rank


def _spans_hyperplane(points, n):
    return _rank(points) == n - 1


def _flat_points(n, count, lo=0, hi=4):
    """count points of the hyperplane x_n = 0 (coordinate n-1 is 0)."""
    point = st.lists(_dyadic(lo, hi, 1), min_size=n - 1, max_size=n - 1).map(lambda p: p + [0.0])
    return st.lists(point, min_size=count, max_size=count)


def _tilt(points, slopes, height):
    """Lifts points of x_n = 0 onto x_n = height + slopes . x (exact dyadics)."""
    return [p[:-1] + [height + sum(s * x for s, x in zip(slopes, p[:-1]))] for p in points]


@st.composite
def _base_face(draw, n, extra):
    pts = draw(_flat_points(n, n + extra).filter(lambda ps: _spans_hyperplane(ps, n)))
    return pts


def simplices(n=None):
    """n affinely independent points of the n-space spanning a hyperplane."""
    return _dims(n).flatmap(lambda d: _lifted(_base_face(d, 0), d))


def convex_polygons(n=None):
    """Faces of n+1..n+4 coplanar points, hull full-dimensional in the hyperplane."""
    return _dims(n).flatmap(lambda d: st.integers(1, 4).flatmap(lambda e: _lifted(_base_face(d, e), d)))


@st.composite
def _lifted(draw, face, n):
    """A face of x_n = 0 moved onto a random tilted hyperplane, then transformed."""
    pts = draw(face)
    slopes = draw(st.lists(_dyadic(-1, 1, 2), min_size=n - 1, max_size=n - 1))
    height = draw(_dyadic(-4, 4, 1))
    return transform_points(_tilt(pts, slopes, height), draw(transform(n)))


def faces(n=None):
    """A simplex or a convex polygon in a random hyperplane."""
    return st.one_of(simplices(n), convex_polygons(n))


# Exact transforms: a permutation of the axes, reflections, power-of-two
# scalings per axis and an integer translation. They map hyperplanes to
# hyperplanes and keep every sign of side up to the reflections' and the
# permutation's parity (tests that compare signs use the reference).
@st.composite
def transform(draw, n, max_exponent=4, max_shift=8):
    perm = draw(st.permutations(range(n)))
    signs = draw(st.lists(st.sampled_from([1, -1]), min_size=n, max_size=n))
    exps = draw(st.lists(st.integers(-max_exponent, max_exponent), min_size=n, max_size=n))
    shift = draw(st.lists(st.integers(-max_shift, max_shift), min_size=n, max_size=n))
    return perm, signs, exps, shift


def transform_points(points, t):
    perm, signs, exps, shift = t
    return [[signs[i] * p[perm[i]] * 2.0 ** exps[i] + shift[i] for i in range(len(p))] for p in points]


def _max_extra(n):
    """Points beyond a simplex in the faces of pairs and scenes: the line-space
    polytopes grow fast with them (a pair of 6-point faces of the 4-space
    took 40 s in minimal_polytope), so faces of n >= 4 are simplices."""
    return 2 if n <= 3 else 0


@st.composite
def face_pairs(draw, n=None, configuration=None):
    """(configuration, a, b): faces in the given configuration of Sect. 4.3.5
    (drawn among the three when None). A lies in x_n = 0 of its own frame;
    B faces it (regular), touches H_A with a vertex or an edge outside A
    (boundary) or crosses H_A outside A (interior); then both are
    transformed by the same exact transform."""
    d = draw(_dims(n))
    config = configuration or draw(st.sampled_from(CONFIGURATIONS))
    a = draw(_base_face(d, draw(st.integers(0, _max_extra(d)))))
    b = draw({"regular": _regular_b, "boundary": _boundary_b, "interior": _interior_b}[config](d))
    t = draw(transform(d))
    return config, transform_points(a, t), transform_points(b, t)


@st.composite
def _regular_b(draw, n):
    # Over A's box [0,4]^(n-1), 2 + slopes . x >= 2 - 4 (n-1)/16 >= 1 > 0.
    pts = draw(_base_face(n, draw(st.integers(0, _max_extra(n)))))
    slopes = draw(st.lists(_dyadic(-1, 1, 4).map(lambda s: s / 16), min_size=n - 1, max_size=n - 1))
    return _tilt(pts, slopes, draw(_dyadic(1, 4, 1)) + 1)


@st.composite
def _boundary_b(draw, n):
    # H_B: x_n = (x_1 + 1) + small slopes; B has x_1 in [0,4] except its
    # vertex (or edge) at x_1 = -1, which lies on H_A; H_B stays above A.
    edge = n >= 3 and draw(st.booleans())
    small = st.lists(_dyadic(-1, 1, 4).map(lambda s: s / 16), min_size=n - 2, max_size=n - 2)
    slopes = [1.0] + ([0.0] * (n - 2) if edge else draw(small))
    rest = draw(_flat_points(n, n - (2 if edge else 1), 0, 4))
    touching = draw(_flat_points(n, 2 if edge else 1, 0, 4))
    touching = [[-1.0] + p[1:] for p in touching]
    pts = touching + rest
    if not _spans_hyperplane(pts, n):
        more = _flat_points(n, n - len(touching), 0, 4)
        pts = touching + draw(more.filter(lambda r: _spans_hyperplane(touching + r, n)))
    lifted = [p[:-1] + [sum(s * (x - o) for s, x, o in zip(slopes, p[:-1], touching[0][:-1]))] for p in pts]
    return lifted


@st.composite
def _interior_b(draw, n):
    # H_B: x_n = x_1 + 1; B's x_1 in [-4, 0]: it crosses H_A at x_1 = -1,
    # outside A's box, and H_B is at height >= 1 over A.
    pts = draw(_flat_points(n, n + draw(st.integers(0, _max_extra(n))), -4, 0)
               .filter(lambda ps: _spans_hyperplane(ps, n))
               .filter(lambda ps: min(p[0] for p in ps) < -1 < max(p[0] for p in ps)))
    return [p[:-1] + [p[0] + 1] for p in pts]


@st.composite
def side_cases(draw, n=None, degenerate_only=False):
    """(line, flat): a line [P, Q] and n-1 flat points. Half of the cases are
    degenerate by construction (a flat point on the line or in the plane of
    the line and the other flat points: sign exactly 0), some of those moved
    by 2^-k off degeneracy (k = 1..52); the rest generic."""
    d = draw(_dims(n))
    coord = _dyadic(-8, 8, 2)
    pt = st.lists(coord, min_size=d, max_size=d)
    p, q = draw(st.lists(pt, min_size=2, max_size=2, unique_by=tuple))
    flat = draw(st.lists(pt, min_size=d - 1, max_size=d - 1))
    if degenerate_only or draw(st.booleans()):
        # a flat point as an exact affine combination of P, Q and the others
        pool = [p, q] + flat[1:]
        ws = draw(st.lists(st.integers(-2, 2), min_size=len(pool), max_size=len(pool)))
        total = sum(ws)
        ws[0] += 1 - total
        flat[0] = [sum(w * x[i] for w, x in zip(ws, pool)) for i in range(d)]
        if draw(st.booleans()):
            k = draw(st.integers(1, 52))
            i = draw(st.integers(0, d - 1))
            flat[0][i] += (1 + abs(flat[0][i])) * 2.0 ** -k
    return [p, q], flat


@st.composite
def stabs_cases(draw, n=None):
    """(line, face, aim): a line aimed at a face's interior point, a vertex,
    an edge point, a point outside it, parallel to its hyperplane or inside
    it; `aim` says which ("interior", "boundary" for vertex and edge,
    "miss" for outside and parallel, "in_plane" are the answers)."""
    d = draw(_dims(n))
    base = draw(_base_face(d, draw(st.integers(0, 2))))
    aim = draw(st.sampled_from(["interior", "vertex", "edge", "outside", "parallel", "in_plane"]))
    # The lexicographically least point is a vertex of the hull; two
    # vertices bound an edge when the face is a simplex of n >= 3.
    base.sort()
    if aim == "edge" and (len(base) != d or d < 3):
        aim = "vertex"
    ws = draw(st.lists(st.integers(1, 4), min_size=len(base), max_size=len(base)))
    total = sum(ws)
    centroid = [sum(w * p[i] for w, p in zip(ws, base)) / total for i in range(d)]
    target = {"interior": centroid, "vertex": base[0],
              "edge": [(a + b) / 2 for a, b in zip(base[0], base[1])],
              "outside": [x + 9 if i == 0 else x for i, x in enumerate(base[0])]}.get(aim, centroid)
    direction = draw(st.lists(_dyadic(-2, 2, 1), min_size=d, max_size=d)
                     .filter(lambda v: any(v[:-1]) if aim in ("parallel", "in_plane") else v[-1] != 0))
    if aim in ("parallel", "in_plane"):
        direction[-1] = 0.0
    lift = 1.0 if aim == "parallel" else 0.0
    p = [x + (lift if i == d - 1 else 0) for i, x in enumerate(target)]
    p = [x - v for x, v in zip(p, direction)]
    q = [x + 2 * v for x, v in zip(p, direction)]
    t = draw(transform(d))
    line = transform_points([p, q], t)
    return line, transform_points(base, t), aim


def degenerate(case_strategy, n_of=lambda case: None):
    """Moves each drawn case (a nested structure of points) into a
    degenerate frame: an integer grid (scaled by 2^8, which puts the
    strategies' dyadic coordinates on integers), far frames
    (translated by up to 2^40), per-axis scalings by 2^-60..2^60 and
    magnitudes 2^-990 and 2^990 (about 1e-300, 1e+300). Scalings and
    translations by integers are exact and keep every incidence."""
    return st.tuples(case_strategy, st.sampled_from(["grid", "far", "axes", "tiny", "huge"]),
                     st.randoms(use_true_random=False)).map(lambda t: _reframe(*t))


def _reframe(case, frame, rng):
    n = _first_point_len(case)
    if frame == "grid":
        f = lambda i, x: x * 256.0
    elif frame == "far":
        shift = [rng.randint(-2 ** 40, 2 ** 40) for _ in range(n)]
        f = lambda i, x: x + shift[i]
    elif frame == "axes":
        exps = [rng.randint(-60, 60) for _ in range(n)]
        f = lambda i, x: x * 2.0 ** exps[i]
    else:
        e = -990 if frame == "tiny" else 990
        f = lambda i, x: x * 2.0 ** e
    return _map_points(case, f), frame


def _first_point_len(x):
    while isinstance(x[0], (list, tuple)):
        x = x[0]
    return len(x)


def _map_points(x, f):
    if isinstance(x, (list, tuple)) and x and not isinstance(x[0], (list, tuple)):
        return [f(i, v) for i, v in enumerate(x)] if all(isinstance(v, (int, float)) for v in x) else x
    if isinstance(x, (list, tuple)):
        return [_map_points(e, f) for e in x]
    return x


@st.composite
def visibility_scenes(draw, n=None, max_occluders=4):
    """(a, b, occluders): A in x_n = 0 over [0,4]^(n-1), B at height 4
    (slightly tilted), occluders between them. A scene is one of: no
    occluders (full), small blockers (partial, usually), a wall covering the
    whole shaft (none), a wall leaving part of the shaft open plus blockers, or blockers
    plus an occluder lying in H_A (which occludes nothing). All exact; the
    same exact transform is applied to the whole scene."""
    d = draw(_dims(n))
    a = draw(_base_face(d, draw(st.integers(0, min(1, _max_extra(d))))))
    b = _tilt(draw(_base_face(d, draw(st.integers(0, min(1, _max_extra(d)))))), [0.0] * (d - 1), 4.0)
    kind = draw(st.sampled_from(["empty", "blockers", "wall", "gap", "in_plane"]))
    occ = []
    if kind in ("blockers", "in_plane", "gap"):
        for _ in range(draw(st.integers(1, max_occluders))):
            o = draw(_flat_points(d, d, -1, 5).filter(lambda ps: _spans_hyperplane(ps, d)))
            slopes = draw(st.lists(_dyadic(-1, 1, 3).map(lambda s: s / 32), min_size=d - 1, max_size=d - 1))
            occ.append(_tilt(o, slopes, draw(_dyadic(1, 3, 2))))
    if kind in ("wall", "gap"):
        occ.append(_wall(d, 2.0, -64.0 if kind == "wall" else 2.0))
    if kind == "in_plane":
        occ.append(draw(_base_face(d, 0)))
    t = draw(transform(d))
    return transform_points(a, t), transform_points(b, t), [transform_points(o, t) for o in occ]


def _wall(n, height, lo):
    """A big simplex at x_n = height, its corner at (lo, ..., lo): lo = -64
    covers the whole shaft over [0,4]^(n-1); lo = 2 leaves open the part
    where some coordinate is below 2."""
    size = 64.0 * n
    corner = [lo] * (n - 1)
    pts = [corner + [height]]
    for i in range(n - 1):
        p = list(corner)
        p[i] += size
        pts.append(p + [height])
    return pts
