"""The heavy protocol ops: the fields go to the C++ op function in-process
(nvis._nvis.run_op, without the GIL while it works), and its answer comes
back as the small objects below."""
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Optional

import numpy as np

from . import _nvis


@dataclass(frozen=True, eq=False)
class Segment:
    """A witness: the line through ``a`` and ``b`` stabs the relative
    interiors of both faces and is unblocked (visible witness) or blocked
    (occluded witness). The end points are doubles, so ``exact`` holds their
    values exactly as Fractions; ``a``, ``b`` are float64 arrays (n,)."""
    a: np.ndarray
    b: np.ndarray

    @classmethod
    def from_answer(cls, pair):
        return cls(*(np.array(p, dtype=np.float64) for p in pair))

    # Computed when asked: a dozen Fractions cost more than the conversion
    # of the whole answer (docs/python.md).
    @cached_property
    def exact(self):
        return tuple(tuple(Fraction(float(x)) for x in p) for p in (self.a, self.b))

    # Arrays do not compare to one bool; the exact values say it all.
    def __eq__(self, other):
        return isinstance(other, Segment) and self.exact == other.exact

    def __hash__(self):
        return hash(self.exact)


@dataclass(frozen=True)
class Polytope:
    """A polytope of the line space: its vertex count and its f-vector,
    from vertices (dimension 0) up to facets."""
    vertices: int
    f_vector: tuple

    @classmethod
    def from_answer(cls, p):
        return None if p is None else cls(p["vertices"], tuple(p["f_vector"]))


@dataclass(frozen=True)
class MinimalPolytope:
    configuration: str
    polytopes: list


@dataclass(frozen=True)
class SplitPiece:
    positive: Optional[Polytope]
    negative: Optional[Polytope]


@dataclass(frozen=True)
class Split:
    pieces: list


@dataclass(frozen=True)
class Visible:
    """``visibility`` is "none", "partial" or "full"; each witness is a
    Segment or None (a label can be proven without one, docs/visibility.md)."""
    visibility: str
    witness_visible: Optional[Segment] = None
    witness_occluded: Optional[Segment] = None


@dataclass(frozen=True, eq=False)
class VisibleFromPoint:
    """``fraction`` of A's volume seen from the point (a double), and the
    seen part as convex pieces, each a float64 array (k, n) of vertices."""
    fraction: float
    regions: list

    def __eq__(self, other):
        return (isinstance(other, VisibleFromPoint) and self.fraction == other.fraction
                and len(self.regions) == len(other.regions)
                and all(np.array_equal(r, s) for r, s in zip(self.regions, other.regions)))

    __hash__ = None


def minimal_polytope(a, b, kernel="filtered"):
    """The lines stabbing faces a and b (Theorem 4, Sect. 4.3.5)."""
    r = _nvis.run_op("minimal_polytope", {"a": a, "b": b}, kernel)
    return MinimalPolytope(r["configuration"], [Polytope.from_answer(p) for p in r["polytopes"]])


def split(a, b, flat, kernel="filtered"):
    """Each polytope of minimal_polytope(a, b) split by the hyperplane dual to the flat."""
    r = _nvis.run_op("split", {"a": a, "b": b, "flat": flat}, kernel)
    return Split([SplitPiece(Polytope.from_answer(p["positive"]), Polytope.from_answer(p["negative"]))
                  for p in r["pieces"]])


def visible(a, b, occluders, kernel="filtered"):
    """Global visibility between faces a and b among the occluders (a list of faces)."""
    r = _nvis.run_op("visible", {"a": a, "b": b, "occluders": occluders}, kernel)
    witness = {k: Segment.from_answer(r[k]) for k in ("witness_visible", "witness_occluded") if k in r}
    return Visible(r["visibility"], **witness)


def visible_from_point(point, face, occluders, kernel="filtered"):
    """The part of the face that the point sees among the occluders."""
    r = _nvis.run_op("visible_from_point", {"point": point, "face": face, "occluders": occluders}, kernel)
    return VisibleFromPoint(r["fraction"], [np.array(v, dtype=np.float64) for v in r["regions"]])
