/* rigid._native: the per-call hot paths of `Pose3D` as C functions.
 *
 * Through cffi, `a @ b` is a Python method, a cffi call (the GIL released and
 * taken again, two struct arguments converted, a new cdata) and a new object.
 * Here `Pose3D.__add__` / `__matmul__` (a pose, or a (3,) or (N, 3) float64
 * array), `Pose3D.__neg__`, `se3.log` and `se3.exp` are C functions with the
 * Python ones they replace as their fallback: any other operand, and any
 * status other than OK, goes to the Python function, which does the general
 * conversion or raises the status's error. Both call the same C function of
 * rigid, so they give the same bits (python/tests/test_native.py).
 *
 * Nothing of rigid is linked here. The records stay cffi cdata in
 * `Pose3D._c`; they are read and made by cffi's own C API (the
 * `_cffi_backend._C_API` capsule: the table of functions that every compiled
 * cffi module calls, entries 17 `_cffi_to_c` and 18 `_cffi_from_c_struct`),
 * and rigid's functions are called at the addresses of the symbols of the
 * cffi module `rigid._ffi`, which `setup` receives from `_core.py`.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>

#include <stdint.h>
#include <string.h>

#include "rigid.h"

typedef int (*cffi_to_c)(char *dst, PyObject *ctype, PyObject *src);
typedef PyObject *(*cffi_from_c_struct)(char *src, PyObject *ctype);
typedef rigid_status (*pose_pose_fn)(const rigid_pose3d *, const rigid_pose3d *, rigid_pose3d *);
typedef rigid_status (*pose_fn)(const rigid_pose3d *, rigid_pose3d *);
typedef rigid_status (*point_fn)(const rigid_pose3d *, const rigid_point3d *, rigid_point3d *, double *, double *,
                                 double *, int32_t);
typedef rigid_status (*points_fn)(const rigid_pose3d *, size_t, const rigid_points *, const rigid_points_mut *,
                                  double *, double *);
typedef rigid_status (*log_fn)(const rigid_pose3d *, double *);
typedef rigid_status (*exp_fn)(const double *, rigid_pose3d *);

/* What `setup` was given; the module is set up once, by `rigid._core`. */
static struct {
  cffi_to_c to_c;
  cffi_from_c_struct from_struct;
  PyObject *ctype;       /* ffi.typeof("rigid_pose3d") */
  PyTypeObject *pose;    /* rigid.Pose3D */
  PyTypeObject *ndarray; /* numpy.ndarray */
  PyObject *empty;       /* numpy.empty */
  PyObject *three, *six;
  Py_ssize_t offset; /* of Pose3D's `_c` slot */
  pose_pose_fn compose;
  pose_fn inverse;
  point_fn compose_point;
  points_fn compose_points;
  log_fn log;
  exp_fn exp;
} S;

/* The Python functions the C ones replace, in the order of DEFS. */
enum { ADD, MATMUL, NEG, LOG, EXP, COUNT };
static PyObject *python[COUNT];

/* The record of an exact Pose3D; -1 (and no error set) when it has none. */
static int record(PyObject *pose, rigid_pose3d *out) {
  PyObject *c = *(PyObject **)((char *)pose + S.offset);
  if (c != NULL && S.to_c((char *)out, S.ctype, c) == 0) return 0;
  PyErr_Clear();
  return -1;
}

/* A new Pose3D over a copy of `rec`. */
static PyObject *wrap(rigid_pose3d *rec) {
  PyObject *c = S.from_struct((char *)rec, S.ctype);
  if (c == NULL) return NULL;
  PyObject *r = S.pose->tp_alloc(S.pose, 0);
  if (r == NULL) {
    Py_DECREF(c);
    return NULL;
  }
  *(PyObject **)((char *)r + S.offset) = c;
  return r;
}

/* The view of an exact ndarray of C-contiguous float64; -1 (and no error
   set) for anything else. */
