"""Compile the strain-based beam's numba kernels once, at set-up (``./ase.sh setup`` runs this, through
``python -m aselib.aircraft.bwb.compiled --set-up``).

``aselib.structures._strain_kernels`` is compiled with ``cache=True``: the machine code lands in
``aselib/structures/__pycache__`` and every later process (a notebook's kernel, a test, a sweep worker) loads it
instead of compiling (about 13 s on the project machine). The kernel is specialised by the argument types, so this
calls it with both kinds notebook 09 and the tests use: real strains and complex ones (complex-step derivatives).

    python -m aselib.structures.compile_kernels [all|real|complex]
"""
from __future__ import annotations

import sys
import time

import numpy as np

from aselib.structures.strain_beam import cantilever


#: the specialisations by part: the set-up step compiles the real and the complex ones in two processes
PARTS = {"all": (float, complex), "real": (float,), "complex": (complex,)}


def compile_kernels(part: str = "all") -> float:
    """Run the strain-beam kinematics kernel once per argument-type specialisation.

    The specialisations are real strains and complex strains (complex-step derivatives), one strain vector or a
    batch of them (2-D, the same specialisation: the kernel takes a batch), the kinds notebook 09 and the tests use.

    Parameters
    ----------
    part : {"all", "real", "complex"}, optional
        Which specialisations (:data:`PARTS`). Default all.

    Returns
    -------
    float
        Wall-clock seconds the calls took, s (compilation on the first run, a cache load afterwards).

    Raises
    ------
    ValueError
        For an unknown `part`.
    """
    if part not in PARTS:
        raise ValueError(f"part must be one of {sorted(PARTS)}, got {part!r}")
    start = time.perf_counter()
    beam = cantilever(1.0, 2, dict(EA=1e8, GJ=1.0, EI_flat=1.0, EI_edge=10.0, mass_per_length=1.0))
    for dtype in PARTS[part]:
        for eps in (np.zeros(beam.n_strains, dtype), np.zeros((2, beam.n_strains), dtype)):
            beam.kinematics(eps)
    return time.perf_counter() - start


if __name__ == "__main__":
    seconds = compile_kernels(*sys.argv[1:2])
    print(f"strain-beam kernels ready ({seconds:.1f} s)", file=sys.stderr)
