"""side and stabs against the exact reference, on every strategy and in
the degenerate frames; Filtered = Exact everywhere; the batch forms equal
the single calls."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import nvis
import nvis.testing as nt
import reference as ref

CERTIFIED = ["filtered", "exact"]


@given(nt.side_cases())
def test_side_matches_exact_reference(case):
    line, flat = case
    expected = ref.side(line, flat)
    for k in CERTIFIED:
        assert nvis.side(line=line, flat=flat, kernel=k) == expected


@given(nt.degenerate(nt.side_cases(degenerate_only=True)))
def test_side_in_degenerate_frames(framed):
    (line, flat), _ = framed
    expected = ref.side(line, flat)
    assert nvis.side(line=line, flat=flat) == expected
    assert nvis.side(line=line, flat=flat, kernel="exact") == expected


@given(nt.side_cases())
def test_side_double_gives_a_sign(case):
    line, flat = case
    assert nvis.side(line=line, flat=flat, kernel="double") in (-1, 0, 1)


@given(nt.side_cases())
def test_side_accepts_numpy_arrays(case):
    line, flat = case
    assert nvis.side(np.array(line), np.array(flat)) == nvis.side(line, flat)


@given(nt.stabs_cases())
def test_stabs_matches_exact_reference(case):
    line, face, _ = case
    expected = ref.stabs(line, face)
    for k in CERTIFIED:
        assert nvis.stabs(line=line, face=face, kernel=k) == expected


@given(nt.degenerate(nt.stabs_cases()))
def test_stabs_in_degenerate_frames(framed):
    (line, face, _), _ = framed
    assert nvis.stabs(line=line, face=face) == ref.stabs(line, face)


@given(nt.stabs_cases().filter(lambda c: c[2] != "outside"))
def test_stabs_aims_hit_their_answers(case):
    # the strategy aims where it says: each aim gives its answer
    line, face, aim = case
    expected = {"interior": "interior", "vertex": "boundary", "edge": "boundary",
                "parallel": "miss", "in_plane": "in_plane"}[aim]
    assert ref.stabs(line, face) == expected


@given(nt.faces())
def test_faces_are_valid_faces(face):
    ref.Face(face)
    n = len(face[0])
    line = [[0.0] * n, [1.0] * n]
    assert nvis.stabs(line, face) in nvis.STABS_RESULTS


@given(st.integers(2, 5).flatmap(lambda n: st.lists(nt.side_cases(n), min_size=1, max_size=20)))
def test_side_many_equals_side(cases):
    lines = np.array([c[0] for c in cases])
    flats = np.array([c[1] for c in cases])
    for k in ["double", "filtered", "exact"]:
        got = nvis.side_many(lines, flats, kernel=k)
        assert got.dtype == np.int8
        assert list(got) == [nvis.side(l, f, kernel=k) for l, f in cases]


@given(st.integers(2, 5).flatmap(lambda n: st.tuples(nt.faces(n), st.lists(nt.side_cases(n), min_size=1,
                                                                           max_size=10))))
def test_stabs_many_equals_stabs(data):
    face, cases = data
    lines = np.array([c[0] for c in cases])
    got = nvis.stabs_many(lines, np.array(face))
    assert [nvis.STABS_RESULTS[i] for i in got] == [ref.stabs(c[0], face) for c in cases]
    per_case = nvis.stabs_many(lines, np.array([face] * len(cases)))
    assert list(per_case) == list(got)


def test_side_examples_of_the_readme():
    assert nvis.side(line=[[0, 0], [1, 0]], flat=[[0.5, 1]]) == 1
    assert nvis.stabs(line=[[0.2, 0.2, -1], [0.2, 0.2, 1]], face=[[0, 0, 0], [2, 0, 0], [0, 2, 0]]) == "interior"


def test_numbers_are_the_nearest_doubles():
    from fractions import Fraction
    big = 2 ** 80 + 1  # rounds to 2^80
    assert nvis.side([[0, 0], [big, 0]], [[2 ** 80, 0]]) == 0
    assert nvis.side([[0, 0], [1, 0]], [[Fraction(1, 3), np.float32(1)]]) == 1
    assert nvis.side([[np.int64(0), 0], [1, 0]], [[0, -1]]) == -1