static int float64_view(PyObject *a, Py_buffer *v) {
  if (!Py_IS_TYPE(a, S.ndarray)) return -1;
  if (PyObject_GetBuffer(a, v, PyBUF_FORMAT | PyBUF_C_CONTIGUOUS) < 0) {
    PyErr_Clear();
    return -1;
  }
  if (v->itemsize == 8 && v->format != NULL && strcmp(v->format, "d") == 0) return 0;
  PyBuffer_Release(v);
  return -1;
}

/* The n doubles of a (n,) float64 C-contiguous ndarray, into `out`; -1 (and
   no error set) for anything else. */
static int doubles_in(PyObject *a, double *out, Py_ssize_t n) {
  Py_buffer v;
  if (float64_view(a, &v) < 0) return -1;
  int ok = v.ndim == 1 && v.shape[0] == n;
  if (ok) memcpy(out, v.buf, (size_t)n * sizeof(double));
  PyBuffer_Release(&v);
  return ok ? 0 : -1;
}

/* A new float64 array of `shape` (an int or a tuple), and its writable view. */
static PyObject *new_array(PyObject *shape, Py_buffer *w) {
  PyObject *a = PyObject_Vectorcall(S.empty, &shape, 1, NULL);
  if (a != NULL && PyObject_GetBuffer(a, w, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) < 0) Py_CLEAR(a);
  return a;
}

/* A new (n,) float64 array holding `values`. */
static PyObject *doubles_out(const double *values, PyObject *n) {
  Py_buffer w;
  PyObject *a = new_array(n, &w);
  if (a == NULL) return NULL;
  memcpy(w.buf, values, (size_t)w.len);
  PyBuffer_Release(&w);
  return a;
}

/* p ⊕ each row of the (n, 3) view `v` into a new (n, 3) array, as the
   Python path's `_rows`; NULL and no error set when the call fails. */
static PyObject *compose_rows(const rigid_pose3d *p, const Py_buffer *v) {
  const Py_ssize_t n = v->shape[0];
  PyObject *shape = Py_BuildValue("(nn)", n, (Py_ssize_t)3);
  if (shape == NULL) return NULL;
  Py_buffer w;
  PyObject *out = new_array(shape, &w);
  Py_DECREF(shape);
  if (out == NULL) return NULL;
  const double *in = (const double *)v->buf;
  double *o = (double *)w.buf;
  const rigid_points src = {in, in + 1, in + 2, 3};
  const rigid_points_mut dst = {o, o + 1, o + 2, 3};
  rigid_status s;
  if (n < 4096) {
    s = S.compose_points(p, (size_t)n, &src, &dst, NULL, NULL);
  } else { /* as a cffi call, without the GIL: both buffers are held */
    Py_BEGIN_ALLOW_THREADS s = S.compose_points(p, (size_t)n, &src, &dst, NULL, NULL);
    Py_END_ALLOW_THREADS
  }
  PyBuffer_Release(&w);
  if (s == RIGID_STATUS_OK) return out;
  Py_DECREF(out);
  return NULL;
}

/* p ⊕ an ndarray `other` of float64: a (3,) point or (n, 3) rows; NULL and
   no error set for another array or a failed call. */
static PyObject *compose_array(const rigid_pose3d *p, PyObject *other) {
  Py_buffer v;
  if (float64_view(other, &v) < 0) return NULL;
  PyObject *r = NULL;
  if (v.ndim == 1 && v.shape[0] == 3) {
    const double *x = (const double *)v.buf;
    const rigid_point3d in = {x[0], x[1], x[2]};
    rigid_point3d g;
    if (S.compose_point(p, &in, &g, NULL, NULL, NULL, 0) == RIGID_STATUS_OK) {
      const double xyz[3] = {g.x, g.y, g.z};
      r = doubles_out(xyz, S.three);
    }
  } else if (v.ndim == 2 && v.shape[0] > 0 && v.shape[1] == 3) {
    r = compose_rows(p, &v);
  }
  PyBuffer_Release(&v);
  return r;
}

static PyObject *fallback(PyObject *f, PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
  PyObject *stack[2] = {self, nargs > 0 ? args[0] : NULL};
  if (nargs > 1) {
    PyErr_SetString(PyExc_TypeError, "expected at most one argument");
    return NULL;
  }
  return PyObject_Vectorcall(f, stack, (size_t)(1 + nargs), NULL);
}

