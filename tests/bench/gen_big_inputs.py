#!/usr/bin/env python3
"""gen_big_inputs.py: the oversized inputs of issue 23, item 2 (and item 3).

Writes into DIR (default /tmp/lockplan-big), for robot ROBOT (default
configs/robots/paper-a.yaml, given as an absolute path):
  steps.yaml      a sequence of N steps (default 10^6)
  loads.yaml      one step with N loads
  waypoints.yaml  two steps, the second with a tension path of N waypoints
  obstacles.yaml  a two-step sequence with N obstacles (solve and path)
  readings.yaml   a measurements file with R readings (default 6000)
  robot512.yaml   a 512-disk robot (study items)
  study-every.yaml   designs: {every: 3} on robot512
  study-one512.yaml  one design on robot512 (what one plan there costs)
  study-sample.yaml  targets.sample.count: 1000000
and prints one line per file. Run with --n 1000 for the small versions
the tests use. The time and memory of each command on them are measured
by tests/bench/big_inputs.sh.
"""
import argparse
import os

ap = argparse.ArgumentParser()
ap.add_argument("--dir", default="/tmp/lockplan-big")
ap.add_argument("--robot", default=None)
ap.add_argument("--n", type=int, default=1000000)
ap.add_argument("--readings", type=int, default=6000)
a = ap.parse_args()
here = os.path.dirname(os.path.abspath(__file__))
robot = a.robot or os.path.normpath(os.path.join(here, "..", "..", "configs", "robots", "paper-a.yaml"))
os.makedirs(a.dir, exist_ok=True)
n = a.n


def write(name, lines):
    p = os.path.join(a.dir, name)
    with open(p, "w") as f:
        for l in lines:
            f.write(l)
            f.write("\n")
    print(p, os.path.getsize(p))


def steps():
    yield "robot: %s" % robot
    yield "steps:"
    for k in range(n):
        yield "  - {lock: [0], tension: [%.3f, 0, 0]}" % (1.0 + (k % 7) * 0.1)


def loads():
    yield "robot: %s" % robot
    yield "steps:"
    yield "  - lock: [0]"
    yield "    tension: [1, 0, 0]"
    yield "    loads:"
    for k in range(n):
        yield "      - {disk: 16, force: [0, 0, -0.01]}"


def waypoints():
    yield "robot: %s" % robot
    yield "steps:"
    yield "  - {lock: [0], tension: [1, 0, 0]}"
    yield "  - lock: [0]"
    yield "    tension: [2, 0, 0]"
    yield "    path:"
    for k in range(n):
        t = 1.0 + k / max(n - 1, 1)
        yield "      - {tension: [%.9f, 0, 0]}" % (2.0 if k == n - 1 else t)


def obstacles():
    yield "robot: %s" % robot
    yield "obstacles:"
    for k in range(n):
        yield "  - sphere: {center: [%.4f, 0.3, 0.1], radius: 0.001}" % (-0.2 + 0.4 * (k % 1000) / 1000)
    yield "steps:"
    yield "  - {lock: [0], tension: [1, 0, 0]}"
    yield "  - {lock: [0], tension: [0, 1, 0]}"


def readings():
    yield "robot: %s" % robot
    yield "readings:"
    for k in range(a.readings):
        yield "  - steps:"
        yield "      - {lock: [0], tension_g: [%.1f, 0, 0]}" % (50 + k % 100)
        yield "    measured:"
        yield "      - {disk: 16, position: [0.01, 0.0, 0.23]}"


def robot512():
    yield "robot:"
    yield "  length: 0.24"
    yield "  disks: 512"
    yield "  youngs_modulus: 5.4e10"
    yield "  poisson_ratio: 0.3"
    yield "  central_backbone: {radius: 0.0005}"
    yield "  passive_backbones: {radius: 0.0003, pitch_radius: 0.003}"
    yield "  tendons: {pitch_radius: 0.004}"
    yield "  locks: {disks: [0, 256, 512]}"


def study_every():
    yield "robot: robot512.yaml"
    yield "designs: {every: 3}"
    yield "targets: {sample: {count: 2}}"
    yield "objectives: [none]"


def study_one512():
    yield "robot: robot512.yaml"
    yield "designs: {placements: [[0, 1, 2]]}"
    yield "targets: {sample: {count: 2}}"
    yield "objectives: [none]"


def study_sample():
    yield "robot: %s" % robot
    yield "designs: {placements: [[0, 8, 16]]}"
    yield "targets: {sample: {count: 1000000}}"
    yield "objectives: [none]"


write("steps.yaml", steps())
write("loads.yaml", loads())
write("waypoints.yaml", waypoints())
write("obstacles.yaml", obstacles())
write("readings.yaml", readings())
write("robot512.yaml", robot512())
write("study-every.yaml", study_every())
write("study-one512.yaml", study_one512())
write("study-sample.yaml", study_sample())
