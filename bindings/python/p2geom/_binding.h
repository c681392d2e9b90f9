static const double P2_TOL_DEFAULT;
static const double P2_TOL_CLASSIFY;
static const double P2_TOL_SINGULAR;
long p2py_map_points(double *out, unsigned char *ideal, size_t k, const p2_mat3 *h, size_t sh, size_t n, const double *xy, double tol);
int p2py_gate(volatile int *entered, volatile int *open, double timeout_s);
