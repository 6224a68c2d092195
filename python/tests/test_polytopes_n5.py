"""minimal_polytope and split at n = 5, against facts that do not come from
nvis: every number below is an exact Fraction computation or a theorem.

- Two 4-simplices in the regular configuration: their minimal polytope has
  exactly the m * k = 25 vertices a_i ^ b_j (Theorem 4). Each is extreme:
  the Theorem 3 constraints of A's facets through a_i and of B's facets
  through b_j are non-negative on every generator, and their sum vanishes
  on a_i ^ b_j alone (a_l lies on every facet of A through a_i only when
  l = i, and no b_j lies on H_A).
- Its dimension is the rank of the 25 Pluecker vectors minus one (computed
  here in Fractions), and its f-vector satisfies Euler's relation and the
  degree bounds of any polytope (every vertex on at least d edges, every
  facet with at least d ridges, each ridge in two facets).
- An invertible affine map x -> Mx + t is linear on homogeneous points,
  hence a linear isomorphism of the line space that keeps the generators'
  orientation: the image of a pair has the same f-vector.
- Split by the hyperplane dual to a flat: the sides of the 25 vertices are
  exact determinants (reference.side). A polytope on one side of the
  hyperplane is whole on that side; one cut by it gives two pieces of its
  dimension that share the section, whose vertices are the vertices on
  the hyperplane and one point per edge crossing it: at least d of them
  (the section is a (d-1)-polytope), and at most the vertices on it plus
  one per pair of vertices of opposite sides.

An n = 5 polytope of a random pair has thousands of facets and millions of
faces (a few tenths of a second to count), and a cut of it took a minute:
the splits cut images of the standard pair (80 facets), and the examples
are few and fixed (the "ci" profile of conftest.py derandomizes them).
"""
from fractions import Fraction
from itertools import combinations

from hypothesis import given, settings
from hypothesis import strategies as st

import nvis
import nvis.testing as nt
import reference as ref

N = 5


def pluecker(p, q):
    """The coordinates p_i q_j - p_j q_i (i < j) of the line through the
    affine points p and q, homogeneous (x, 1), in Fractions."""
    hp, hq = [Fraction(x) for x in p] + [Fraction(1)], [Fraction(x) for x in q] + [Fraction(1)]
    return [hp[i] * hq[j] - hp[j] * hq[i] for i, j in combinations(range(len(hp)), 2)]


def rank(rows):
    """The rank of a list of Fraction vectors (Gaussian elimination)."""
    rows, r = [list(x) for x in rows], 0
    for c in range(len(rows[0])):
        pivot = next((i for i in range(r, len(rows)) if rows[i][c] != 0), None)
        if pivot is None:
            continue
        rows[r], rows[pivot] = rows[pivot], rows[r]
        for i in range(r + 1, len(rows)):
            if rows[i][c] != 0:
                f = rows[i][c] / rows[r][c]
                rows[i] = [x - f * y for x, y in zip(rows[i], rows[r])]
        r += 1
    return r


def check_polytope_facts(p, d):
    """A d-polytope's f-vector: d entries, Euler's relation, the degree bounds."""
    f = p.f_vector
    assert len(f) == d
    assert p.vertices == f[0]
    assert sum((-1) ** i * x for i, x in enumerate(f)) == 1 - (-1) ** d
    assert 2 * f[1] >= d * f[0]
    assert 2 * f[d - 2] >= d * f[d - 1]


def generators(a, b):
    return [(p, q) for p in a for q in b]


def regular(a, b):
    """Is each face strictly on one side of the other's hyperplane?"""
    def off(f, g):
        face = ref.Face(f)
        heights = [face.height(p) for p in ref.exact(g)]
        return all(h > 0 for h in heights) or all(h < 0 for h in heights)
    return off(a, b) and off(b, a)


def check_regular_simplices(a, b):
    """The facts of Theorem 4 for a regular pair of 4-simplices; returns the
    polytope and its dimension."""
    assert regular(a, b)
    got = nvis.minimal_polytope(a=a, b=b)
    assert got.configuration == "regular"
    assert len(got.polytopes) == 1
    p = got.polytopes[0]
    d = rank([pluecker(x, y) for x, y in generators(a, b)]) - 1
    assert d == 14  # dim(H_A ^ H_B) = 5 * 5 - C(5, 2) = 15 for distinct hyperplanes
    assert p.vertices == len(a) * len(b) == 25
    check_polytope_facts(p, d)
    return p, d


# face_pairs draws the regular pairs of n >= 4 as simplices.
@settings(max_examples=2)
@given(nt.face_pairs(N, configuration="regular"))
def test_minimal_polytope_n5_regular_simplices(pair):
    _, a, b = pair
    assert len(a) == len(b) == N
    check_regular_simplices(a, b)


def standard_simplex(h):
    """The origin and the unit points of x_5 = h's first four axes."""
    return [[0.0] * 4 + [h]] + [[float(i == j) for j in range(4)] + [h] for i in range(4)]


