#!/usr/bin/env python3
"""Runs couette_disk_rotation.prm and checks the disk against creeping-flow theory: its
centre moves with the fluid's velocity there (0), and it rotates at omega = -gamma / 2.

Usage: couette_disk_rotation.py IFEM PRM
Prints, for each rim point, omega = (r x v) / |r|^2 (r from the centre point) over -gamma/2,
and exits with status 1 unless every ratio is within 1 % of 1 and the centre's speed is
below 1e-10.
"""
import re
import subprocess
import sys

ifem, prm = sys.argv[1:3]
gamma = 1.0
text = subprocess.run([ifem, "--no-timing", prm], capture_output=True, text=True).stdout
points = {}
for k, x, y, vx, vy in re.findall(
        r"t = 0\.05: point (\d+) \([^)]*\): x = \(([-0-9.e+]+), ([-0-9.e+]+)\), "
        r"v = \(([-0-9.e+]+), ([-0-9.e+]+)\)", text):
    points[int(k)] = tuple(map(float, (x, y, vx, vy)))
if len(points) != 5:
    sys.exit("couette_disk_rotation: expected 5 tracked points in the output:\n" + text[-2000:])
cx, cy, cvx, cvy = points[4]
ok = (cvx**2 + cvy**2) ** 0.5 < 1e-10
print(f"centre: speed {(cvx**2 + cvy**2) ** 0.5:.1e} (the fluid's velocity there: 0): "
      f"{'yes' if ok else 'no'}")
for k in range(4):
    x, y, vx, vy = points[k]
    rx, ry = x - cx, y - cy
    omega = (rx * (vy - cvy) - ry * (vx - cvx)) / (rx * rx + ry * ry)
    ratio = omega / (-gamma / 2)
    inside = abs(ratio - 1) < 0.01
    ok = ok and inside
    print(f"rim point {k}: omega / (-gamma/2) = {ratio:.4f}, within 1 %: {'yes' if inside else 'no'}")
print("creeping-flow theory:", "yes" if ok else "no")
sys.exit(0 if ok else 1)
