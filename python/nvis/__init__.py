"""nvis: exact global visibility in line space, n = 2..5.

Every protocol op of `nvis query` (docs/protocol.md) is a function of the
same name taking the query's fields as keyword arguments, plus ``kernel``
("double", "filtered" or "exact"; default "filtered"). Points are NumPy
arrays of shape (k, n) or nested lists; n = 2..5 is read from the points.
Invalid input raises :class:`Error` (a ValueError) whose ``.rule`` names the
rule broken, with the CLI's rule names. See docs/python.md.
"""
from ._nvis import OPS as _OPS
from ._nvis import STABS_RESULTS, Error, __version__, side, side_many, stabs, stabs_many
from ._ops import (MinimalPolytope, Polytope, Segment, Split, SplitPiece, Visible, VisibleFromPoint,
                   minimal_polytope, split, visible, visible_from_point)

#: The protocol's op names, each a function of this module.
OPS = tuple(_OPS.split(", "))

__all__ = [
    "Error", "OPS", "STABS_RESULTS", "__version__",
    "side", "stabs", "side_many", "stabs_many",
    "minimal_polytope", "split", "visible", "visible_from_point",
    "MinimalPolytope", "Polytope", "Segment", "Split", "SplitPiece", "Visible", "VisibleFromPoint",
]
