/* status.c — status codes in words, and the library's version. */
#include "internal.h"

P2_API const char *p2_strerror(int code)
{
    switch (code) {
    case P2_OK:          return "success";
    case P2_EINVAL:      return "invalid argument (NULL pointer, size or option)";
    case P2_ENONFINITE:  return "input contains NaN or infinity";
    case P2_EDEGENERATE: return "degenerate configuration";
    case P2_EIDEAL:      return "point at infinity where a finite point is needed";
    case P2_ENOCONV:     return "iteration did not converge";
    case P2_ENOMEM:      return "out of memory";
    case P2_ERANGE:      return "the answer is beyond what the input's doubles hold";
    default:             return "unknown status code";
    }
}

P2_API const char *p2_version(void)
{
    return P2_VERSION_STRING;
}
