"""The heavy ops against the exact reference: configurations of face pairs,
visibility refuted by exact segment tests, every witness checked exactly,
Filtered = Exact on every strategy."""
import random
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nvis
import nvis.testing as nt
import reference as ref


def configuration(a, b):
    """Sect. 4.3.5 from the signs of each face's vertices on the other's hyperplane."""
    def meets(f, g):
        s = {ref.sign(f.height(p)) for p in g.points}
        return "interior" if {1, -1} <= s else ("boundary" if 0 in s else "regular")
    fa, fb = ref.Face(a), ref.Face(b)
    kinds = {meets(fa, fb), meets(fb, fa)}
    return next(k for k in ("interior", "boundary", "regular") if k in kinds)


# The line-space polytopes grow fast with n: a pair of 4-simplices (n = 5)
# takes seconds, so n = 4 and 5 get a few examples and the rest n = 2, 3.
SMALL = st.integers(2, 3)
FEW = settings(max_examples=4)


@pytest.mark.parametrize("config", nt.CONFIGURATIONS)
@given(data=st.data())
def test_minimal_polytope_configuration(config, data):
    check_configuration(*data.draw(nt.face_pairs(SMALL, configuration=config)), config)


@pytest.mark.parametrize("config", nt.CONFIGURATIONS)
@FEW
@given(data=st.data())
def test_minimal_polytope_configuration_n4(config, data):
    check_configuration(*data.draw(nt.face_pairs(4, configuration=config)), config)


def check_configuration(got_config, a, b, config):
    assert configuration(a, b) == got_config == config
    f = nvis.minimal_polytope(a=a, b=b)
    e = nvis.minimal_polytope(a=a, b=b, kernel="exact")
    assert f == e
    assert f.configuration == config
    assert len(f.polytopes) in ((2, 4) if config == "interior" else (1,))
    for p in f.polytopes:
        assert p.vertices == p.f_vector[0]


@given(SMALL.flatmap(lambda n: st.tuples(nt.face_pairs(n), nt.side_cases(n))))
def test_split_filtered_equals_exact(data):
    (_, a, b), (_, flat) = data
    try:
        f = nvis.split(a=a, b=b, flat=flat)
    except nvis.Error as err:
        assert err.rule == "flat.degenerate"
        return
    assert f == nvis.split(a=a, b=b, flat=flat, kernel="exact")
    assert len(f.pieces) == len(nvis.minimal_polytope(a=a, b=b).polytopes)


def relint_point(face, rng):
    ws = [Fraction(rng.randint(1, 8)) for _ in face.points]
    total = sum(ws)
    return [sum(w * p[i] for w, p in zip(ws, face.points)) / total for i in range(face.n)]


def relevant(occluders, fa, fb):
    faces = [ref.Face(o) for o in occluders]
    in_plane = lambda o, f: all(f.height(p) == 0 for p in o.points)
    return [o for o in faces if not in_plane(o, fa) and not in_plane(o, fb)]


def check_witness(seg, fa, fb, occ, visible):
    p, q = [list(x) for x in seg.exact]
    assert seg.exact == tuple(tuple(Fraction(float(x)) for x in pt) for pt in (seg.a, seg.b))
    a, b = ref.line_point_on(p, q, fa), ref.line_point_on(p, q, fb)
    assert a is not None and b is not None
    assert fa.locate(a) == "interior" and fb.locate(b) == "interior"
    hits = [ref.segment_meets(a, b, o) for o in occ]
    if visible:
        assert not any(ref.meets_open(m) for m in hits)
    else:
        assert any(m is not None and m[2] for m in hits)


@given(nt.visibility_scenes(st.integers(2, 4)), st.randoms(use_true_random=False))
def test_visible_refuted_by_exact_segments(scene, rng):
    check_visible(scene, rng)


@settings(max_examples=3)
@given(nt.visibility_scenes(5), st.randoms(use_true_random=False))
def test_visible_refuted_by_exact_segments_n5(scene, rng):
    check_visible(scene, rng)


def check_visible(scene, rng):
    a, b, occluders = scene
    answer = nvis.visible(a=a, b=b, occluders=occluders)
    assert answer == nvis.visible(a=a, b=b, occluders=occluders, kernel="exact")
    fa, fb = ref.Face(a), ref.Face(b)
    occ = relevant(occluders, fa, fb)
    for _ in range(12):
        x, y = relint_point(fa, rng), relint_point(fb, rng)
        hits = [ref.segment_meets(x, y, o) for o in occ]
        if all(m is None for m in hits):
            assert answer.visibility != "none", "an unblocked open set of segments"
        if any(m is not None and m[2] for m in hits):
            assert answer.visibility != "full", "a blocked open set of segments"
    if answer.witness_visible is not None:
        assert answer.visibility != "none"
        check_witness(answer.witness_visible, fa, fb, occ, True)
    if answer.witness_occluded is not None:
        assert answer.visibility != "full"
        check_witness(answer.witness_occluded, fa, fb, occ, False)


def test_visible_known_answers():
    a = [[0, 0, 0], [4, 0, 0], [0, 4, 0]]
    b = [[0, 0, 4], [4, 0, 4], [0, 4, 4]]
    assert nvis.visible(a=a, b=b, occluders=[]).visibility == "full"
    wall = [[-50, -50, 2], [100, -50, 2], [-50, 100, 2]]
    assert nvis.visible(a=a, b=b, occluders=[wall]).visibility == "none"
    small = [[0.5, 0.5, 2], [1, 0.5, 2], [0.5, 1, 2]]
    r = nvis.visible(a=np.array(a, float), b=b, occluders=[np.array(small)])
    assert r.visibility == "partial"
    assert isinstance(r.witness_visible.a, np.ndarray) and r.witness_visible.a.dtype == np.float64


def test_visible_from_point():
    face = [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]]
    r = nvis.visible_from_point(point=[2, 2, 4], face=face, occluders=[])
    assert r.fraction == pytest.approx(1.0)
    assert all(isinstance(v, np.ndarray) and v.shape[1] == 3 for v in r.regions)
    half = [[-10, -10, 2], [2, -10, 2], [2, 10, 2], [-10, 10, 2]]
    r = nvis.visible_from_point(point=[2, 2, 4], face=face, occluders=[half])
    assert 0 < r.fraction < 1
