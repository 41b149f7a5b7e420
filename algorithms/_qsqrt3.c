/* The arithmetic of Q(sqrt3), compiled: the same interface as algorithms/_qsqrt3_py.py
 * (read its docstring first) and the same triples, computed by the same formulas.
 *
 * A value (p + q*sqrt3) / d is held in three machine integers while all of them fit in
 * int64 (INT64_MIN excluded, so negation never overflows), and otherwise as a tuple of
 * three Python ints. An operation on two small values is done in int64 with every step
 * checked for overflow; when one overflows, or an operand is already large, the same
 * formula is evaluated on Python ints. A result is small exactly when it fits, so the
 * representation depends only on the value's triple, never on how it was computed.
 * Operands other than a value of the registered class or an exact int are handed to the
 * registered Python handlers, as the pure-Python kernel does. */

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>

typedef struct {
    PyObject_HEAD
    PyObject *big; /* NULL: p, q, d hold the triple; else the tuple (p, q, d) of Python ints */
    int64_t p, q, d;
} QObject;

enum { S_ADD, S_SUB, S_RSUB, S_MUL, S_TRUEDIV, S_RTRUEDIV, S_DIFF, S_EQ, S_HASH, NSLOW };
static const char *slow_names[NSLOW] = {"add", "sub", "rsub", "mul", "truediv", "rtruediv", "diff", "eq", "hash"};

static PyTypeObject BaseType;
static PyTypeObject *Cls = NULL;
static PyObject *Slow[NSLOW];
static PyObject *Bound, *One, *Three, *Zero, *MathGcd;
static uint64_t HashModulus;

#define IS_Q(o) (Py_TYPE(o) == Cls || PyObject_TypeCheck((o), &BaseType))
#define Q(o) ((QObject *)(o))

/* -- making values ------------------------------------------------------------------ */
/* A new, zeroed value of the registered class. */
static QObject *alloc_value(void)
{
    if (Cls == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "algorithms._qsqrt3: no class registered");
        return NULL;
    }
    return (QObject *)Cls->tp_alloc(Cls, 0);
}

static PyObject *new_small(int64_t p, int64_t q, int64_t d)
{
    QObject *r = alloc_value();
    if (r == NULL)
        return NULL;
    r->big = NULL;
    r->p = p;
    r->q = q;
    r->d = d;
    return (PyObject *)r;
}

static int as_small(PyObject *v, int64_t *out)
{
    int overflow = 0;
    long long x = PyLong_AsLongLongAndOverflow(v, &overflow);
    if (x == -1 && PyErr_Occurred())
        return -1;
    if (overflow || x == INT64_MIN)
        return 0;
    *out = (int64_t)x;
    return 1;
}

/* The value of the Python ints p, q, d (borrowed), kept as they are. */
static PyObject *new_raw(PyObject *p, PyObject *q, PyObject *d)
{
    int64_t a = 0, b = 0, c = 1;
    int fa, fb, fc;
    QObject *r;
    if ((fa = as_small(p, &a)) < 0 || (fb = as_small(q, &b)) < 0 || (fc = as_small(d, &c)) < 0)
        return NULL;
    if (fa && fb && fc)
        return new_small(a, b, c);
    if ((r = alloc_value()) == NULL)
        return NULL;
    r->big = PyTuple_Pack(3, p, q, d);
    r->p = r->q = 0;
    r->d = 1;
    if (r->big == NULL) {
        Py_DECREF(r);
        return NULL;
    }
    return (PyObject *)r;
}

/* The value of the Python ints p, q, d (borrowed), reduced by their gcd when d > 2^96. */
static PyObject *make_value(PyObject *p, PyObject *q, PyObject *d)
{
    PyObject *g, *p2 = NULL, *q2 = NULL, *d2 = NULL, *r = NULL;
    int large = PyObject_RichCompareBool(d, Bound, Py_GT), reducible;
    if (large < 0)
        return NULL;
    if (!large)
        return new_raw(p, q, d);
    g = PyObject_CallFunctionObjArgs(MathGcd, p, q, d, NULL);
    if (g == NULL)
        return NULL;
    reducible = PyObject_RichCompareBool(g, One, Py_GT);
    if (reducible < 0)
        goto done;
    if (!reducible) {
        r = new_raw(p, q, d);
        goto done;
    }
    if ((p2 = PyNumber_FloorDivide(p, g)) && (q2 = PyNumber_FloorDivide(q, g)) && (d2 = PyNumber_FloorDivide(d, g)))
        r = new_raw(p2, q2, d2);
done:
    Py_DECREF(g);
    Py_XDECREF(p2);
    Py_XDECREF(q2);
    Py_XDECREF(d2);
    return r;
}

/* -- the general path, on Python ints -------------------------------------------------
 * A scope holds the temporaries of one formula and releases them all at the end. */
