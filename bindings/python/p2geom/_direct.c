/*
 * _direct.c — the calls of fixed-size arguments as CPython functions
 * (module p2geom._direct), compiled into the cffi module with the helpers
 * of _binding.c.
 *
 * Through cffi, a call such as join(x, y) costs one crossing plus one
 * ffi.from_buffer per array, several times the work of p2_join.  These
 * functions take the ndarrays themselves: when every array argument is an
 * exact float64, aligned, C-contiguous ndarray of the core shape and tol
 * a float, they allocate the output with numpy.empty, call the C function
 * and return the output (or the float / bool of a scalar result).
 * Otherwise, and whenever the C call does not return P2_OK, they return
 * None and the Python wrapper takes its general path, which converts,
 * broadcasts, checks and raises the error that names the argument: the
 * rules live there only.  They keep the GIL: the work is a few dozen
 * flops, and map_points of DIRECT_MAX_POINTS points or more returns None
 * so that long calls go through cffi, which releases the GIL.
 *
 * The module uses the limited C API, as cffi compiles it: the buffer
 * protocol is not part of it before 3.11, so the data, shape and flags of
 * an ndarray are read from numpy's PyArrayObject_fields, a stable part of
 * numpy's ABI, mirrored in np_fields.  p2geom._fast checks the mirror
 * against numpy's own answers at import (probe()) and calls setup() only
 * when they agree; until then every function returns None.
 */
#include <Python.h>
#include <string.h>
#include "p2geom.h"

/* numpy's PyArrayObject_fields (numpy/ndarraytypes.h), the leading part */
typedef struct {
    PyObject_HEAD
    char *data;
    int nd;
    Py_ssize_t *dimensions;
    Py_ssize_t *strides;
    PyObject *base;
    PyObject *descr;
    int flags;
} np_fields;

enum { NP_C_CONTIGUOUS = 0x0001, NP_ALIGNED = 0x0100, NP_WRITEABLE = 0x0400 };
enum { DIRECT_MAX_POINTS = 4096 }; /* map_points' direct calls: fewer points */

/* set by setup(): numpy.ndarray, numpy.dtype(float64), numpy.empty and the
 * argument tuples ((3,),), ((3, 3),), ((2,),) of numpy.empty */
static PyObject *nd_type, *f64, *np_empty, *args_v3, *args_m3, *args_xy;

/* the data of o when o is an exact float64 aligned C-contiguous ndarray of
 * shape (d0,) (d1 < 0) or (d0, d1), d0 < 0 meaning any; else NULL */
static double *data_of(PyObject *o, Py_ssize_t d0, Py_ssize_t d1)
{
    const int need = NP_C_CONTIGUOUS | NP_ALIGNED;
    if (nd_type == NULL || (PyObject *)Py_TYPE(o) != nd_type)
        return NULL;
    np_fields *a = (np_fields *)o;
    if (a->descr != f64 || (a->flags & need) != need || a->nd != (d1 < 0 ? 1 : 2))
        return NULL;
    if ((d0 >= 0 && a->dimensions[0] != d0) || (d1 >= 0 && a->dimensions[1] != d1))
        return NULL;
    return (double *)a->data;
}

/* a new float64 array from numpy.empty(*args) and its data */
static PyObject *new_array(PyObject *args, double **data)
{
    PyObject *r = PyObject_Call(np_empty, args, NULL);
    if (r != NULL)
        *data = (double *)((np_fields *)r)->data;
    return r;
}

/* _binding.c's 4-point solve in the natural form */
int p2py_homography_4pt_one(p2_mat3 *h, const double *src, const double *dst, double tol);

/* the C signatures, named by what they give and take, out first: V a
 * 3-vector, M a 3x3 matrix, Q four points (4, 2), D a double, I an int
 * flag, T a tolerance */
enum sig { V, M, MQQ_T, VVV_T, VMV_T, VMV, MMM_T, MMM, MM_T, MM, VV_T, DM, IV_T, IVV_T, IVVV_T, IMM_T,
           DVV_T, MAP_POINT, MAP_POINTS };

/* per signature: the output ('v', 'm', 'd', 'i'), the array arguments
 * ('v', 'm', 'q'; 0 ends) and whether a tol follows them */
static const struct { char out, in[4], tol; } SIG[] = {
    [V] = {'v', "", 0}, [M] = {'m', "", 0}, [MQQ_T] = {'m', "qq", 1},
    [VVV_T] = {'v', "vv", 1}, [VMV_T] = {'v', "mv", 1}, [VMV] = {'v', "mv", 0},
    [MMM_T] = {'m', "mm", 1}, [MMM] = {'m', "mm", 0}, [MM_T] = {'m', "m", 1},
    [MM] = {'m', "m", 0}, [VV_T] = {'v', "v", 1}, [DM] = {'d', "m", 0},
    [IV_T] = {'i', "v", 1}, [IVV_T] = {'i', "vv", 1}, [IVVV_T] = {'i', "vvv", 1},
    [IMM_T] = {'i', "mm", 1}, [DVV_T] = {'d', "vv", 1},
    [MAP_POINT] = {0, "m", 1}, [MAP_POINTS] = {0, "m", 1}, /* and x: call_map() */
};

