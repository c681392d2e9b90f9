static const double P2_TOL_DEFAULT;
static const double P2_TOL_CLASSIFY;
static const double P2_TOL_SINGULAR;
int p2py_homography_4pt_natural(p2_mat3 *h, int *status, size_t k, const double *src, const double *dst, double tol);
int p2py_homography_4pt_one(p2_mat3 *h, const double *src, const double *dst, double tol);
int p2py_natural(p2_mat3 *h, size_t n, const double *src, double tol);
long p2py_map_points(double *out, unsigned char *ideal, size_t k, const p2_mat3 *h, size_t sh, size_t n, const double *xy, double tol);
int p2py_gate(volatile int *entered, volatile int *open, double timeout_s);