typedef struct {
    PyObject *t[40];
    int n;
} Scope;

static PyObject *keep(Scope *s, PyObject *o)
{
    if (o != NULL)
        s->t[s->n++] = o;
    return o;
}

static void drop(Scope *s)
{
    while (s->n)
        Py_DECREF(s->t[--s->n]);
}

#define ADD(a, b) keep(&s, PyNumber_Add((a), (b)))
#define SUB(a, b) keep(&s, PyNumber_Subtract((a), (b)))
#define MUL(a, b) keep(&s, PyNumber_Multiply((a), (b)))
#define NEG(a) keep(&s, PyNumber_Negative(a))
#define TRY(x) \
    if ((x) == NULL) \
        goto fail

/* The triple of a value as Python ints, kept in the scope. */
static int parts(Scope *s, PyObject *o, PyObject **p, PyObject **q, PyObject **d)
{
    QObject *x = Q(o);
    if (x->big) {
        *p = PyTuple_GET_ITEM(x->big, 0);
        *q = PyTuple_GET_ITEM(x->big, 1);
        *d = PyTuple_GET_ITEM(x->big, 2);
        return 0;
    }
    if (!(*p = keep(s, PyLong_FromLongLong(x->p))) || !(*q = keep(s, PyLong_FromLongLong(x->q))) ||
        !(*d = keep(s, PyLong_FromLongLong(x->d))))
        return -1;
    return 0;
}

static int eq_ints(PyObject *a, PyObject *b) { return PyObject_RichCompareBool(a, b, Py_EQ); }

/* Sign of a Python int, -2 on error. */
static int int_sign(PyObject *v)
{
    int gt = PyObject_RichCompareBool(v, Zero, Py_GT), lt;
    if (gt)
        return gt < 0 ? -2 : 1;
    lt = PyObject_RichCompareBool(v, Zero, Py_LT);
    return lt < 0 ? -2 : -lt;
}

/* Sign of p + q*sqrt3 for Python ints, -2 on error. */
static int sign_ints(PyObject *p, PyObject *q)
{
    Scope s = {.n = 0};
    int sp, sq, r = -2;
    PyObject *pp, *qq;
    if ((sq = int_sign(q)) < -1 || (sp = int_sign(p)) < -1)
        return -2;
    if (!sq)
        return sp;
    if (!sp || sp == sq)
        return sq;
    TRY(pp = MUL(p, p));
    TRY(qq = MUL(q, q));
    TRY(qq = MUL(qq, Three));
    r = PyObject_RichCompareBool(pp, qq, Py_GT);
    r = r < 0 ? -2 : r ? sp : sq;
fail:
    drop(&s);
    return r;
}

/* x + sign*y, x - y, x * y, x / y for values (general path). */
static PyObject *big_add(PyObject *x, PyObject *y, int sign)
{
    Scope s = {.n = 0};
    PyObject *p1, *q1, *d1, *p2, *q2, *d2, *a, *b, *c, *e, *d, *r = NULL;
    int same;
    if (parts(&s, x, &p1, &q1, &d1) || parts(&s, y, &p2, &q2, &d2))
        goto fail;
    if ((same = eq_ints(d1, d2)) < 0)
        goto fail;
    if (same) {
        TRY(a = sign > 0 ? ADD(p1, p2) : SUB(p1, p2));
        TRY(b = sign > 0 ? ADD(q1, q2) : SUB(q1, q2));
        r = new_raw(a, b, d1);
        goto fail;
    }
    TRY(a = MUL(p1, d2));
    TRY(b = MUL(p2, d1));
    TRY(c = MUL(q1, d2));
    TRY(e = MUL(q2, d1));
    TRY(d = MUL(d1, d2));
    TRY(a = sign > 0 ? ADD(a, b) : SUB(a, b));
    TRY(c = sign > 0 ? ADD(c, e) : SUB(c, e));
    r = make_value(a, c, d);
fail:
    drop(&s);
    return r;
}

/* x + sign*n for an int n; with rsub, n - x. */
static PyObject *big_add_int(PyObject *x, PyObject *n, int sign, int rsub)
{
    Scope s = {.n = 0};
    PyObject *p, *q, *d, *nd, *a, *b = NULL, *r = NULL;
    if (parts(&s, x, &p, &q, &d))
        goto fail;
    TRY(nd = MUL(n, d));
    if (rsub) {
        TRY(a = SUB(nd, p));
        TRY(b = NEG(q));
    } else {
        TRY(a = sign > 0 ? ADD(p, nd) : SUB(p, nd));
        b = q;
    }
    r = make_value(a, b, d);
fail:
    drop(&s);
    return r;
}