@st.composite
def affine_maps(draw):
    """x -> Mx + t with small integers (exact in doubles on integer points), M invertible."""
    entries = st.integers(-2, 2)
    m = draw(st.lists(st.lists(entries, min_size=N, max_size=N), min_size=N, max_size=N)
             .filter(lambda m: ref.det([[Fraction(x) for x in r] for r in m]) != 0))
    t = draw(st.lists(st.integers(-8, 8), min_size=N, max_size=N))
    return m, t


def apply(f, points):
    m, t = f
    return [[float(sum(r[j] * p[j] for j in range(N)) + s) for r, s in zip(m, t)] for p in points]


def test_minimal_polytope_n5_standard_simplices():
    p, _ = check_regular_simplices(standard_simplex(0.0), standard_simplex(1.0))
    e = nvis.minimal_polytope(a=standard_simplex(0.0), b=standard_simplex(1.0), kernel="exact")
    assert e.polytopes == [p]


@settings(max_examples=3)
@given(affine_maps())
def test_minimal_polytope_n5_affine_image_keeps_f_vector(f):
    a, b = standard_simplex(0.0), standard_simplex(1.0)
    fa, fb = apply(f, a), apply(f, b)
    image, _ = check_regular_simplices(fa, fb)
    assert image == nvis.minimal_polytope(a=a, b=b).polytopes[0]


@st.composite
def flats_for(draw, a, b):
    """Four points of the 5-space: random, or through a vertex of A, or
    through a vertex of A and one of B (so 5 or 9 of the a_i ^ b_j lie on the
    hyperplane), or far from both faces."""
    coord = st.integers(-16, 16).map(lambda k: k / 4)
    point = st.lists(coord, min_size=N, max_size=N)
    kind = draw(st.sampled_from(["random", "vertex of A", "vertices of A and B", "far"]))
    fixed = {"random": [], "far": [], "vertex of A": [draw(st.sampled_from(a))],
             "vertices of A and B": [draw(st.sampled_from(a)), draw(st.sampled_from(b))]}[kind]
    rest = draw(st.lists(point, min_size=N - 1 - len(fixed), max_size=N - 1 - len(fixed)))
    if kind == "far":
        rest = [[x + 64 for x in p] for p in rest]
    return fixed + rest


def flat_degenerate(flat):
    return ref.affine_independent(ref.exact(flat), N - 1) is None


def check_split(a, b, flat, kernel="filtered"):
    whole, d = check_regular_simplices(a, b)
    got = nvis.split(a=a, b=b, flat=flat, kernel=kernel)
    assert len(got.pieces) == 1
    piece = got.pieces[0]
    sides = [ref.side([p, q], flat) for p, q in generators(a, b)]
    pos, neg, zero = sides.count(1), sides.count(-1), sides.count(0)
    if neg == 0:
        assert piece.negative is None and piece.positive == whole
    elif pos == 0:
        assert piece.positive is None and piece.negative == whole
    else:
        for part in (piece.positive, piece.negative):
            check_polytope_facts(part, d)
        section = piece.positive.vertices - pos
        assert section == piece.negative.vertices - neg
        assert max(d, zero) <= section <= zero + pos * neg
    return got


# About a second an example (a cut doubles the faces to count), Exact too.
@settings(max_examples=5)
@given(affine_maps().flatmap(lambda f: st.tuples(st.just(f), flats_for(apply(f, standard_simplex(0.0)),
                                                                         apply(f, standard_simplex(1.0))))))
def test_split_n5_vertex_sides(case):
    f, flat = case
    a, b = apply(f, standard_simplex(0.0)), apply(f, standard_simplex(1.0))
    if flat_degenerate(flat):
        assert _rule(lambda: nvis.split(a=a, b=b, flat=flat)) == "flat.degenerate"
        return
    assert check_split(a, b, flat) == nvis.split(a=a, b=b, flat=flat, kernel="exact")


# Every line from A (x_5 = 0) to B (x_5 = 1) meets x_5 = 1/2 in [0, 1]^4,
# where this 3-flat (x_1 = 100) is not: no generator meets it, so all are on
# one side, the same one (the cone is connected), and swapping two of the
# flat's points swaps the side.
FAR_FLAT = [[100, 0, 0, 0, 0.5], [100, 1, 0, 0, 0.5], [100, 0, 1, 0, 0.5], [100, 0, 0, 1, 0.5]]


def test_split_n5_one_side():
    a, b = standard_simplex(0.0), standard_simplex(1.0)
    for flat in (FAR_FLAT, [FAR_FLAT[1], FAR_FLAT[0]] + FAR_FLAT[2:]):
        sides = {ref.side([p, q], flat) for p, q in generators(a, b)}
        assert len(sides) == 1 and 0 not in sides
        piece = check_split(a, b, flat).pieces[0]
        assert (piece.positive is None) == (sides == {-1})


def _rule(call):
    try:
        call()
    except nvis.Error as e:
        return e.rule
    return None
