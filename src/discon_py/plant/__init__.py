"""The built-in plant's physics, one concept a module: the frame (:mod:`.frame`), the state and
parameter-vector layout (:mod:`.layout`), rotor aerodynamics (:mod:`.rotor_aerodynamics`), the rigid
platform (:mod:`.rigid_platform`) and its mass matrix (:mod:`.structure_mass`), the tower mode
(:mod:`.tower_mode`), the mooring and cable lines (:mod:`.mooring`, compiled in :mod:`.line_loads`),
the actuators (:mod:`.actuators`), waves (:mod:`.waves`), the state equations (:mod:`.dynamics`), the
integrator (:mod:`.integrator`, inputs between samples in :mod:`.sampling`), steady states
(:mod:`.equilibrium`) and the plant of one turbine (:mod:`.model`)."""