static PyObject *big_mul(PyObject *x, PyObject *y)
{
    Scope s = {.n = 0};
    PyObject *p1, *q1, *d1, *p2, *q2, *d2, *a, *b, *c, *e, *d, *r = NULL;
    if (parts(&s, x, &p1, &q1, &d1) || parts(&s, y, &p2, &q2, &d2))
        goto fail;
    TRY(a = MUL(p1, p2));
    TRY(b = MUL(q1, q2));
    TRY(b = MUL(b, Three));
    TRY(a = ADD(a, b));
    TRY(c = MUL(p1, q2));
    TRY(e = MUL(q1, p2));
    TRY(c = ADD(c, e));
    TRY(d = MUL(d1, d2));
    r = make_value(a, c, d);
fail:
    drop(&s);
    return r;
}

static PyObject *big_mul_int(PyObject *x, PyObject *n)
{
    Scope s = {.n = 0};
    PyObject *p, *q, *d, *a, *b, *r = NULL;
    if (parts(&s, x, &p, &q, &d))
        goto fail;
    TRY(a = MUL(p, n));
    TRY(b = MUL(q, n));
    r = make_value(a, b, d);
fail:
    drop(&s);
    return r;
}

static PyObject *zero_division(void)
{
    PyErr_SetString(PyExc_ZeroDivisionError, "division of a QSqrt3 by zero");
    return NULL;
}

static PyObject *big_div(PyObject *x, PyObject *y)
{
    Scope s = {.n = 0};
    PyObject *p1, *q1, *d1, *p2, *q2, *d2, *n, *a, *b, *c, *d, *r = NULL;
    int nz, neg;
    if (parts(&s, x, &p1, &q1, &d1) || parts(&s, y, &p2, &q2, &d2))
        goto fail;
    if ((nz = PyObject_IsTrue(p2)) < 0 || (!nz && (nz = PyObject_IsTrue(q2)) < 0))
        goto fail;
    if (!nz) {
        zero_division();
        goto fail;
    }
    TRY(a = MUL(p2, p2));
    TRY(b = MUL(q2, q2));
    TRY(b = MUL(b, Three));
    TRY(n = SUB(a, b));
    TRY(a = MUL(p1, p2));
    TRY(b = MUL(q1, q2));
    TRY(b = MUL(b, Three));
    TRY(a = SUB(a, b));
    TRY(a = MUL(a, d2));
    TRY(b = MUL(q1, p2));
    TRY(c = MUL(p1, q2));
    TRY(b = SUB(b, c));
    TRY(b = MUL(b, d2));
    TRY(d = MUL(d1, n));
    if ((neg = PyObject_RichCompareBool(d, Zero, Py_LT)) < 0)
        goto fail;
    if (neg) {
        TRY(a = NEG(a));
        TRY(b = NEG(b));
        TRY(d = NEG(d));
    }
    r = make_value(a, b, d);
fail:
    drop(&s);
    return r;
}

static PyObject *big_div_int(PyObject *x, PyObject *n)
{
    Scope s = {.n = 0};
    PyObject *p, *q, *d, *a, *b, *c, *r = NULL;
    int pos, nz;
    if (parts(&s, x, &p, &q, &d))
        goto fail;
    if ((pos = PyObject_RichCompareBool(n, Zero, Py_GT)) < 0 || (nz = PyObject_IsTrue(n)) < 0)
        goto fail;
    if (pos) {
        TRY(c = MUL(d, n));
        r = make_value(p, q, c);
    } else if (!nz) {
        zero_division();
    } else {
        TRY(a = NEG(p));
        TRY(b = NEG(q));
        TRY(c = MUL(d, n));
        TRY(c = NEG(c));
        r = make_value(a, b, c);
    }
fail:
    drop(&s);
    return r;
}

/* Sign of x - y (y a value, or an int when is_int), -2 on error. */
static int big_cmp(PyObject *x, PyObject *y, int is_int)
{
    Scope s = {.n = 0};
    PyObject *p1, *q1, *d1, *p2, *q2, *d2, *a, *b, *c;
    int same, r = -2;
    if (parts(&s, x, &p1, &q1, &d1))
        goto fail;
    if (is_int) {
        TRY(b = MUL(y, d1));
        TRY(a = SUB(p1, b));
        r = sign_ints(a, q1);
        goto fail;
    }
    if (parts(&s, y, &p2, &q2, &d2) || (same = eq_ints(d1, d2)) < 0)
        goto fail;
    if (same) {
        TRY(a = SUB(p1, p2));
        TRY(c = SUB(q1, q2));
    } else {
        TRY(a = MUL(p1, d2));
        TRY(b = MUL(p2, d1));
        TRY(a = SUB(a, b));
        TRY(c = MUL(q1, d2));
        TRY(b = MUL(q2, d1));
        TRY(c = SUB(c, b));
    }
    r = sign_ints(a, c);
fail:
    drop(&s);
    return r;
}