struct direct {
    const char *name; /* the C function's */
    enum sig sig;
    union {
        int (*v)(p2_vec3 *);
        int (*m)(p2_mat3 *);
        int (*mqq_t)(p2_mat3 *, const double *, const double *, double);
        int (*vvv_t)(p2_vec3 *, const p2_vec3 *, const p2_vec3 *, double);
        int (*vmv_t)(p2_vec3 *, const p2_mat3 *, const p2_vec3 *, double);
        int (*vmv)(p2_vec3 *, const p2_mat3 *, const p2_vec3 *);
        int (*mmm_t)(p2_mat3 *, const p2_mat3 *, const p2_mat3 *, double);
        int (*mmm)(p2_mat3 *, const p2_mat3 *, const p2_mat3 *);
        int (*mm_t)(p2_mat3 *, const p2_mat3 *, double);
        int (*mm)(p2_mat3 *, const p2_mat3 *);
        int (*vv_t)(p2_vec3 *, const p2_vec3 *, double);
        int (*dm)(double *, const p2_mat3 *);
        int (*iv_t)(int *, const p2_vec3 *, double);
        int (*ivv_t)(int *, const p2_vec3 *, const p2_vec3 *, double);
        int (*ivvv_t)(int *, const p2_vec3 *, const p2_vec3 *, const p2_vec3 *, double);
        int (*imm_t)(int *, const p2_mat3 *, const p2_mat3 *, double);
        int (*dvv_t)(double *, const p2_vec3 *, const p2_vec3 *, double);
    } f;
};

static const struct direct DIRECT[] = {
    {"p2_line_at_infinity", V, {.v = p2_line_at_infinity}},
    {"p2_mat3_identity", M, {.m = p2_mat3_identity}},
    {"p2py_homography_4pt_one", MQQ_T, {.mqq_t = p2py_homography_4pt_one}},
    {"p2_join", VVV_T, {.vvv_t = p2_join}},
    {"p2_meet", VVV_T, {.vvv_t = p2_meet}},
    {"p2_line_parallel_through", VVV_T, {.vvv_t = p2_line_parallel_through}},
    {"p2_line_perpendicular_through", VVV_T, {.vvv_t = p2_line_perpendicular_through}},
    {"p2_map_line", VMV_T, {.vmv_t = p2_map_line}},
    {"p2_mat3_mul_vec", VMV, {.vmv = p2_mat3_mul_vec}},
    {"p2_map_conic", MMM_T, {.mmm_t = p2_map_conic}},
    {"p2_mat3_mul", MMM, {.mmm = p2_mat3_mul}},
    {"p2_map_dual_conic", MMM, {.mmm = p2_map_dual_conic}},
    {"p2_mat3_inverse", MM_T, {.mm_t = p2_mat3_inverse}},
    {"p2_mat3_normalize_h33", MM_T, {.mm_t = p2_mat3_normalize_h33}},
    {"p2_mat3_transpose", MM, {.mm = p2_mat3_transpose}},
    {"p2_mat3_adjugate", MM, {.mm = p2_mat3_adjugate}},
    {"p2_mat3_normalize", MM, {.mm = p2_mat3_normalize}},
    {"p2_point_normalize", VV_T, {.vv_t = p2_point_normalize}},
    {"p2_line_normalize", VV_T, {.vv_t = p2_line_normalize}},
    {"p2_line_direction", VV_T, {.vv_t = p2_line_direction}},
    {"p2_mat3_det", DM, {.dm = p2_mat3_det}},
    {"p2_point_is_ideal", IV_T, {.iv_t = p2_point_is_ideal}},
    {"p2_incident", IVV_T, {.ivv_t = p2_incident}},
    {"p2_collinear", IVVV_T, {.ivvv_t = p2_collinear}},
    {"p2_concurrent", IVVV_T, {.ivvv_t = p2_concurrent}},
    {"p2_mat3_proportional", IMM_T, {.imm_t = p2_mat3_proportional}},
    {"p2_point_line_distance", DVV_T, {.dvv_t = p2_point_line_distance}},
    {"p2_line_angle", DVV_T, {.dvv_t = p2_line_angle}},
    /* H (3, 3) and x (3,) -> H x (p2_map_point), or x (2,) -> (x'/w', y'/w') */
    {"p2_map_point", MAP_POINT, {.v = NULL}},
    /* H (3, 3) and xy (n, 2) -> the (n, 2) images (p2_map_points) */
    {"p2_map_points", MAP_POINTS, {.v = NULL}},
};
enum { N_DIRECT = sizeof DIRECT / sizeof DIRECT[0] };

