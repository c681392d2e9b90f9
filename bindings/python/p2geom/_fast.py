"""The helpers of 1.1's wrapper machinery, now in :mod:`p2geom._core`
(the same names and behaviour); this module re-exports them for the
modules that still import them from here.  Private."""
from ._core import (F64, broadcast, check_tol, core, error, index_of, integer,  # noqa: F401
                    lib_has, mat3_stack, natural, out_array, real_array, stack_operand)


def direct(cname):
    """1.1's direct call of cname: gone (one call path, _table.py); always
    None, so that a caller takes its general path."""
    return lambda *args: None
