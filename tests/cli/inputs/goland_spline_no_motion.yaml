# Issue 19 item 2: the Goland wing with its spline on two supported nodes (the root and a
# node held off the wing): the spline moves none of its boxes in any mode. It used to give
# divergence "success" at q_D = 1 Pa; it is an input error naming the spline.
brace: 1
name: Goland wing flutter
description: uniform cantilever wing of Goland (1945), DLM + PK and K at sea level
nodes:
  - {id: 1, position: [1.98 ft, 0, 0]}      # elastic axis at 33 % of the 6 ft chord (leading edge at x = 0)
  - {id: 2, position: [1.98 ft, 20 ft, 0]}
  - {id: 3, position: [1.98 ft, 20 ft, 1 ft]}   # not on the wing: held by a support
members:
  - name: wing
    nodes: [1, 2]
    elements: 20
    node_ids_from: 101
    element_ids_from: 1
    orientation: [0, 0, 1]   # local y = global z (vertical bending: EI_zz), local z = global x (aft)
    properties:
      EA: 1e10 N
      EI_zz: 23.65e6 lbf*ft^2
      EI_yy: 2.365e9 lbf*ft^2    # chordwise bending: stiff (100 EI), not part of Goland's model
      GJ: 2.39e6 lbf*ft^2
      mass: 0.746 slug/ft
      mass_inertia: 1.67444 slug*ft^2/ft   # about the CG
      cg_z: 0.6 ft                         # CG 10 % of the chord aft of the elastic axis
supports: [{node: 1}, {node: 3}]
aerodynamics:
  symmetry: symmetric      # the root plane is a mirror (wall or fuselage)
  surfaces:
    - name: wing
      sections:
        - {leading_edge: [0, 0, 0], chord: 6 ft}
        - {leading_edge: [0, 20 ft, 0], chord: 6 ft}
      chordwise: {n: 8}
      spanwise: {n: 20}
aeroelastic:
  modes: {n_modes: 6}
  splines:
    - {name: wing, type: beam, surface: wing, nodes: [1, 3], axis: {point: [1.98 ft, 0, 0], direction: [0, 1, 0]}}
  gaf:
    method: dlm
    reference_chord: 6 ft        # b = 3 ft
    mach_numbers: [0]
    reduced_frequencies: [0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0]
  flutter:
    - name: sea level
      method: pk
      altitude: 0 m
      velocities: {from: 40 m/s, to: 250 m/s, step: 2 m/s}          # PK
      reduced_frequencies: {from: 0.1, to: 2.0, step: 0.01}          # K
    - name: altitude sweep
      method: pk
      altitude: [3000 m, 6000 m]
      equivalent_velocities: {from: 40 m/s, to: 250 m/s, step: 2 m/s}
      n_modes: 4
