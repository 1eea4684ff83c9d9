# Named parameter set "adams_defaults": the paper set with the tip contact of ADAMS View's
# solid-to-solid contact at its default settings (the contact the paper's ADAMS model used, Sec. 4.2).
# Every value carries its unit and its source; units are converted to SI at load.
name: adams_defaults
description: >-
  The paper set with ADAMS View's default solid-to-solid contact: the IMPACT normal force
  k d^e + STEP(d; 0, 0, d_max, c_max) d_dot and ADAMS' stiction/transition friction.
base: paper
parameters:
  contact:
    law: {value: impact, source: "ADAMS solid-to-solid contact normal force (IMPACT function), as used by the paper's ADAMS model (Sec. 4.2)"}
    stiffness: {value: 1e5 N/mm^2.2, source: "ADAMS View contact default stiffness (1e5 N/mm^e; SI 1e5*1000^2.2 = 3.98e11 N/m^2.2)"}
    exponent: {value: 2.2, source: "ADAMS View contact default force exponent"}
    damping: {value: 10 N*s/mm, source: "ADAMS View contact default damping c_max"}
    damping_depth: {value: 0.1 mm, source: "ADAMS View contact default penetration depth d_max (full damping reached)"}
    friction: {value: adams, source: "ADAMS contact friction: 0 -> mu_static up to the stiction transition velocity, mu_static -> mu_dynamic up to the friction transition velocity"}
    stiction_velocity: {value: 0.1 m/s, source: "ADAMS View contact default stiction transition velocity"}
    friction_transition_velocity: {value: 1 m/s, source: "ADAMS View contact default friction transition velocity"}
