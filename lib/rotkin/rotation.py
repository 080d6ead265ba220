"""Rotation: the skew matrix, its inverse, the note's rotation matrix, and angular velocity.

Sections 1 and 2 of the note (notebooks 01 and 02). Conventions: right-handed axes, column
vectors, angles in radians. ``R`` takes coordinates on the rotated (moving) axes to the fixed
frame: its columns are where the moving unit vectors i, j, k point, in fixed coordinates.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np
import sympy as sp

from ._inputs import (
    broadcast_batch,
    flag,
    instance_of,
    is_symbolic,
    numeric_array,
    refuse,
    symbolic_matrix,
    symbolic_scalar,
    symbolic_vector,
)
from .exact import reduce_trig

__all__ = ["skew", "vee", "rotation_matrix", "angular_velocity"]


def skew(w):
    """The skew-symmetric matrix [w]x, with ``skew(w) @ x == cross(w, x)``.

    In the note this is dR/dt at t = 0 for a rotation with angular velocity w.

    Parameters
    ----------
    w : array_like of shape (..., 3), or a sympy 3-vector
        The vector, in any frame (the matrix acts in the same frame). A numeric batch gives
        a batch of matrices.

    Returns
    -------
    W : numpy.ndarray of shape (..., 3, 3), or sympy.Matrix 3x3
        [[0, -w_z, w_y], [w_z, 0, -w_x], [-w_y, w_x, 0]], exact for sympy input.

    Raises
    ------
    TypeError
        If ``w`` holds strings, None, truth values, complex numbers or other non-numbers,
        or mixes numpy arrays with sympy.
    ValueError
        If ``w`` is not a 3-vector or holds NaN or infinity.

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    >>> import sympy as sp
    >>> wx, wy, wz = sp.symbols("omega_x omega_y omega_z")
    >>> skew(sp.Matrix([wx, wy, wz]))
    Matrix([
    [       0, -omega_z,  omega_y],
    [ omega_z,        0, -omega_x],
    [-omega_y,  omega_x,        0]])
    """
    if is_symbolic("skew", w=w):
        x, y, z = symbolic_vector("skew", "w", w)
        return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    w = numeric_array("skew", "w", w, (3,))
    out = np.zeros(w.shape + (3,))
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    out[..., 0, 1], out[..., 0, 2] = -z, y
    out[..., 1, 0], out[..., 1, 2] = z, -x
    out[..., 2, 0], out[..., 2, 1] = -y, x
    return out


def vee(W, *, atol=1e-9):
    """The inverse of :func:`skew`: the vector w with ``skew(w) == W``.

    ``W`` must be skew-symmetric (W + W^T = 0); anything else is refused rather than
    quietly symmetrised. A symbolic ``W`` is tested with :func:`rotkin.reduce_trig`
    (sin^2 + cos^2 = 1), not ``simplify``.

    Parameters
    ----------
    W : array_like of shape (..., 3, 3), or a sympy 3x3 Matrix
        A skew-symmetric matrix, e.g. dR/dt R^T (its vector is then omega on the fixed
        axes) or R^T dR/dt (omega on the moving axes).
    atol : float, default 1e-9
        A numeric ``W`` may miss skew symmetry by ``atol`` times its largest entry (at
        least 1); in a symbolic one only a pair of float entries may miss it, by ``atol``.

    Returns
    -------
    w : numpy.ndarray of shape (..., 3), or sympy.Matrix 3x1
        (W[2, 1], W[0, 2], W[1, 0]), in the frame of ``W``.

    Raises
    ------
    ValueError
        If ``W`` is not skew-symmetric, is not 3x3, holds NaN or infinity, or ``atol`` is
        not a non-negative finite number.
    TypeError
        If ``W`` holds non-numbers or mixes numpy arrays with sympy.

    Examples
    --------
    >>> vee(skew([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    >>> import sympy as sp
    >>> vee(sp.Matrix([[0, -3, 2], [3, 0, -1], [-2, 1, 0]]))
    Matrix([
    [1],
    [2],
    [3]])
    """
    # checked first: a symbolic W of floats uses it too; an int of any size is read as a
    # float (one past float64's range, or past int64's, would trip numpy later)
    tolerance = math.nan
    if isinstance(atol, (int, float)) and not isinstance(atol, bool):
        with contextlib.suppress(OverflowError):
            tolerance = float(atol)
    if not (math.isfinite(tolerance) and tolerance >= 0):
        raise refuse("vee", "atol", f"must be a non-negative finite number; got {atol!r}")
    atol = tolerance
    if is_symbolic("vee", W=W):
        W = symbolic_matrix("vee", "W", W)
        for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
            total = sp.expand(W[i, j] + W[j, i])
            if total == 0 or (total.is_number and total.atoms(sp.Float) and abs(total) < atol):
                continue  # exactly skew, or floats that miss it by rounding only
            if _not_zero(total):
                raise refuse(
                    "vee", "W", f"is not skew-symmetric: W[{i},{j}] + W[{j},{i}] = {total}, not 0"
                )
        return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
    W = numeric_array("vee", "W", W, (3, 3))
    gap = np.abs(W + np.swapaxes(W, -1, -2)).max(axis=(-2, -1))
    scale = np.maximum(np.abs(W).max(axis=(-2, -1)), 1.0)
    if np.any(gap > atol * scale):
        worst = float(np.max(gap))
        raise refuse(
            "vee",
            "W",
            f"is not skew-symmetric: |W + W^T| reaches {worst:.3g} "
            f"(allowed {atol:g} x its largest entry)",
        )
    return np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], axis=-1)


def rotation_matrix(axis, angle):
    """The note's rotation matrix R(e, phi) (Rodrigues form, V = 1 - cos phi).

    Rotating the axes by ``angle`` about the unit vector ``axis`` = (C_x, C_y, C_z), R
    takes coordinates on the rotated axes to the fixed frame; its columns are where the
    rotated frame's i, j, k point, in fixed coordinates:

        R = cos(phi) I + sin(phi) [e]x + (1 - cos(phi)) e e^T

    Parameters
    ----------
    axis : array_like of shape (..., 3), or a sympy 3-vector
        The rotation axis ê, on the fixed axes. Numeric: any nonzero length (it is
        normalised). Symbolic: used as given, and an axis of plain numbers must have length
        1; the entries come out in the note's own form, C_x**2*V + cos(phi) and so on.
    angle : float, array_like or sympy expression
        phi (rad, right-hand rule about ``axis``); its batch shape broadcasts against the
        axis'.

    Returns
    -------
    R : numpy.ndarray of shape (..., 3, 3), or sympy.Matrix 3x3
        The rotation matrix, rotated-axes coordinates -> fixed coordinates.

    Raises
    ------
    ValueError
        If ``axis`` is the zero vector (or, symbolic, not of length 1), a shape is wrong,
        the batch shapes do not broadcast, or a value is NaN or infinite.
    TypeError
        If an argument holds non-numbers or numpy arrays are mixed with sympy.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_matrix([0, 0, 2], np.pi / 2), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> import sympy as sp
    >>> rotation_matrix(sp.Matrix([0, 0, 1]), sp.pi / 6)
    Matrix([
    [sqrt(3)/2,      -1/2, 0],
    [      1/2, sqrt(3)/2, 0],
    [        0,         0, 1]])
    """
    if is_symbolic("rotation_matrix", axis=axis, angle=angle):
        return _symbolic_rotation(axis, angle)
    e = numeric_array("rotation_matrix", "axis", axis, (3,))
    phi = numeric_array("rotation_matrix", "angle", angle, ())
    batch = broadcast_batch("rotation_matrix", {"axis": e.shape[:-1], "angle": phi.shape})
    x, y, z = np.moveaxis(e, -1, 0).copy()  # each component contiguous: faster below
    # scale by the largest component first, so that |axis|^2 neither overflows (1e200)
    # nor underflows (1e-200) on the way to the unit vector
    biggest = np.maximum(np.maximum(np.abs(x), np.abs(y)), np.abs(z))
    if np.any(biggest == 0):
        raise refuse("rotation_matrix", "axis", "is the zero vector, which has no direction")
    x, y, z = x / biggest, y / biggest, z / biggest
    length = np.sqrt(x * x + y * y + z * z)
    x, y, z = x / length, y / length, z / length
    c, s = np.cos(phi), np.sin(phi)
    V = 1.0 - c
    out = np.empty((3, 3) + batch)  # entry planes first, moved to the end at return
    # each entry exactly as the note writes it
    xV, yV, zV = x * V, y * V, z * V
    xs, ys, zs = x * s, y * s, z * s
    out[0, 0] = c + x * xV
    out[0, 1] = y * xV - zs
    out[0, 2] = z * xV + ys
    out[1, 0] = y * xV + zs
    out[1, 1] = c + y * yV
    out[1, 2] = z * yV - xs
    out[2, 0] = z * xV - ys
    out[2, 1] = z * yV + xs
    out[2, 2] = c + z * zV
    return np.ascontiguousarray(np.moveaxis(out, (0, 1), (-2, -1)))


def _symbolic_rotation(axis, angle) -> sp.Matrix:
    Cx, Cy, Cz = symbolic_vector("rotation_matrix", "axis", axis)
    phi = symbolic_scalar("rotation_matrix", "angle", angle)
    if Cx == 0 and Cy == 0 and Cz == 0:
        raise refuse("rotation_matrix", "axis", "is the zero vector, which has no direction")
    length2 = Cx**2 + Cy**2 + Cz**2
    if not length2.free_symbols and not _is_one(length2):
        raise refuse(
            "rotation_matrix",
            "axis",
            f"of a symbolic rotation must be a unit vector; this one has length {sp.sqrt(length2)} "
            "(divide it by its length first)",
        )
    c, s = sp.cos(phi), sp.sin(phi)
    V = 1 - c
    return sp.Matrix(
        [
            [c + Cx**2 * V, -Cz * s + Cy * Cx * V, Cy * s + Cx * Cz * V],
            [Cz * s + Cx * Cy * V, c + Cy**2 * V, -Cx * s + Cy * Cz * V],
            [-Cy * s + Cx * Cz * V, Cx * s + Cy * Cz * V, c + Cz**2 * V],
        ]
    )


def _not_zero(expr: sp.Expr) -> bool:
    """Whether an expanded expression is not identically zero: reduced with sin^2 + cos^2 = 1
    (:func:`reduce_trig`, exact and fast), then over a common denominator for rational
    parts; no blind ``simplify``, which can take minutes on 3D rotation algebra."""
    reduced = reduce_trig(expr)
    return reduced != 0 and sp.cancel(reduced) != 0


def _is_one(value: sp.Expr) -> bool:
    """Whether a number is 1: exactly for exact input, to 1e-12 where floats came in."""
    if value.atoms(sp.Float):
        return abs(float(value) - 1.0) <= 1e-12
    return not _not_zero(sp.expand(value - 1))


def angular_velocity(R, t, *, simplify=True):
    """The angular velocity omega of a rotation history R(t): omega = vee(dR/dt R^T).

    The antisymmetric part of dR/dt R^T is taken, which equals dR/dt R^T itself because
    R^T R = I.

    Parameters
    ----------
    R : sympy.Matrix 3x3
        R(t), a rotation for every t (rotated-axes coordinates -> fixed coordinates).
    t : sympy.Symbol
        The time.
    simplify : bool, default True
        Put each component through :func:`rotkin.reduce_trig` (sin^2 + cos^2 = 1, exact and
        fast, also for products of several rotations); ``False`` gives the raw
        antisymmetric part.

    Returns
    -------
    omega : sympy.Matrix 3x1
        The angular velocity (rad per unit of t), components on the **fixed** axes.

    Raises
    ------
    TypeError
        If ``R`` is not a sympy Matrix (for sampled numeric rotations use finite
        differences), ``t`` is not a Symbol, or ``simplify`` is not True or False.
    ValueError
        If ``R`` is not 3x3 or holds non-finite entries.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.symbols("t")
    >>> theta = sp.Function("theta")(t)
    >>> angular_velocity(rotation_matrix(sp.Matrix([0, 0, 1]), theta), t)
    Matrix([
    [                      0],
    [                      0],
    [Derivative(theta(t), t)]])
    """
    if not isinstance(R, sp.MatrixBase):
        raise refuse(
            "angular_velocity",
            "R",
            "must be a sympy Matrix R(t); for sampled numeric rotations use finite "
            "differences, e.g. vee((R(t+h) - R(t-h)) / (2h) @ R(t).T)",
            TypeError,
        )
    R = symbolic_matrix("angular_velocity", "R", R)
    flag("angular_velocity", "simplify", simplify)
    instance_of("angular_velocity", "t", t, sp.Symbol, "a sympy Symbol")
    W = R.diff(t) * R.T
    omega = sp.Matrix([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2
    if simplify:
        omega = omega.applyfunc(reduce_trig)
    return omega
