"""aselib: the shared library under the notebooks of the aeroservoelasticity replication project.

Import the modules directly (``from aselib import gusts``); each holds one concept and cites the slide or thesis
equation it implements. By concept:

Project machinery
    ``reproduce`` (the runner), ``notebooks`` (discovery, parameters cells), ``outputs`` (figures, tables, results),
    ``provenance`` (the sources' numbers), ``datafile`` (model-input files with units and sources), ``report``
    (REPRODUCTION.md), ``compare`` (regenerated vs committed outputs).
Frames and rigid-body dynamics
    ``frames``, ``rigidbody``, ``atmosphere``.
Disturbances
    ``gusts`` (1-cos by duration and by length, Dryden filters and time series).
Structures
    ``beams`` (linear 3-D FE beams), ``corotational_beam`` (large rotations, 2-D), ``strain_beam`` (strain-based
    geometrically nonlinear beam; its kinematics compiled in ``strain_kernels``).
Aerodynamics
    ``unsteady_aero`` (Theodorsen, R. T. Jones lags), ``onera`` (dynamic stall), ``strip_aero`` (strips with Peters
    inflow), ``era`` (eigensystem realization), ``derivative_estimation`` and ``jsbsim_aero`` (stability derivatives).
Control synthesis
    ``lmi`` (solving with explicit statuses), ``robust_lmi`` (quadratic stabilisation, guaranteed cost, pole
    regions), ``lpv`` (gain-scheduled H2), ``generalized_plant``, ``norm_lmi``, ``norm_lmi_checks``, ``two_dof``,
    ``speed_lft`` (mixed H2/Hg/Hinf), ``mpc`` and ``qp`` (model-predictive control), ``autopilot``.
Aircraft and sections
    ``flexible_aircraft`` (the HALE unified model, on ``hale_data``, ``lifting_line``, ``hale_structure`` and
    ``hale_loads``), ``gla`` (its gust-load alleviation), ``mdo`` (its design
    optimisation), ``linear_aircraft`` (derivatives to state space; the B747), ``aircraft_geometry`` and
    ``aircraft6dof`` (the CRJ200-type transport), ``typical_section`` (flutter of a wing section),
    ``flexible_flight`` (the free-flying strain-based BWB: trim, linearisation, LQR), ``block_diagram`` (figures
    of control loops).
"""
__version__ = "0.1.0"
