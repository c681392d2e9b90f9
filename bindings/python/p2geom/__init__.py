"""p2geom — the geometry of the projective plane P².

Points and lines are homogeneous 3-vectors, homographies, conics and dual
conics are 3×3 arrays (row-major, float64).  Every function takes array-likes
and returns new numpy arrays; a C status code other than P2_OK becomes an
exception, a subclass of :class:`p2geom.Error` per code, whose message names
the function, the argument and the rule.  The C library's man pages
(``man p2geom``) are the reference for the mathematics.

The implementation lives in private modules (``p2geom._estimate`` …): the
public namespace is the API and nothing else.
"""
# In a build tree the compiled module lives in another directory than these
# sources; extend_path joins the two into one package (a no-op when installed).
__path__ = __import__("pkgutil").extend_path(__path__, __name__)

from ._core import (  # noqa: E402,F401
    Error, InvalidArgument, NonFinite, Degenerate, IdealPoint, NoConvergence,
    OutOfMemory, OutOfRange, DEFAULT_TOL, CLASSIFY_TOL, SINGULAR_TOL, strerror, status_rule,
    homography_natural, version, __version__,
)
from ._linalg import *  # noqa: E402,F401,F403
from ._conic import *  # noqa: E402,F401,F403
from ._hierarchy import *  # noqa: E402,F401,F403
from ._geometry import *  # noqa: E402,F401,F403
from ._estimate import *  # noqa: E402,F401,F403
from ._refine import *  # noqa: E402,F401,F403
from ._robust import *  # noqa: E402,F401,F403
from ._image import *  # noqa: E402,F401,F403
from ._camera import *  # noqa: E402,F401,F403
from ._segments import *  # noqa: E402,F401,F403
from ._rectify_auto import *  # noqa: E402,F401,F403
