# The sweep of scripts/test_slurm.sh: 2 controllers x 2 seeds, 5 s each.
name: slurm_test
base: ../scenarios/random_dispersed.yaml
seed: 3
seeds: 2
axes:
  navigator.type: [dwa, strombom]
set:
  duration: 5
