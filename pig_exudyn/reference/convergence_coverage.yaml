# The settings range inside which the shipped step-convergence study showed every reported peak
# within `tolerance` of its reference (Richardson extrapolate, or the finest step where the finest
# two agree within the noise floor). Read from results/step_convergence (studies/step_convergence.yaml);
# tests/unit/analysis/test_coverage.py holds this file to that committed result.
# The weld speed sweep's corners (studies/weld_sweep_step_convergence.yaml: 0.5 and 4 m/s over a 4 mm
# bead) do not widen it: at 0.5 m/s every peak is within 0.64 % of its reference at 1.25e-5 s, at 4 m/s
# the pitch peak is 2.3 % off there (axial within 0.4 %, but not monotone in the step) - one converged
# corner does not make a box.
source: results/step_convergence
laws: [impact]            # the kelvin law's ladders did not converge (its damping jumps at touch-down)
exponent: 1
max_stiffness_si: 1.0e5   # N/m, the paper set's contact stiffness (paper_table2's 3.87e4 is softer)
min_velocity_m_s: 1.5
max_velocity_m_s: 3.5
max_step_s: 1.25e-5       # the fine step (solver.step) at which every ladder was converged
max_weld_height_m: 0.002
tolerance: 0.02
