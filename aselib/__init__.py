"""aselib: the library under the notebooks of a reproducible replication in aeroservoelasticity.

The package is layered; every import points down this list (``tests/test_architecture.py`` enforces it):

``aselib.datafile``
    The one reader of model-input files: every number with its unit and its source or assumption.
``aselib.dynamics``
    ``atmosphere`` (ISA), ``frames`` (rotations, Euler and aerodynamic angles, quaternions), ``rigid_body``
    (point-mass and 6-DOF flight equations), ``gusts`` (1-cos and Dryden), ``stiff_integration`` (ROS2).
``aselib.structures``
    ``beams`` (linear 3-D finite-element beams), ``corotational_beam`` (large rotations in 2-D), ``strain_beam``
    (the strain-based geometrically nonlinear beam; its kinematics compiled in the private ``_strain_kernels``,
    ahead of time by ``compile_kernels``), ``numba_cache`` (numba's cache written by two compiling processes).
``aselib.aero``
    ``unsteady`` (Theodorsen, R. T. Jones lags), ``onera`` (dynamic stall), ``strip`` (strips with Peters inflow on a
    strain-based beam), ``vortex_lattice`` (Weissinger lattice of straight-tapered surfaces, Glauert flaps), ``era``
    (eigensystem realisation).
``aselib.control``
    ``lmi`` (solving with explicit statuses), ``generalized_plant``, ``norm_lmi`` (H2, generalised H2, H-infinity),
    ``norm_checks`` (non-LMI optima), ``dynamic_lmi`` (full-order dynamic output feedback), ``two_dof_plant``
    (the 2-DOF controller architecture), ``speed_lft``,
    ``dscaling``, ``robust_lmi`` (polytopic synthesis), ``lpv``, ``mpc`` and ``qp`` (model-predictive control; the DAQP
    closed-loop step compiled in the private ``_mpc_kernels``),
    ``block_diagram`` (figures of control loops), ``output_feedback`` (LQ-optimal static output feedback).
``aselib.aircraft``
    One package per case study, each on the general packages above and never on another aircraft package:
    ``hale`` (the flexible HALE aircraft: data, structure, loads, unified linear model, the nonlinear model flown in
    time, gust alleviation with its ledger rows and figures, mixed-norm design with its speed-range checks and
    figures, MDO, flown optima and the controller synthesised in the loop), ``bwb`` (the strain-based blended wing
    body: symmetric flight, the whole aircraft in six degrees of freedom, the residual compiled whole, nonlinear
    simulation, named model changes, closed-loop analyses, the thesis's cases and claim readings, the peers'
    section formulation), ``transport`` (B747 linear model, CRJ200-type geometry, derivatives, 6-DOF model,
    autopilot and its block diagram, JSBSim cross-checks), ``section`` (the typical wing section: flutter, LCO, its
    closed-loop metrics and figures).
``aselib.pipeline``
    The project machinery, no physics: ``reproduce`` (the runner), ``execute`` (one notebook in a fresh kernel),
    ``freshness`` (which inputs made which outputs), ``sweep`` (map a function over cases, locally or on Dask),
    ``discovery`` (notebooks and their parameters cells), ``outputs`` (figures, tables, results, claims),
    ``provenance`` (the sources' numbers and claims, the status rules), ``report`` (REPRODUCTION.md), ``compare``
    (regenerated against committed outputs), ``status_rules`` (the status words several notebooks decide alike),
    ``book`` (the readers' edition), ``style`` (the matplotlib style).

Import modules from their subpackage, e.g. ``from aselib.dynamics import gusts``; each module cites the slide or
thesis equation it implements.
"""
__version__ = "0.1.0"
