# obstacle-demo.yaml: a scene for `lockplan path` (tension paths between
# steps, planned with OMPL). Robot paper-a, base at the bottom, z up.
# Step 1 bends the robot towards tendon 1 (+x), step 2 towards tendon 2
# (120 deg). Interpolating the tensions straight from step 1 to step 2
# swings the tip round at about 0.21 m height through the ball below; a
# valid path goes round it (more tension: a wider bend, or less: closer to
# upright). Step 3 then locks disk 8 and bends the distal half with
# tendon 3. The table under the base and the post are out of every path's
# way; the workspace box keeps the tip above the table.
#   lockplan path configs/sequences/obstacle-demo.yaml -o /tmp/demo-paths.yaml
#   lockplan solve /tmp/demo-paths.yaml
name: obstacle-demo
description: "Straight tension interpolation from step 1 to step 2 hits a ball"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
obstacles:                       # base frame, m
  - sphere: {center: [0.055, 0.083, 0.212], radius: 0.02}
  - box: {center: [0, 0, -0.05], size: [0.5, 0.5, 0.08]}
  - cylinder: {center: [-0.12, -0.12, 0.1], radius: 0.01, length: 0.2, axis: [0, 0, 1]}
workspace: {min: [-0.25, -0.25, 0.0], max: [0.25, 0.25, 0.3]}
steps:
  - lock: [0]
    tension: [3.0, 0, 0]         # N per tendon (the 50 g pretension comes on top)
  - lock: [0]
    tension: [0, 3.0, 0]
  - lock: [0, 8]
    tension: [0, 3.0, 2.5]