/* x == y (y a value, or an int when is_int), -1 on error. */
static int big_eq(PyObject *x, PyObject *y, int is_int)
{
    Scope s = {.n = 0};
    PyObject *p1, *q1, *d1, *p2, *q2, *d2, *a, *b;
    int r = -1, same;
    if (parts(&s, x, &p1, &q1, &d1))
        goto fail;
    if (is_int) {
        if ((r = PyObject_IsTrue(q1)) < 0)
            goto fail;
        if (r) {
            r = 0;
            goto fail;
        }
        TRY(b = MUL(y, d1));
        r = eq_ints(p1, b);
        goto fail;
    }
    if (parts(&s, y, &p2, &q2, &d2) || (same = eq_ints(d1, d2)) < 0)
        goto fail;
    if (same) {
        r = eq_ints(p1, p2);
        if (r > 0)
            r = eq_ints(q1, q2);
        goto fail;
    }
    TRY(a = MUL(p1, d2));
    TRY(b = MUL(p2, d1));
    r = eq_ints(a, b);
    if (r > 0) {
        TRY(a = MUL(q1, d2));
        TRY(b = MUL(q2, d1));
        r = eq_ints(a, b);
    }
fail:
    drop(&s);
    return r;
}

/* -- the fast path, in int64 ----------------------------------------------------------- */
#define OV_ADD(r, a, b) __builtin_add_overflow((a), (b), &(r))
#define OV_SUB(r, a, b) __builtin_sub_overflow((a), (b), &(r))
#define OV_MUL(r, a, b) __builtin_mul_overflow((a), (b), &(r))
#define BAD(x) ((x) == INT64_MIN)

static int small_sign(int64_t p, int64_t q)
{
    int sp, sq;
    unsigned __int128 pp, qq;
    if (!q)
        return (p > 0) - (p < 0);
    sq = q > 0 ? 1 : -1;
    if (!p)
        return sq;
    sp = p > 0 ? 1 : -1;
    if (sp == sq)
        return sp;
    pp = (unsigned __int128)(p > 0 ? p : -p);
    qq = (unsigned __int128)(q > 0 ? q : -q);
    return pp * pp > 3 * qq * qq ? sp : sq;
}

/* Sign of p + q*sqrt3 for __int128 p, q; 2 when they are too large to decide here. */
static int wide_sign(__int128 p, __int128 q)
{
    const __int128 lim = (__int128)INT64_MAX;
    if (!q)
        return (p > 0) - (p < 0);
    if (p > lim || p < -lim || q > lim || q < -lim)
        return 2;
    return small_sign((int64_t)p, (int64_t)q);
}

static PyObject *q_add_sign(PyObject *x, PyObject *y, int sign)
{
    QObject *a = Q(x), *b = Q(y);
    if (!a->big && !b->big) {
        int64_t p, q, t, u, d;
        if (a->d == b->d) {
            if (sign > 0 ? (OV_ADD(p, a->p, b->p) || OV_ADD(q, a->q, b->q))
                         : (OV_SUB(p, a->p, b->p) || OV_SUB(q, a->q, b->q)))
                goto general;
            if (BAD(p) || BAD(q))
                goto general;
            return new_small(p, q, a->d);
        }
        if (OV_MUL(d, a->d, b->d) || OV_MUL(p, a->p, b->d) || OV_MUL(t, b->p, a->d) || OV_MUL(q, a->q, b->d) ||
            OV_MUL(u, b->q, a->d))
            goto general;
        if (sign > 0 ? (OV_ADD(p, p, t) || OV_ADD(q, q, u)) : (OV_SUB(p, p, t) || OV_SUB(q, q, u)))
            goto general;
        if (BAD(p) || BAD(q) || BAD(d))
            goto general;
        return new_small(p, q, d);
    }
general:
    return big_add(x, y, sign);
}

static PyObject *q_add_int(PyObject *x, PyObject *n, int sign, int rsub)
{
    QObject *a = Q(x);
    int64_t v, nd, p;
    int f = as_small(n, &v);
    if (f < 0)
        return NULL;
    if (f && !a->big && !OV_MUL(nd, v, a->d)) {
        if (rsub) {
            if (!OV_SUB(p, nd, a->p) && !BAD(p))
                return new_small(p, -a->q, a->d);
        } else if (!(sign > 0 ? OV_ADD(p, a->p, nd) : OV_SUB(p, a->p, nd)) && !BAD(p)) {
            return new_small(p, a->q, a->d);
        }
    }
    return big_add_int(x, n, sign, rsub);
}

