seed: 3
dt: 0.06
duration: 20
goal: {position: [0, -100, 40], radius: 5, deliver: true}
bodies: {r_indiv: 0.25, r_safe: 0.75, contact_response: bounce}
sheep:
  count: 5
  model: {type: strombom, tau: 0.12}
  strombom: {n_nearest: 3, repulsion: inverse_square, planar: true}
  placement:
    type: random_clusters
    min_spacing: 2
    random: {n_clusters: 2, region_min: [-50, 0, 20], region_max: [50, 80, 40], spread_min: 2, spread_max: 4, min_center_gap: 20}
navigator:
  type: dwa
  start: [0, 100, 30]
  horizon: 2
  prediction_dt: !!float 0.12
  internal_model: position_only
  candidates: {n_headings: 8, hor_levels: [0.5, 1], vert_levels: [-1, 0, 1], accel_durations: [0.3]}
  critics:
    split: {weight: 0}
output: {record_every: !!int 2}
