# The paper's setting: 14 sheep drones start dispersed in four separate
# clusters and one navigator drone (the "dog") steers them to the goal.
# Units: lengths and positions in m (x, y horizontal, z up; the ground is
# z = 0), speeds in m/s, accelerations in m/s^2, times in s.
# Every key is written out; docs/scenario_format.md describes each one.

seed: 1                 # seed of every random stream of the run (placement, noise)
dt: 0.06                # integration time step [s]
duration: 200           # simulated time limit [s]

goal:
  position: [0, -100, 40]   # centre of the goal region [m]
  radius: 5                 # goal radius epsilon [m]
  stop_when_all_in: true    # stop once every sheep is within the radius

bodies:
  r_indiv: 0.25             # body radius of every drone [m]
  r_safe: 0.75              # inflated safety radius, > r_indiv [m]
  altitude_floor: 1.0       # hard altitude floor [m]
  contact_response: none    # none (contacts detected only) | bounce (physical)

sheep:
  count: 14                 # N
  sensing_radius: 10        # R_s [m]
  limits:
    v_max_hor: 3.0          # horizontal speed cap [m/s]
    v_max_up: 2.0           # climb speed cap [m/s]
    v_max_down: 1.5         # descent speed cap [m/s]
    a_max_hor: 2.0          # horizontal acceleration cap [m/s^2]
    a_max_up: 1.5           # upward acceleration cap [m/s^2]
    a_max_down: 1.5         # downward acceleration cap [m/s^2]
  model:
    w_coh: 0.1              # cohesion weight [1/s]
    w_sep: 0.7              # separation weight [m^3/s]
    w_ali: 0.9              # alignment weight [-]
    w_esc: 30.0             # evasion weight [m^3/s]
    w_v: 0.05               # virtual resting neighbours in the alignment mean [-]
    delta: 0.5              # smoothing of the inflated distance [m]
    tau: 0.06               # velocity-tracking time constant, >= dt [s]
  placement:
    type: clusters          # explicit | clusters | random_clusters
    min_spacing: 2.0        # sheep centres at least this far apart [m]
    clusters:               # 14 sheep over 4 clusters: 4, 4, 3, 3
      - {center: [-30, 10, 30], spread: 3}   # centre [m], ball radius [m]
      - {center: [25, 30, 35], spread: 3}
      - {center: [5, -20, 25], spread: 2.5}
      - {center: [30, -15, 40], spread: 2.5}

navigator:
  type: strombom            # idle | strombom
  start: [0, 30, 35]        # initial position [m]
  sensing_radius: 60        # R_d [m]
  tau: 0.06                 # velocity-tracking time constant, >= dt [s]
  limits:
    v_max_hor: 6.0          # horizontal speed cap [m/s]
    v_max_up: 3.0           # climb speed cap [m/s]
    v_max_down: 2.0         # descent speed cap [m/s]
    a_max_hor: 3.0          # horizontal acceleration cap [m/s^2]
    a_max_up: 2.0           # upward acceleration cap [m/s^2]
    a_max_down: 2.0         # downward acceleration cap [m/s^2]
  strombom:                 # Strombom et al. 2014 collect/drive heuristic, in 3D
    r_a: 2.0                # agent interaction distance r_a [m]
    drive_factor: 1.0       # drive point r_a * drive_factor * sqrt(N) behind the centre of mass [-]
    collect_exponent: 0.6667    # collect when the farthest sheep is beyond r_a * N^collect_exponent [-]
    collect_offset_factor: 1.0  # collect point r_a * this behind the straggler [-]
    hold_factor: 3.0        # hold still within hold_factor * r_a of a sheep [-]
    tracking_gain: 0.5      # v_ref = tracking_gain * (target - p), capped [1/s]

output:
  record_every: 1           # write every k-th step to trajectory.csv
