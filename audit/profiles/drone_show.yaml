# A drone-show validator's per-frame checks, with the defaults of Skybrush
# Studio's safety check (docs/audit.md, "The drone-show profile"), for
# trajectories that come from elsewhere (a show designer's export as
# t,agent,x,y,z). A scaled check in the validators' own terms, not a
# certification of the show.
#
#   skyherd audit show.csv --r-indiv 0.15 --r-safe 0.15 \
#       --profiles audit/profiles/drone_show.yaml --out show_audit
separation:
  min_distance:
    kind: sphere
    # Proximity warning threshold 3 m; the validator warns when the distance
    # plus 1 cm (its allowance for rounding) is below 3 m, so d < 2.99 m.
    distance: 2.99
    # Distances are checked only between drones at or above the minimum
    # navigation altitude (2.5 m): on the ground and during take-off and
    # landing they stand closer than 3 m. Both centres must be at z >= 2.5 m.
    min_altitude: 2.5
caps:
  max_velocity_xy: 10      # horizontal speed [m/s]
  max_velocity_z: 2        # vertical speed, down and up (no separate up limit) [m/s]
  max_acceleration: 4      # |a| in 3D [m/s^2]
  max_altitude: 150        # altitude warning threshold [m]