/* y = H x for n inhomogeneous points (p2_map_points): P2_OK or the status */
static int map_n(double *out, const double *h, Py_ssize_t n, const double *xy, double tol)
{
    size_t ideal = 0;
    return p2_map_points(out, &ideal, NULL, (const p2_mat3 *)h, (size_t)n, xy, tol);
}

static PyObject *call_map(PyObject *h_o, PyObject *x_o, double tol, int many)
{
    double *h = data_of(h_o, 3, 3), *x, *o;
    PyObject *out, *args = NULL;
    if (h == NULL)
        Py_RETURN_NONE;
    if (many) {
        if ((x = data_of(x_o, -1, 2)) == NULL || ((np_fields *)x_o)->dimensions[0] < 1
            || ((np_fields *)x_o)->dimensions[0] >= DIRECT_MAX_POINTS)
            Py_RETURN_NONE;
        Py_ssize_t n = ((np_fields *)x_o)->dimensions[0];
        if ((args = Py_BuildValue("((ni))", n, 2)) == NULL)
            return NULL;
        out = new_array(args, &o);
        Py_DECREF(args);
        if (out == NULL)
            return NULL;
        if (map_n(o, h, n, x, tol) == P2_OK)
            return out;
    } else if ((x = data_of(x_o, 3, -1)) != NULL) {
        if ((out = new_array(args_v3, &o)) == NULL)
            return NULL;
        if (p2_map_point((p2_vec3 *)o, (const p2_mat3 *)h, (const p2_vec3 *)x, tol) == P2_OK)
            return out;
    } else if ((x = data_of(x_o, 2, -1)) != NULL) {
        if ((out = new_array(args_xy, &o)) == NULL)
            return NULL;
        if (map_n(o, h, 1, x, tol) == P2_OK)
            return out;
    } else {
        Py_RETURN_NONE;
    }
    Py_DECREF(out);
    Py_RETURN_NONE;
}

/* the C call of d on its arrays x[] into o (or r, flag): the status */
static int call_c(const struct direct *d, double *o, double *r, int *flag, double *const *x,
                  double tol)
{
#define VEC(i) ((const p2_vec3 *)x[i])
#define MAT(i) ((const p2_mat3 *)x[i])
    switch (d->sig) {
    case V: return d->f.v((p2_vec3 *)o);
    case M: return d->f.m((p2_mat3 *)o);
    case MQQ_T: return d->f.mqq_t((p2_mat3 *)o, x[0], x[1], tol);
    case VVV_T: return d->f.vvv_t((p2_vec3 *)o, VEC(0), VEC(1), tol);
    case VMV_T: return d->f.vmv_t((p2_vec3 *)o, MAT(0), VEC(1), tol);
    case VMV: return d->f.vmv((p2_vec3 *)o, MAT(0), VEC(1));
    case MMM_T: return d->f.mmm_t((p2_mat3 *)o, MAT(0), MAT(1), tol);
    case MMM: return d->f.mmm((p2_mat3 *)o, MAT(0), MAT(1));
    case MM_T: return d->f.mm_t((p2_mat3 *)o, MAT(0), tol);
    case MM: return d->f.mm((p2_mat3 *)o, MAT(0));
    case VV_T: return d->f.vv_t((p2_vec3 *)o, VEC(0), tol);
    case DM: return d->f.dm(r, MAT(0));
    case IV_T: return d->f.iv_t(flag, VEC(0), tol);
    case IVV_T: return d->f.ivv_t(flag, VEC(0), VEC(1), tol);
    case IVVV_T: return d->f.ivvv_t(flag, VEC(0), VEC(1), VEC(2), tol);
    case IMM_T: return d->f.imm_t(flag, MAT(0), MAT(1), tol);
    case DVV_T: return d->f.dvv_t(r, VEC(0), VEC(1), tol);
    default: return P2_EINVAL;
    }
#undef VEC
#undef MAT
}