static PyObject *compose(int k, PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
  if (nargs == 1 && Py_IS_TYPE(self, S.pose)) {
    PyObject *other = args[0];
    rigid_pose3d a, b, out;
    if (Py_IS_TYPE(other, S.pose)) {
      if (record(self, &a) == 0 && record(other, &b) == 0 && S.compose(&a, &b, &out) == RIGID_STATUS_OK)
        return wrap(&out);
    } else if (Py_IS_TYPE(other, S.ndarray) && record(self, &a) == 0) {
      PyObject *r = compose_array(&a, other);
      if (r != NULL || PyErr_Occurred()) return r;
    }
  }
  return fallback(python[k], self, args, nargs);
}

static PyObject *pose_add(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
  return compose(ADD, self, args, nargs);
}

static PyObject *pose_matmul(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
  return compose(MATMUL, self, args, nargs);
}

static PyObject *pose_neg(PyObject *self, PyObject *unused) {
  (void)unused;
  rigid_pose3d a, out;
  if (Py_IS_TYPE(self, S.pose) && record(self, &a) == 0 && S.inverse(&a, &out) == RIGID_STATUS_OK)
    return wrap(&out);
  return fallback(python[NEG], self, NULL, 0);
}

static PyObject *se3_log(PyObject *module, PyObject *pose) {
  (void)module;
  rigid_pose3d a;
  double xi[6];
  if (Py_IS_TYPE(pose, S.pose) && record(pose, &a) == 0 && S.log(&a, xi) == RIGID_STATUS_OK)
    return doubles_out(xi, S.six);
  return PyObject_CallOneArg(python[LOG], pose);
}

static PyObject *se3_exp(PyObject *module, PyObject *xi) {
  (void)module;
  double v[6];
  rigid_pose3d out;
  if (doubles_in(xi, v, 6) == 0 && S.exp(v, &out) == RIGID_STATUS_OK) return wrap(&out);
  return PyObject_CallOneArg(python[EXP], xi);
}

/* The definitions (named as `accelerate` takes them); their docs are the
   Python functions' (`accelerate`'s `doc`, kept in `docs`). */
static const char *const NAMES[COUNT] = {"Pose3D.__add__", "Pose3D.__matmul__", "Pose3D.__neg__", "se3.log",
                                         "se3.exp"};
static PyMethodDef DEFS[COUNT] = {
    {"__add__", (PyCFunction)(void (*)(void))pose_add, METH_FASTCALL, NULL},
    {"__matmul__", (PyCFunction)(void (*)(void))pose_matmul, METH_FASTCALL, NULL},
    {"__neg__", pose_neg, METH_NOARGS, NULL},
    {"log", se3_log, METH_O, NULL},
    {"exp", se3_exp, METH_O, NULL},
};
static PyObject *docs[COUNT];

static void *address(PyObject *n) { return (void *)(uintptr_t)PyLong_AsUnsignedLongLong(n); }