static PyObject *q_mul_qq(PyObject *x, PyObject *y)
{
    QObject *a = Q(x), *b = Q(y);
    if (!a->big && !b->big) {
        int64_t p, t, q, u, d;
        if (OV_MUL(d, a->d, b->d) || OV_MUL(p, a->p, b->p) || OV_MUL(t, a->q, b->q) || OV_MUL(t, t, 3) ||
            OV_ADD(p, p, t) || OV_MUL(q, a->p, b->q) || OV_MUL(u, a->q, b->p) || OV_ADD(q, q, u))
            return big_mul(x, y);
        if (BAD(p) || BAD(q) || BAD(d))
            return big_mul(x, y);
        return new_small(p, q, d);
    }
    return big_mul(x, y);
}

static PyObject *q_mul_int(PyObject *x, PyObject *n)
{
    QObject *a = Q(x);
    int64_t v, p, q;
    int f = as_small(n, &v);
    if (f < 0)
        return NULL;
    if (f && !a->big && !OV_MUL(p, a->p, v) && !OV_MUL(q, a->q, v) && !BAD(p) && !BAD(q))
        return new_small(p, q, a->d);
    return big_mul_int(x, n);
}

static PyObject *q_div_qq(PyObject *x, PyObject *y)
{
    QObject *a = Q(x), *b = Q(y);
    if (!a->big && !b->big) {
        int64_t n, t, p, q, u, d;
        if (!b->p && !b->q)
            return zero_division();
        if (OV_MUL(n, b->p, b->p) || OV_MUL(t, b->q, b->q) || OV_MUL(t, t, 3) || OV_SUB(n, n, t) ||
            OV_MUL(p, a->p, b->p) || OV_MUL(t, a->q, b->q) || OV_MUL(t, t, 3) || OV_SUB(p, p, t) ||
            OV_MUL(p, p, b->d) || OV_MUL(q, a->q, b->p) || OV_MUL(u, a->p, b->q) || OV_SUB(q, q, u) ||
            OV_MUL(q, q, b->d) || OV_MUL(d, a->d, n))
            return big_div(x, y);
        if (BAD(p) || BAD(q) || BAD(d))
            return big_div(x, y);
        if (d < 0)
            return new_small(-p, -q, -d);
        return new_small(p, q, d);
    }
    return big_div(x, y);
}

static PyObject *q_div_int(PyObject *x, PyObject *n)
{
    QObject *a = Q(x);
    int64_t v, d;
    int f = as_small(n, &v);
    if (f < 0)
        return NULL;
    if (f && !a->big) {
        if (!v)
            return zero_division();
        if (!OV_MUL(d, a->d, v) && !BAD(d))
            return v > 0 ? new_small(a->p, a->q, d) : new_small(-a->p, -a->q, -d);
    }
    return big_div_int(x, n);
}

/* -- the number protocol ------------------------------------------------------------- */
static PyObject *call_slow(int which, PyObject *x, PyObject *other)
{
    if (Slow[which] == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "algorithms._qsqrt3: no handlers registered");
        return NULL;
    }
    return PyObject_CallFunctionObjArgs(Slow[which], x, other, NULL);
}

static PyObject *nb_add(PyObject *a, PyObject *b)
{
    if (IS_Q(a)) {
        if (IS_Q(b))
            return q_add_sign(a, b, 1);
        if (PyLong_CheckExact(b))
            return q_add_int(a, b, 1, 0);
        return call_slow(S_ADD, a, b);
    }
    if (PyLong_CheckExact(a))
        return q_add_int(b, a, 1, 0);
    return call_slow(S_ADD, b, a);
}

static PyObject *nb_sub(PyObject *a, PyObject *b)
{
    if (IS_Q(a)) {
        if (IS_Q(b))
            return q_add_sign(a, b, -1);
        if (PyLong_CheckExact(b))
            return q_add_int(a, b, -1, 0);
        return call_slow(S_SUB, a, b);
    }
    if (PyLong_CheckExact(a))
        return q_add_int(b, a, 1, 1);
    return call_slow(S_RSUB, b, a);
}

static PyObject *nb_mul(PyObject *a, PyObject *b)
{
    if (IS_Q(a)) {
        if (IS_Q(b))
            return q_mul_qq(a, b);
        if (PyLong_CheckExact(b))
            return q_mul_int(a, b);
        return call_slow(S_MUL, a, b);
    }
    if (PyLong_CheckExact(a))
        return q_mul_int(b, a);
    return call_slow(S_MUL, b, a);
}

static PyObject *nb_truediv(PyObject *a, PyObject *b)
{
    if (IS_Q(a)) {
        if (IS_Q(b))
            return q_div_qq(a, b);
        if (PyLong_CheckExact(b))
            return q_div_int(a, b);
        return call_slow(S_TRUEDIV, a, b);
    }
    return call_slow(S_RTRUEDIV, b, a);
}

static PyObject *nb_neg(PyObject *o)
{
    QObject *x = Q(o);
    Scope s = {.n = 0};
    PyObject *p, *q, *d, *a, *b, *r = NULL;
    if (!x->big)
        return new_small(-x->p, -x->q, x->d);
    if (parts(&s, o, &p, &q, &d))
        goto fail;
    TRY(a = NEG(p));
    TRY(b = NEG(q));
    r = new_raw(a, b, d);
fail:
    drop(&s);
    return r;
}

