# A 5 t steel subsea module lowered through the splash zone in a JONSWAP sea (Hs 2 m,
# Tp 8 s) on the 16 mm wire, with the load's hydrodynamics on: buoyancy, added mass,
# drag, Froude-Krylov and slamming (scenarios/README.md, "Load hydrodynamics").
#
# The module: a closed steel box 1.5 x 1.5 x 1.2 m (a manifold or a protection cover
# with its equipment), 5 t, so 2.7 m^3 displaced (2.77 t of seawater) and a mean
# density of 1.85 t/m^3: it sinks, and under water the rope holds (m - rho V) g =
# 21.9 kN, 45 % of its air weight. A solid 5 t steel block would be 0.64 m^3 and feel
# little of the sea; a lift through the splash zone is about loads with volume.
extends: ../irregular/jonswap_hs2.yaml

# the centre starts ~2.3 m above the still-water line (the bottom at ~1.7 m, within
# the crests) and is lowered at 0.25 m/s: it crosses the surface in the first ~20 s
# and is ~12 m down at the end. 60 s keeps the controller matrix test short.
duration_s: 60

sea:
  # long-crested, 32 components: cheap to evaluate at the load every step
  components: 32
  spreading_s: 0
  directions: 1

payload:
  mass_kg: 5000
  shape: box
  size_m: [1.5, 1.5, 1.2]
  hydrodynamics: true

rope:
  length_m: 29.5
  speed_mps: 0.25
  # the 16 mm wire (scenarios/README.md) and its minimum breaking load (6x36WS-IWRC,
  # grade 1960, EN 12385-4): 178.6 kN, 3.6 x the module's 49 kN in air
  axial_stiffness_N: 1.2e7
  mbl_N: 1.786e5

# the default drive holds 1 t: geared 4 x lower it holds the 5 t module at 65 % of
# its current limit (33 A of 50 A), for 0.41 m/s of rope speed instead of 1 m/s; the
# sea asks more than that (heavesim size warns): the controllers compensate what they can
drive:
  winch:
    gear_ratio: 160
  speed_loop:
    design_payload_kg: 5000

control:
  controller: mptp
  # about the reach of this drive holding 5 t (0.4066 m/s, heavesim size), rounded
  # down; the default cap would be that reach (the winch configuration a plugin gets
  # carries the payload it is derived from)
  speed_cap_mps: 0.4

predict:
  mode: oracle
