"""Argument checks shared by the modules of aselib.dynamics (internal: frames and rigid_body use them).

Each returns the value converted (float or float array) or raises an error naming the argument.
"""
from __future__ import annotations

import math

import numpy as np


def angle(value, name: str) -> float:
    """A finite real scalar angle, or an error naming the argument.

    Parameters
    ----------
    value : float
        The angle, rad.
    name : str
        The argument's name, for the message.

    Returns
    -------
    float
        `value` as a float.

    Raises
    ------
    TypeError
        If `value` is not a real scalar.
    ValueError
        If it is not finite.
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real scalar angle in radians, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    return x


def vector(value, n: int, name: str) -> np.ndarray:
    """A finite float vector of `n` components, or an error naming the argument.

    Parameters
    ----------
    value : array_like, shape (n,)
        The vector.
    n : int
        Required number of components.
    name : str
        The argument's name, for the message.

    Returns
    -------
    numpy.ndarray, shape (n,)
        `value` as a float array.

    Raises
    ------
    ValueError
        If its shape is not (n,) or a component is not finite.
    """
    v = np.asarray(value, dtype=float)
    if v.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite, got {v}")
    return v