static PyObject *nb_pos(PyObject *o)
{
    Py_INCREF(o);
    return o;
}

static int value_sign(PyObject *o)
{
    QObject *x = Q(o);
    if (!x->big)
        return small_sign(x->p, x->q);
    return sign_ints(PyTuple_GET_ITEM(x->big, 0), PyTuple_GET_ITEM(x->big, 1));
}

static PyObject *nb_abs(PyObject *o)
{
    int sg = value_sign(o);
    if (sg < -1)
        return NULL;
    return sg >= 0 ? nb_pos(o) : nb_neg(o);
}

static int nb_bool(PyObject *o)
{
    QObject *x = Q(o);
    int r;
    if (!x->big)
        return x->p != 0 || x->q != 0;
    r = PyObject_IsTrue(PyTuple_GET_ITEM(x->big, 0));
    return r ? r : PyObject_IsTrue(PyTuple_GET_ITEM(x->big, 1));
}

/* -- comparison and hashing ---------------------------------------------------------- */
/* Sign of self - other for a value or an exact int; -2 on error, 3 when the registered
 * handler must decide (another kind of operand). */
static int cmp_sign(PyObject *x, PyObject *y)
{
    QObject *a = Q(x);
    if (IS_Q(y)) {
        QObject *b = Q(y);
        if (!a->big && !b->big) {
            __int128 p, q;
            int r;
            if (a->d == b->d) {
                p = (__int128)a->p - b->p;
                q = (__int128)a->q - b->q;
            } else {
                p = (__int128)a->p * b->d - (__int128)b->p * a->d;
                q = (__int128)a->q * b->d - (__int128)b->q * a->d;
            }
            if ((r = wide_sign(p, q)) != 2)
                return r;
        }
        return big_cmp(x, y, 0);
    }
    if (PyLong_CheckExact(y)) {
        int64_t v;
        int f = as_small(y, &v), r;
        if (f < 0)
            return -2;
        if (f && !a->big && (r = wide_sign((__int128)a->p - (__int128)v * a->d, a->q)) != 2)
            return r;
        return big_cmp(x, y, 1);
    }
    return 3;
}

static int eq_values(PyObject *x, PyObject *y, int is_int)
{
    QObject *a = Q(x);
    if (!is_int) {
        QObject *b = Q(y);
        if (!a->big && !b->big) {
            if (a->d == b->d)
                return a->p == b->p && a->q == b->q;
            return (__int128)a->p * b->d == (__int128)b->p * a->d && (__int128)a->q * b->d == (__int128)b->q * a->d;
        }
        return big_eq(x, y, 0);
    } else {
        int64_t v;
        int f = as_small(y, &v);
        if (f < 0)
            return -1;
        if (f && !a->big)
            return !a->q && (__int128)a->p == (__int128)v * a->d;
        return big_eq(x, y, 1);
    }
}

static PyObject *richcompare(PyObject *x, PyObject *y, int op)
{
    int r, sg;
    if (op == Py_EQ || op == Py_NE) {
        if (IS_Q(y) || PyLong_CheckExact(y)) {
            r = eq_values(x, y, !IS_Q(y));
            if (r < 0)
                return NULL;
        } else {
            PyObject *res = call_slow(S_EQ, x, y);
            if (res == NULL || res == Py_NotImplemented)
                return res;
            r = PyObject_IsTrue(res);
            Py_DECREF(res);
            if (r < 0)
                return NULL;
        }
        return PyBool_FromLong(op == Py_EQ ? r : !r);
    }
    sg = cmp_sign(x, y);
    if (sg == 3) {
        PyObject *diff = call_slow(S_DIFF, x, y), *p, *q;
        if (diff == NULL || diff == Py_NotImplemented)
            return diff; /* another exact kind (an Algebraic value) compares itself */
        if (!PyTuple_Check(diff) || PyTuple_GET_SIZE(diff) != 2) {
            Py_DECREF(diff);
            PyErr_SetString(PyExc_TypeError, "the diff handler must return a pair of ints");
            return NULL;
        }
        p = PyTuple_GET_ITEM(diff, 0);
        q = PyTuple_GET_ITEM(diff, 1);
        sg = sign_ints(p, q);
        Py_DECREF(diff);
    }
    if (sg < -1)
        return NULL;
    switch (op) {
    case Py_LT:
        return PyBool_FromLong(sg < 0);
    case Py_LE:
        return PyBool_FromLong(sg <= 0);
    case Py_GT:
        return PyBool_FromLong(sg > 0);
    default:
        return PyBool_FromLong(sg >= 0);
    }
}