static PyObject *setup(PyObject *module, PyObject *args) {
  (void)module;
  PyObject *ctype, *pose, *ndarray, *empty, *compose, *inverse, *compose_point, *compose_points, *log, *exp;
  if (S.pose != NULL) {
    PyErr_SetString(PyExc_RuntimeError, "rigid._native is set up once");
    return NULL;
  }
  if (!PyArg_ParseTuple(args, "OO!O!OO!O!O!O!O!O!:setup", &ctype, &PyType_Type, &pose, &PyType_Type, &ndarray,
                        &empty, &PyLong_Type, &compose, &PyLong_Type, &inverse, &PyLong_Type, &compose_point,
                        &PyLong_Type, &compose_points, &PyLong_Type, &log, &PyLong_Type, &exp))
    return NULL;
  PyObject *backend = PyImport_ImportModule("_cffi_backend");
  if (backend == NULL) return NULL;
  PyObject *capsule = PyObject_GetAttrString(backend, "_C_API");
  Py_DECREF(backend);
  if (capsule == NULL) return NULL;
  void **exports = (void **)PyCapsule_GetPointer(capsule, "cffi");
  Py_DECREF(capsule);
  if (exports == NULL) return NULL;
  /* The `_c` slot: a member descriptor of an object reference. */
  PyObject *slot = PyObject_GetAttrString(pose, "_c");
  if (slot == NULL) return NULL;
  int is_member = Py_IS_TYPE(slot, &PyMemberDescr_Type) &&
                  ((PyMemberDescrObject *)slot)->d_member->type == T_OBJECT_EX;
  Py_ssize_t offset = is_member ? ((PyMemberDescrObject *)slot)->d_member->offset : 0;
  Py_DECREF(slot);
  if (!is_member) {
    PyErr_SetString(PyExc_TypeError, "setup: Pose3D._c is not a __slots__ member");
    return NULL;
  }
  S.to_c = (cffi_to_c)exports[17];
  S.from_struct = (cffi_from_c_struct)exports[18];
  S.offset = offset;
  S.compose = (pose_pose_fn)address(compose);
  S.inverse = (pose_fn)address(inverse);
  S.compose_point = (point_fn)address(compose_point);
  S.compose_points = (points_fn)address(compose_points);
  S.log = (log_fn)address(log);
  S.exp = (exp_fn)address(exp);
  if (PyErr_Occurred()) return NULL;
  S.three = PyLong_FromLong(3);
  S.six = PyLong_FromLong(6);
  if (S.three == NULL || S.six == NULL) return NULL;
  Py_INCREF(ctype);
  S.ctype = ctype;
  Py_INCREF(ndarray);
  S.ndarray = (PyTypeObject *)ndarray;
  Py_INCREF(empty);
  S.empty = empty;
  Py_INCREF(pose);
  S.pose = (PyTypeObject *)pose;
  Py_RETURN_NONE;
}

/* accelerate(name, fallback, doc): the C function `name` (NAMES) over the
   Python `fallback`, with `doc` (its text signature and docstring): a method
   descriptor of Pose3D, or a function of `rigid.se3` (pickled by that name). */
static PyObject *accelerate(PyObject *module, PyObject *args) {
  const char *name;
  PyObject *f, *doc;
  if (!PyArg_ParseTuple(args, "sOU:accelerate", &name, &f, &doc)) return NULL;
  if (S.pose == NULL) {
    PyErr_SetString(PyExc_RuntimeError, "rigid._native is not set up");
    return NULL;
  }
  for (int k = 0; k < COUNT; k++) {
    if (strcmp(name, NAMES[k]) != 0) continue;
    if (python[k] != NULL) {
      PyErr_Format(PyExc_RuntimeError, "accelerate: %s is set up once", name);
      return NULL;
    }
    const char *text = PyUnicode_AsUTF8(doc);
    if (text == NULL) return NULL;
    PyObject *out;
    DEFS[k].ml_doc = text;
    if (k <= NEG) {
      out = PyDescr_NewMethod(S.pose, &DEFS[k]);
    } else {
      PyObject *owner = PyUnicode_FromString("rigid.se3");
      out = owner == NULL ? NULL : PyCFunction_NewEx(&DEFS[k], module, owner);
      Py_XDECREF(owner);
    }
    if (out == NULL) {
      DEFS[k].ml_doc = NULL;
      return NULL;
    }
    Py_INCREF(f);
    python[k] = f;
    Py_INCREF(doc);
    docs[k] = doc;
    return out;
  }
  PyErr_Format(PyExc_ValueError, "accelerate: no C function %s", name);
  return NULL;
}

static PyMethodDef METHODS[] = {
    {"setup", setup, METH_VARARGS, "setup(ctype, Pose3D, ndarray, empty, *addresses): what the C functions use."},
    {"accelerate", accelerate, METH_VARARGS, "accelerate(name, fallback, doc): the C function over `fallback`."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef MODULE = {
    PyModuleDef_HEAD_INIT, "rigid._native", "The per-call hot paths of Pose3D and se3 in C (_native.c).", -1,
    METHODS, NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__native(void) { return PyModule_Create(&MODULE); }
