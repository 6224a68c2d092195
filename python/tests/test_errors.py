"""Bad input raises nvis.Error (a ValueError) with the CLI's rule names, and
never crashes the interpreter; several threads may call at once."""
import math
import threading

import numpy as np
import pytest

import nvis
import reference as ref

TRI = [[0, 0, 0], [2, 0, 0], [0, 2, 0]]
LINE = [[0.2, 0.2, -1], [0.2, 0.2, 1]]


def rule_of(f, **kw):
    with pytest.raises(nvis.Error) as info:
        f(**kw)
    assert isinstance(info.value, ValueError)
    assert str(info.value)
    return info.value.rule


@pytest.mark.parametrize("kw, rule", [
    (dict(line=[[0, 0]], flat=[[1, 1]]), "line.two_points"),
    (dict(line=5, flat=[[1, 1]]), "line.two_points"),
    (dict(line=[[0, 0], [0, 0]], flat=[[1, 1]]), "line.distinct_points"),
    (dict(line=[[0], [1]], flat=[[1]]), "point.dimension"),
    (dict(line=[[0] * 6, [1] * 6], flat=[[1] * 6] * 5), "point.dimension"),
    (dict(line=[[0, 0], [1, 0, 0]], flat=[[1, 1]]), "point.mixed_dimensions"),
    (dict(line=[[0, 0], [1, 0]], flat=[[1, 1], [2, 2]]), "flat.count"),
    (dict(line=[[0, 0], [1, 0]], flat=[[1, "x"]]), "point.number"),
    (dict(line=[[0, 0], [1, True]], flat=[[1, 1]]), "point.number"),
    (dict(line=[[0, 0], [1, math.nan]], flat=[[1, 1]]), "number.range"),
    (dict(line=[[0, 0], [1, math.inf]], flat=[[1, 1]]), "number.range"),
    (dict(line=[[0, 0], [10 ** 400, 0]], flat=[[1, 1]]), "number.range"),
    (dict(line=[[0, 0], 7], flat=[[1, 1]]), "point.array"),
    (dict(line=[[0, 0], [1, 0]], flat=[[1, 1]], kernel="fast"), "query.kernel"),
    (dict(line=np.array([[0, 0], [0, 0]]), flat=np.array([[1, 1]])), "line.distinct_points"),
    (dict(line=np.array([["a", "b"], ["c", "d"]]), flat=[[1, 1]]), "point.number"),
])
def test_side_rules(kw, rule):
    assert rule_of(nvis.side, **kw) == rule


@pytest.mark.parametrize("face, rule", [
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]], "face.not_planar"),
    ("abc", "face.array"),
])
def test_stabs_rules(face, rule):
    assert rule_of(nvis.stabs, line=LINE, face=face) == rule


def test_the_cli_rules_come_through_the_ops():
    assert rule_of(nvis.visible, a=TRI, b=TRI, occluders=[]).startswith("face")
    assert rule_of(nvis.visible, a=TRI, b=[[0, 0, 1]], occluders=[]).startswith("face")
    assert rule_of(nvis.visible, a=TRI, b=TRI, occluders=5) == "occluders.array"
    assert rule_of(nvis.minimal_polytope, a=[], b=TRI) == "face.too_few_points"
    assert rule_of(nvis.visible_from_point, point=[0, 0, 0], face=TRI, occluders=[]) == "point.in_face_plane"
    assert rule_of(nvis.visible, a=TRI, b=TRI, occluders=[], kernel="no") == "query.kernel"
    assert rule_of(nvis.split, a=TRI, b=[[0, 0, 1], [1, 0, 1], [0, 1, 1]], flat=[[0, 0, 0]]) == "flat.count"


def test_python_values_that_json_cannot_hold():
    deep = []
    for _ in range(100):
        deep = [deep]
    assert rule_of(nvis.visible, a=deep, b=TRI, occluders=[]) == "python.nesting"
    loop = []
    loop.append(loop)
    assert rule_of(nvis.visible, a=loop, b=TRI, occluders=[]) == "python.nesting"
    assert rule_of(nvis.visible, a=[object()], b=TRI, occluders=[]) == "python.type"


