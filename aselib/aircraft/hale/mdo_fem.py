"""OpenAeroStruct's spar finite-element solve with its stiffness matrix factorised once per design.

Inside an aerostructural point the block Gauss-Seidel iteration runs OpenAeroStruct's ``FEM`` component (the spar's
K u = f) once per coupled iteration. Upstream it assembles K from the element stiffness matrices and LU-factorises
it every time, although K depends only on ``local_stiff_transformed`` (the design's spar sections and undeformed
nodes), an input from outside the coupled group that no Gauss-Seidel iteration changes; only the loads f do.
:class:`CachedFEM` keeps the assembled K, its assembly data and its LU factors, keyed by the exact bytes (dtype,
shape and content) of ``local_stiff_transformed``, and reuses them while that key is unchanged. The factors are
those of the same matrix, assembled by the same code and factorised by the same SuperLU call, and every solve is
the same back-substitution on the same right-hand side, so the displacements, the residuals and the partial
derivatives (``linearize`` reads the assembly data) are bit for bit those of the upstream component.

The components are substituted in a set-up problem by :func:`cache_fem_factors`: OpenAeroStruct's
``AerostructPoint`` creates its ``FEM`` inside its own set-up and offers no option to choose the class, and copying
the point group to change one line would duplicate some hundred and fifty lines of upstream code. The substitution
changes the class of those instances only (nothing in the installed package), to a subclass that declares no
variable, option or partial of its own, so the set-up already done for them stays valid.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import splu
from openaerostruct.structures.fem import FEM


class CachedFEM(FEM):
    """OpenAeroStruct's ``FEM`` (K u = f of the spar) that reuses K and its LU factors while the element stiffness
    matrices (input ``local_stiff_transformed``) are bitwise unchanged.

    Attributes
    ----------
    factorizations : int
        LU factorisations done (one per distinct key met in turn).
    reuses : int
        Nonlinear solves that reused the factors.
    """

    def _cache_entry(self, inputs) -> dict:
        """The cache entry of the current element stiffness matrices (assembled and factorised on a miss)."""
        k_loc = np.asarray(inputs["local_stiff_transformed"])
        key = (k_loc.dtype.str, k_loc.shape, k_loc.tobytes())
        entry = getattr(self, "_k_cache", None)
        if entry is None or entry["key"] != key:
            K = self.assemble_CSC_K(inputs)              # upstream assembly; sets self.k_data
            entry = {"key": key, "lu": splu(K), "k_data": self.k_data}
            self._k_cache = entry
            self.factorizations = getattr(self, "factorizations", 0) + 1
        else:
            self.reuses = getattr(self, "reuses", 0) + 1
        return entry

    def solve_nonlinear(self, inputs, outputs):
        """u = K^-1 f with the factors of the current K (upstream ``FEM.solve_nonlinear``, factorised once per key).

        Parameters
        ----------
        inputs : openmdao Vector
            ``local_stiff_transformed`` and ``forces``.
        outputs : openmdao Vector
            ``disp_aug`` is written.
        """
        entry = self._cache_entry(inputs)
        self._lup = entry["lu"]                         # read by upstream solve_linear
        self.k_data = entry["k_data"]                   # read by upstream linearize (K's nonzeros)
        outputs["disp_aug"] = self._lup.solve(inputs["forces"])


def cache_fem_factors(model) -> int:
    """Make every OpenAeroStruct ``FEM`` of a set-up model a :class:`CachedFEM` (the same component, its factors
    kept per design).

    Parameters
    ----------
    model : openmdao.api.Group
        The model, after ``Problem.setup``.

    Returns
    -------
    int
        Components changed.

    Raises
    ------
    TypeError
        If a component derives from ``FEM`` without being exactly ``FEM`` or ``CachedFEM`` (its behaviour would be
        replaced).
    """
    changed = 0
    for system in model.system_iter(recurse=True, typ=FEM):
        if type(system) is CachedFEM:
            continue
        if type(system) is not FEM:
            raise TypeError(f"{system.pathname}: {type(system).__name__} derives from OpenAeroStruct's FEM; its "
                            "factors cannot be cached without replacing its own methods")
        system.__class__ = CachedFEM
        changed += 1
    return changed
