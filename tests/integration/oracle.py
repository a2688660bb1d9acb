"""An independent high-precision oracle for 3R cusps, nodes and internal motion.

It shares nothing with thom's C++ code: the chain of src/DESIGN.md §Model is built here with
sympy, differentiated symbolically, and the square systems are solved by mpmath's Newton
at 50 digits from a starting point (the midpoint of a box thom reports). A box is sound
when the root Newton converges to lies inside it.
"""
import mpmath
import sympy as sp

mpmath.mp.dps = 50

t2, t3 = sp.symbols("theta2 theta3", real=True)
a2, a3, b2, b3 = sp.symbols("theta2_a theta3_a theta2_b theta3_b", real=True)
NAMES = ("d2", "d3", "d4", "r2", "r3", "beta2", "beta3")


def _rot_x(a):
    return sp.Matrix([[1, 0, 0, 0], [0, sp.cos(a), -sp.sin(a), 0], [0, sp.sin(a), sp.cos(a), 0], [0, 0, 0, 1]])


def _rot_z(a):
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0, 0], [sp.sin(a), sp.cos(a), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def _trans(x, y, z):
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


class Manipulator:
    """The map f = (ρ², z) of one 3R manipulator, parameters given as decimal strings."""

    def __init__(self, params):
        p = {k: sp.Rational(str(params.get(k, "0"))) for k in NAMES}
        al2 = sp.pi / 2 - p["beta2"]
        al3 = -sp.pi / 2 + p["beta3"]
        chain = (_rot_x(al2) * _trans(p["d2"], 0, 0) * _rot_z(t2) * _trans(0, 0, -p["r2"]) *
                 _rot_x(al3) * _trans(p["d3"], 0, 0) * _rot_z(t3) * _trans(0, 0, p["r3"]))
        tip = chain * sp.Matrix([p["d4"], 0, 0, 1])
        x, y, z = tip[0], tip[1], tip[2]
        f = sp.Matrix([x**2 + y**2, z])
        jac = f.jacobian([t2, t3])
        det = jac.det()
        w = sp.Matrix([-sp.diff(det, t3), sp.diff(det, t2)])
        cusp = jac * w
        self.params = p
        self._f = sp.lambdify((t2, t3), list(f), "mpmath")
        self._det = sp.lambdify((t2, t3), det, "mpmath")
        self._w = sp.lambdify((t2, t3), list(w), "mpmath")
        self._jac = sp.lambdify((t2, t3), jac.tolist(), "mpmath")
        self._cusp = sp.lambdify((t2, t3), list(cusp), "mpmath")
        self._cusp_jac = sp.lambdify((t2, t3), cusp.jacobian([t2, t3]).tolist(), "mpmath")
        fa, fb = f.subs({t2: a2, t3: a3}), f.subs({t2: b2, t3: b3})
        node = sp.Matrix([fa[0] - fb[0], fa[1] - fb[1], det.subs({t2: a2, t3: a3}), det.subs({t2: b2, t3: b3})])
        v = (a2, a3, b2, b3)
        self._node = sp.lambdify(v, list(node), "mpmath")
        self._node_jac = sp.lambdify(v, node.jacobian(list(v)).tolist(), "mpmath")
        # Tip on joint axis 2: the point's coordinates in frame 2 have zero x and y.
        in_frame2 = _trans(0, 0, -p["r2"]) * _rot_x(al3) * _trans(p["d3"], 0, 0) * _rot_z(t3) * \
            _trans(0, 0, p["r3"]) * sp.Matrix([p["d4"], 0, 0, 1])
        self._axis = sp.lambdify((t3,), [in_frame2[0], in_frame2[1]], "mpmath")

    def f(self, th2, th3):
        return [mpmath.mpf(v) for v in self._f(th2, th3)]

    def det(self, th2, th3):
        return self._det(th2, th3)

    def w(self, th2, th3):
        return self._w(th2, th3)

    def jacobian(self, th2, th3):
        return self._jac(th2, th3)

    def cusp(self, start):
        """Root of Df·w = 0 near start = (θ2, θ3)."""
        return _newton(self._cusp, self._cusp_jac, start)

    def node(self, start):
        """Root of f(a) = f(b), det(a) = det(b) = 0 near start = (θ2a, θ3a, θ2b, θ3b)."""
        return _newton(self._node, self._node_jac, start)

    def axis_distance(self, th3):
        """(x, y) of the tip in the frame of joint 2: both zero on an internal-motion line."""
        return self._axis(th3)


def _newton(fun, jac, start, steps=60):
    x = mpmath.matrix([mpmath.mpf(s) for s in start])
    for _ in range(steps):
        fx = mpmath.matrix(fun(*x))
        dx = mpmath.lu_solve(mpmath.matrix(jac(*x)), -fx)
        x += dx
        if mpmath.norm(dx) < mpmath.mpf(10) ** (-40):
            if mpmath.norm(mpmath.matrix(fun(*x))) > mpmath.mpf(10) ** (-30):
                break
            return [x[i] for i in range(len(start))]
    raise ArithmeticError(f"Newton did not converge from {list(start)}")


def inside(value, lo_hi):
    """value (mpf) in the closed interval of two doubles, compared exactly."""
    return mpmath.mpf(float(lo_hi[0])) <= value <= mpmath.mpf(float(lo_hi[1]))
