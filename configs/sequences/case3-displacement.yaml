# case3-displacement.yaml: case 3 of the paper (section V-A, Fig. 4) driven
# by tendon displacements instead of tensions (docs/displacement.md):
#   Z3 = {({0}, d1), ({0, 4}, d2), ({0, 4, 12}, d3)}
# Each displacement is how far a tendon is pulled in at the base from where it
# lies in the straight, unloaded robot (mm here; `displacement:` takes m); a
# negative one lets the tendon out. These are case3.yaml's tensions replayed
# on elastic tendons, rounded to 1 um: `lockplan solve case3.yaml` with this
# robot reports them as each step's `displacements`. The robot is paper-b with
# tendons.axial_stiffness (EA 5000 N, assumed): with inextensible tendons the
# displacements would hardly determine the tendons' common tension.
name: case3-displacement
description: "Case 3 by displacements: locks {0}, {0, 4}, {0, 4, 12}"
robot: ../robots/paper-b-elastic.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [0]
    displacement_mm: [4.470, -2.083, -2.083]
  - lock: [0, 4]
    displacement_mm: [0.515, 2.200, -2.395]
  - lock: [0, 4, 12]
    displacement_mm: [0.869, 0.762, -1.295]
