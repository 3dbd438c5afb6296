# A small example sweep (scalempa sweep configs/sweeps/example.yaml -j 2 --out sweep-out): the
# drone's parallelism factor against the Exploration Tree Memory's ports, 3 x 2 = 6 points, each
# a `scalempa run` of the base config on two small tasks.
base: ../drone.yaml
set:
  workload.tasks: 2
  workload.workspace: 40
  workload.obstacles: 10
axes:
  architecture.parallelism: [1, 2, 4]
  architecture.memories.exploration_tree.ports: {from: 1, to: 2}