def test_batch_rules():
    lines = np.zeros((3, 2, 3))
    lines[:, 1, 0] = 1
    flats = np.ones((3, 2, 3))
    assert nvis.side_many(lines, flats).shape == (3,)
    bad = lines.copy()
    bad[1, 1, 0] = 0
    assert rule_of(nvis.side_many, lines=bad, flats=flats) == "line.distinct_points"
    assert rule_of(nvis.side_many, lines=lines, flats=np.ones((3, 3, 3))) == "flat.count"
    assert rule_of(nvis.side_many, lines=lines, flats=np.ones((4, 2, 3))) == "batch.length"
    assert rule_of(nvis.side_many, lines=lines, flats=np.ones((3, 2, 4))) == "point.mixed_dimensions"
    nan = lines.copy()
    nan[2, 0, 0] = np.nan
    assert rule_of(nvis.side_many, lines=nan, flats=flats) == "number.range"
    assert rule_of(nvis.side_many, lines=np.zeros((3, 2, 6)), flats=np.ones((3, 5, 6))) == "point.dimension"
    assert rule_of(nvis.stabs_many, lines=lines, faces=np.zeros((3, 3))) == "face.too_few_points"
    assert "case 0" in str(pytest.raises(nvis.Error, nvis.stabs_many, lines, np.zeros((3, 3, 3))).value)


# The batches find a NaN or an infinity by the bits of the exponent: each
# non-finite value is refused with its case, and the extreme finite ones
# (the largest double, the smallest subnormal, -0.0) are accepted.
@pytest.mark.parametrize("value", [np.inf, -np.inf, np.nan, -np.nan])
@pytest.mark.parametrize("where", [(0, 0, 0), (2, 1, 2), (6, 0, 1)])
def test_batch_not_finite_found_with_its_case(value, where):
    lines = np.zeros((7, 2, 3))
    lines[:, 1, 0] = 1
    lines[where] = value
    err = pytest.raises(nvis.Error, nvis.side_many, lines, np.ones((2, 3))).value
    assert err.rule == "number.range" and f"case {where[0]} " in str(err)
    err = pytest.raises(nvis.Error, nvis.stabs_many, np.zeros((7, 2, 3)) + [[0, 0, -1], [0, 0, 1]], lines).value
    assert err.rule == "number.range" and f"case {where[0]} " in str(err)


@pytest.mark.parametrize("value", [np.finfo(float).max, -np.finfo(float).max, 5e-324, -0.0])
def test_batch_extreme_finite_accepted(value):
    lines = np.zeros((3, 2, 3))
    lines[:, 1, 0] = 1
    lines[1, 0, 2] = value
    flat = np.array([[0.0, 1, 1], [0, 2, 1]])
    want = [ref.side(l.tolist(), flat.tolist()) for l in lines]
    assert nvis.side_many(lines, flat, kernel="exact").tolist() == want


def test_threads_agree_with_one_thread():
    rng = np.random.default_rng(1)
    lines = rng.integers(-4, 5, size=(20000, 2, 3)).astype(float)
    lines[:, 1, 2] += 9  # distinct points
    flats = rng.integers(-4, 5, size=(20000, 2, 3)).astype(float)
    expected = nvis.side_many(lines, flats, kernel="exact")
    scene = dict(a=TRI, b=[[0, 0, 2], [2, 0, 2], [0, 2, 2]], occluders=[[[0.1, 0.1, 1], [0.5, 0.1, 1], [0.1, 0.5, 1]]])
    want = nvis.visible(**scene)
    errors = []

    def work():
        try:
            for _ in range(5):
                assert (nvis.side_many(lines, flats) == expected).all()
                assert nvis.visible(**scene) == want
                assert nvis.side(lines[0], flats[0]) == expected[0]
        except Exception as e:  # reported in the main thread
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors


def test_version_comes_from_cmake():
    import re
    from pathlib import Path
    cmake = (Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    assert nvis.__version__ == re.search(r"project\(nvis VERSION ([0-9.]+)", cmake).group(1)