/* the C function of DIRECT[index] on the arguments, or None (see above) */
static PyObject *call(PyObject *index, PyObject *args)
{
    const struct direct *d = &DIRECT[PyLong_AsLong(index)];
    const char *in = SIG[d->sig].in;
    const Py_ssize_t arrays = (Py_ssize_t)strlen(in) + (d->sig == MAP_POINT || d->sig == MAP_POINTS);
    double tol = 0.0, *x[3] = {NULL, NULL, NULL};
    if (nd_type == NULL || PyTuple_Size(args) != arrays + SIG[d->sig].tol)
        Py_RETURN_NONE;
    if (SIG[d->sig].tol) {
        PyObject *t = PyTuple_GetItem(args, arrays);
        if (!PyFloat_Check(t))
            Py_RETURN_NONE;
        tol = PyFloat_AsDouble(t);
    }
    if (d->sig == MAP_POINT || d->sig == MAP_POINTS)
        return call_map(PyTuple_GetItem(args, 0), PyTuple_GetItem(args, 1), tol,
                        d->sig == MAP_POINTS);
    for (int i = 0; in[i]; i++)
        if ((x[i] = data_of(PyTuple_GetItem(args, i), in[i] == 'q' ? 4 : 3,
                            in[i] == 'q' ? 2 : in[i] == 'm' ? 3 : -1)) == NULL)
            Py_RETURN_NONE;
    const char out_kind = SIG[d->sig].out;
    double *o = NULL, r = 0.0;
    int flag = 0;
    PyObject *out = NULL;
    if ((out_kind == 'v' || out_kind == 'm')
        && (out = new_array(out_kind == 'm' ? args_m3 : args_v3, &o)) == NULL)
        return NULL;
    if (call_c(d, o, &r, &flag, x, tol) != P2_OK) {
        Py_XDECREF(out);
        Py_RETURN_NONE;
    }
    if (out_kind == 'd')
        return PyFloat_FromDouble(r);
    if (out_kind == 'i')
        return PyBool_FromLong(flag);
    return out;
}

static PyMethodDef DEFS[N_DIRECT];

/* setup(ndarray, float64 dtype, empty): enable the functions */
static PyObject *setup(PyObject *self, PyObject *args)
{
    PyObject *t, *d, *e;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOO", &t, &d, &e))
        return NULL;
    PyObject *v3 = Py_BuildValue("((i))", 3), *m3 = Py_BuildValue("((ii))", 3, 3),
             *xy = Py_BuildValue("((i))", 2);
    if (v3 == NULL || m3 == NULL || xy == NULL) {
        Py_XDECREF(v3);
        Py_XDECREF(m3);
        Py_XDECREF(xy);
        return NULL;
    }
    Py_INCREF(t);
    Py_INCREF(d);
    Py_INCREF(e);
    args_v3 = v3, args_m3 = m3, args_xy = xy, f64 = d, np_empty = e;
    nd_type = t; /* last: data_of() accepts nothing before it is set */
    Py_RETURN_NONE;
}

/* probe(a): (data address, ndim, shape[0], flags) of an ndarray as the
 * mirror reads them, for p2geom._fast to compare with numpy's */
static PyObject *probe(PyObject *self, PyObject *a)
{
    (void)self;
    np_fields *f = (np_fields *)a;
    return Py_BuildValue("(nini)", (Py_ssize_t)(size_t)f->data, f->nd,
                         f->nd > 0 ? f->dimensions[0] : (Py_ssize_t)0, f->flags);
}

static PyMethodDef MODULE_DEFS[] = {
    {"setup", setup, METH_VARARGS, "setup(ndarray, float64 dtype, empty): enable the calls"},
    {"probe", probe, METH_O, "probe(a): what the mirror of numpy's array struct reads"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef MODULE = {
    PyModuleDef_HEAD_INIT, "p2geom._direct",
    "The calls of fixed-size arguments as CPython functions (_direct.c).", -1, MODULE_DEFS,
    NULL, NULL, NULL, NULL,
};

/* the module with one function per entry of DIRECT, or NULL */
static PyObject *make_module(void)
{
    PyObject *m = PyModule_Create(&MODULE);
    for (int i = 0; m != NULL && i < N_DIRECT; i++) {
        DEFS[i].ml_name = DIRECT[i].name;
        DEFS[i].ml_meth = call;
        DEFS[i].ml_flags = METH_VARARGS;
        DEFS[i].ml_doc = NULL;
        PyObject *index = PyLong_FromLong(i);
        PyObject *f = index ? PyCFunction_NewEx(&DEFS[i], index, NULL) : NULL;
        Py_XDECREF(index);
        if (f == NULL || PyModule_AddObject(m, DIRECT[i].name, f) < 0) {
            Py_XDECREF(f);
            Py_CLEAR(m);
        }
    }
    return m;
}

/* the module p2geom._direct, put in sys.modules; called through cffi,
 * which has released the GIL: 0, or -1 on failure */
int p2py_direct_install(void)
{
    PyGILState_STATE g = PyGILState_Ensure();
    PyObject *m = make_module();
    int rc = m ? PyDict_SetItemString(PyImport_GetModuleDict(), "p2geom._direct", m) : -1;
    Py_XDECREF(m);
    if (rc < 0)
        PyErr_Clear();
    PyGILState_Release(g);
    return rc;
}
