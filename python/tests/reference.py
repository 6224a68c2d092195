"""An exact reference for the bindings, independent of nvis: every value is
a fractions.Fraction of the input doubles, every test an exact sign.

- side: the sign of the (n+1)x(n+1) determinant of homogeneous rows.
- stabs: where the line meets the face's hyperplane, then that point
  against the face's facets, found by brute force in a projection of the
  hyperplane (a d-subset of the face's points spans a facet iff every
  point is on one side of it).
- segments against faces, for refuting visibility answers and checking
  witnesses.
"""
from fractions import Fraction
from itertools import combinations


def exact(points):
    return [[Fraction(x) for x in p] for p in points]


def det(m):
    m = [list(r) for r in m]
    size, sign, d = len(m), 1, Fraction(1)
    for c in range(size):
        pivot = next((r for r in range(c, size) if m[r][c] != 0), None)
        if pivot is None:
            return Fraction(0)
        if pivot != c:
            m[c], m[pivot] = m[pivot], m[c]
            sign = -sign
        d *= m[c][c]
        for r in range(c + 1, size):
            f = m[r][c] / m[c][c]
            if f:
                m[r] = [x - f * y for x, y in zip(m[r], m[c])]
    return sign * d


def sign(x):
    return (x > 0) - (x < 0)


def side(line, flat):
    return sign(det([p + [Fraction(1)] for p in exact(list(line) + list(flat))]))


def affine_independent(points, count):
    """count affinely independent points among points, or None."""
    chosen = []
    for p in points:
        if _rank(chosen + [p]) == len(chosen):
            chosen.append(p)
            if len(chosen) == count:
                return chosen
    return None


def _rank(points):
    if len(points) <= 1:
        return 0 if points else -1
    rows = [[x - y for x, y in zip(p, points[0])] for p in points[1:]]
    rank = 0
    for c in range(len(points[0])):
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


def through(points):
    """The affine function (coefficients c, constant k) of R^d vanishing on
    d affinely independent points: det[(x,1); (p_i,1)] expanded on row 0."""
    d = len(points[0])
    rows = [p + [Fraction(1)] for p in points]
    coefs = []
    for j in range(d + 1):
        minor = [[r[k] for k in range(d + 1) if k != j] for r in rows]
        coefs.append((-1) ** j * det(minor))
    return coefs[:d], coefs[d]


def evaluate(h, x):
    c, k = h
    return sum(a * b for a, b in zip(c, x)) + k


class Face:
    """A convex face: its hyperplane, a coordinate to drop for a bijective
    projection of it, and its facets in that projection."""

    def __init__(self, points):
        self.points = exact(points)
        self.n = len(self.points[0])
        span = affine_independent(self.points, self.n)
        if span is None or any(evaluate(through(span), p) != 0 for p in self.points):
            raise ValueError("not a face")
        self.plane = through(span)
        self.drop = next(i for i, c in enumerate(self.plane[0]) if c != 0)
        proj = [self.project(p) for p in self.points]
        self.facets = []
        for subset in combinations(proj, self.n - 1):
            if affine_independent(list(subset), self.n - 1) is None:
                continue
            g = through(list(subset))
            s = {sign(evaluate(g, p)) for p in proj} - {0}
            if len(s) == 1:
                self.facets.append(g if s == {1} else ([-x for x in g[0]], -g[1]))

    def project(self, p):
        return [x for i, x in enumerate(p) if i != self.drop]

    def locate(self, x):
        """'interior', 'boundary' or 'outside' for a point x of the hyperplane."""
        y = self.project(x)
        values = [evaluate(g, y) for g in self.facets]
        if any(v < 0 for v in values):
            return "outside"
        return "boundary" if any(v == 0 for v in values) else "interior"

    def height(self, p):
        return evaluate(self.plane, p)


def stabs(line, face):
    f = face if isinstance(face, Face) else Face(face)
    p, q = exact(line)
    hp, hq = f.height(p), f.height(q)
    if hp == 0 and hq == 0:
        return "in_plane"
    if hp == hq:
        return "miss"
    t = hp / (hp - hq)
    where = f.locate([a + t * (b - a) for a, b in zip(p, q)])
    return "miss" if where == "outside" else where


def segment_meets(a, b, face):
    """How the closed segment [a, b] (exact points) meets the face: None when
    it misses it, else (t0, t1, strict): the parameters of the part in the
    face, and whether it crosses the face's relative interior transversally
    at a parameter strictly between 0 and 1."""
    ha, hb = face.height(a), face.height(b)
    if ha != hb:
        t = ha / (ha - hb)
        if not 0 <= t <= 1:
            return None
        where = face.locate([x + t * (y - x) for x, y in zip(a, b)])
        return None if where == "outside" else (t, t, where == "interior" and 0 < t < 1)
    if ha != 0:
        return None
    lo, hi = Fraction(0), Fraction(1)
    pa, pb = face.project(a), face.project(b)
    for g in face.facets:
        va, vb = evaluate(g, pa), evaluate(g, pb)  # g(a + t (b - a)) = va + t (vb - va) >= 0
        if va == vb:
            if va < 0:
                return None
        elif vb > va:
            lo = max(lo, va / (va - vb))
        else:
            hi = min(hi, va / (va - vb))
    return (lo, hi, False) if lo <= hi else None


def meets_open(m):
    """Does a segment_meets result hold a parameter in (0, 1)?"""
    return m is not None and m[1] > 0 and m[0] < 1 and not (m[0] == m[1] and m[0] in (0, 1))


def line_point_on(p, q, face):
    """The point where the line pq meets the face's hyperplane, or None."""
    hp, hq = face.height(p), face.height(q)
    if hp == hq:
        return None
    t = hp / (hp - hq)
    return [a + t * (b - a) for a, b in zip(p, q)]