static uint64_t mulmod(uint64_t a, uint64_t b, uint64_t m) { return (uint64_t)((unsigned __int128)a * b % m); }

static uint64_t powmod(uint64_t b, uint64_t e, uint64_t m)
{
    uint64_t r = 1;
    b %= m;
    while (e) {
        if (e & 1)
            r = mulmod(r, b, m);
        b = mulmod(b, b, m);
        e >>= 1;
    }
    return r;
}

static uint64_t gcd64(uint64_t a, uint64_t b)
{
    while (b) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

static Py_hash_t slow_hash(PyObject *o)
{
    PyObject *h;
    Py_hash_t r;
    if (Slow[S_HASH] == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "algorithms._qsqrt3: no handlers registered");
        return -1;
    }
    h = PyObject_CallOneArg(Slow[S_HASH], o);
    if (h == NULL)
        return -1;
    r = PyLong_AsSsize_t(h);
    Py_DECREF(h);
    if (r == -1 && !PyErr_Occurred())
        r = -2;
    return r;
}

/* Python's hash of a rational p/d (d > 0), or of the tuple of the reduced triple: the
 * same numbers as the pure-Python kernel gives, so sets and dicts iterate alike. */
static Py_hash_t q_hash(PyObject *o)
{
    QObject *x = Q(o);
    uint64_t m = HashModulus, ap, g;
    int64_t h;
    PyObject *t;
    Py_hash_t r;
    if (x->big || !m)
        return slow_hash(o);
    ap = x->p < 0 ? (uint64_t)(-x->p) : (uint64_t)x->p;
    if (!x->q) {
        uint64_t dm = (uint64_t)x->d % m;
        if (!dm)
            return slow_hash(o);
        h = (int64_t)mulmod(ap % m, x->d == 1 ? 1 : powmod(dm, m - 2, m), m);
        h = x->p < 0 ? -h : h;
        return h == -1 ? -2 : (Py_hash_t)h;
    }
    g = gcd64(gcd64(ap, x->q < 0 ? (uint64_t)(-x->q) : (uint64_t)x->q), (uint64_t)x->d);
    t = Py_BuildValue("(LLL)", (long long)(x->p / (int64_t)g), (long long)(x->q / (int64_t)g),
                      (long long)(x->d / (int64_t)g));
    if (t == NULL)
        return -1;
    r = PyObject_Hash(t);
    Py_DECREF(t);
    return r;
}

/* -- the parts ------------------------------------------------------------------------ */
static PyObject *part(PyObject *o, int i)
{
    QObject *x = Q(o);
    if (x->big) {
        PyObject *v = PyTuple_GET_ITEM(x->big, i);
        Py_INCREF(v);
        return v;
    }
    return PyLong_FromLongLong(i == 0 ? x->p : i == 1 ? x->q : x->d);
}

static PyObject *get_p(PyObject *o, void *c) { return part(o, 0); }
static PyObject *get_q(PyObject *o, void *c) { return part(o, 1); }
static PyObject *get_d(PyObject *o, void *c) { return part(o, 2); }

static PyObject *integers(PyObject *o, PyObject *unused)
{
    QObject *x = Q(o);
    if (x->big) {
        Py_INCREF(x->big);
        return x->big;
    }
    return Py_BuildValue("(LLL)", (long long)x->p, (long long)x->q, (long long)x->d);
}

static void q_dealloc(PyObject *o)
{
    Py_CLEAR(Q(o)->big);
    Py_TYPE(o)->tp_free(o);
}

static PyGetSetDef getset[] = {
    {"_p", get_p, NULL, "p of the stored triple (p + q*sqrt3) / d", NULL},
    {"_q", get_q, NULL, "q of the stored triple", NULL},
    {"_d", get_d, NULL, "d > 0 of the stored triple", NULL},
    {NULL},
};

static PyMethodDef methods[] = {
    {"integers", integers, METH_NOARGS,
     "Integers (p, q, d), d > 0, with self = (p + q*sqrt3) / d; not necessarily in lowest terms."},
    {NULL},
};

static PyNumberMethods number = {
    .nb_add = nb_add,
    .nb_subtract = nb_sub,
    .nb_multiply = nb_mul,
    .nb_true_divide = nb_truediv,
    .nb_negative = nb_neg,
    .nb_positive = nb_pos,
    .nb_absolute = nb_abs,
    .nb_bool = nb_bool,
};

static PyTypeObject BaseType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "algorithms._qsqrt3.Base",
    .tp_doc = "The hot operations of a value (p + q*sqrt3) / d (compiled).",
    .tp_basicsize = sizeof(QObject),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_dealloc = q_dealloc,
    .tp_as_number = &number,
    .tp_richcompare = richcompare,
    .tp_hash = q_hash,
    .tp_getset = getset,
    .tp_methods = methods,
};

