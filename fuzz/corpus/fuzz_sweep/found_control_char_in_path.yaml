base: ../scenarios/random_dispers0ed.yaml
  sheep.placemein:["