/* -- module functions ------------------------------------------------------------------ */
static PyObject *m_make(PyObject *mod, PyObject *const *args, Py_ssize_t n)
{
    if (n != 3 || !PyLong_Check(args[0]) || !PyLong_Check(args[1]) || !PyLong_Check(args[2])) {
        PyErr_SetString(PyExc_TypeError, "make(p, q, d) takes three ints");
        return NULL;
    }
    return make_value(args[0], args[1], args[2]);
}

static PyObject *m_integer_sign(PyObject *mod, PyObject *const *args, Py_ssize_t n)
{
    int64_t p, q;
    int fp, fq, r;
    if (n != 2 || !PyLong_Check(args[0]) || !PyLong_Check(args[1])) {
        PyErr_SetString(PyExc_TypeError, "integer_sign(p, q) takes two ints");
        return NULL;
    }
    if ((fp = as_small(args[0], &p)) < 0 || (fq = as_small(args[1], &q)) < 0)
        return NULL;
    r = fp && fq ? small_sign(p, q) : sign_ints(args[0], args[1]);
    if (r < -1)
        return NULL;
    return PyLong_FromLong(r);
}

static PyObject *m_register(PyObject *mod, PyObject *args)
{
    PyObject *cls, *slow, *f[NSLOW];
    int i;
    if (!PyArg_ParseTuple(args, "O!O!:register", &PyType_Type, &cls, &PyDict_Type, &slow))
        return NULL;
    if (!PyType_IsSubtype((PyTypeObject *)cls, &BaseType)) {
        PyErr_SetString(PyExc_TypeError, "register: the class must be a subclass of Base");
        return NULL;
    }
    for (i = 0; i < NSLOW; i++) {
        f[i] = PyDict_GetItemString(slow, slow_names[i]);
        if (f[i] == NULL || !PyCallable_Check(f[i])) {
            PyErr_Format(PyExc_TypeError, "register: no callable handler %s", slow_names[i]);
            return NULL;
        }
    }
    Py_INCREF(cls);
    Py_XSETREF(Cls, (PyTypeObject *)cls);
    for (i = 0; i < NSLOW; i++) {
        Py_INCREF(f[i]);
        Py_XSETREF(Slow[i], f[i]);
    }
    Py_RETURN_NONE;
}

static PyMethodDef module_methods[] = {
    {"make", (PyCFunction)(void (*)(void))m_make, METH_FASTCALL,
     "make(p, q, d): the value (p + q*sqrt3) / d of the registered class, reduced if d > 2^96."},
    {"integer_sign", (PyCFunction)(void (*)(void))m_integer_sign, METH_FASTCALL,
     "integer_sign(p, q): the sign of p + q*sqrt3 for integers p, q."},
    {"register", m_register, METH_VARARGS,
     "register(cls, handlers): the class results are made of, and the handlers of other operands."},
    {NULL},
};

static struct PyModuleDef moduledef = {
    PyModuleDef_HEAD_INIT, "algorithms._qsqrt3",
    "The arithmetic of Q(sqrt3), compiled (see algorithms/_qsqrt3_py.py).", -1, module_methods, NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__qsqrt3(void)
{
    PyObject *m, *math, *sys, *info, *mod, *bits;
    if (PyType_Ready(&BaseType) < 0)
        return NULL;
    m = PyModule_Create(&moduledef);
    if (m == NULL)
        return NULL;
    One = PyLong_FromLong(1);
    Three = PyLong_FromLong(3);
    Zero = PyLong_FromLong(0);
    bits = PyLong_FromLong(96);
    Bound = One && bits ? PyNumber_Lshift(One, bits) : NULL;
    Py_XDECREF(bits);
    math = PyImport_ImportModule("math");
    MathGcd = math ? PyObject_GetAttrString(math, "gcd") : NULL;
    Py_XDECREF(math);
    sys = PyImport_ImportModule("sys");
    info = sys ? PyObject_GetAttrString(sys, "hash_info") : NULL;
    mod = info ? PyObject_GetAttrString(info, "modulus") : NULL;
    Py_XDECREF(sys);
    Py_XDECREF(info);
    HashModulus = 0;
    if (mod != NULL) {
        unsigned long long v = PyLong_AsUnsignedLongLong(mod);
        /* The fast hash needs a modulus below 2^63 (so that int64 residues are exact). */
        if (!PyErr_Occurred() && v > 1 && v < ((uint64_t)1 << 62) && sizeof(Py_hash_t) == 8)
            HashModulus = v;
        PyErr_Clear();
        Py_DECREF(mod);
    }
    if (!One || !Three || !Zero || !Bound || !MathGcd || PyErr_Occurred()) {
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(&BaseType);
    if (PyModule_AddObject(m, "Base", (PyObject *)&BaseType) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    if (PyModule_AddObject(m, "REDUCE_ABOVE", Bound) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(Bound);
    return m;
}
