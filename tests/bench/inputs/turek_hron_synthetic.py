#!/usr/bin/env python3
"""Synthetic solid_quantities.csv and body_force.csv (in the current directory) for the test
of contrib/bench/turek_hron.py's periodic analysis (FSI2/FSI3): three seconds sampled every
5e-4 s, in the columns an ifem run of prm/turek_hron_fsi2.prm writes, with the 2006 FSI2
means and amplitudes (displacements in 1e-3 m):

  u_y = 1.23 + 80.6 sin(2 pi f t),   lift = 0.88 + 234.2 sin(2 pi f t),    f = 1.9 Hz
  u_x = -14.58 + 12.44 sin(4 pi f t), drag = 208.83 + 73.75 sin(4 pi f t),

and on the forces spikes like those the flag's force has while it sweeps the grid: +6 N
and -6 N on two successive samples of every seven (rms 3.2 N). The script must find the
amplitudes within 0.5 % (the smoothing lowers a sine at 2 f by 0.26 %), u_x's and drag's
frequency 3.8 Hz (the 2006 value, 0 %) and u_y's and lift's 1.9 Hz (-5 % from 2.0)."""
import math

f = 1.9
dt = 5e-4
with open("solid_quantities.csv", "w") as solid, open("body_force.csv", "w") as force:
    solid.write("time,centroid_x,centroid_y,centroid_vx,centroid_vy,area,x(0),y(0),vx(0),"
                "vy(0)\n")
    force.write("time,Fx_2,Fy_2,Fx_solid,Fy_solid,Fx_body,Fy_body,cD,cL\n")
    for i in range(6001):
        t = i * dt
        s1, s2 = math.sin(2 * math.pi * f * t), math.sin(4 * math.pi * f * t)
        u_x, u_y = -14.58 + 12.44 * s2, 1.23 + 80.6 * s1
        spike = 6.0 if i % 7 == 0 else (-6.0 if i % 7 == 1 else 0.0)
        drag, lift = 208.83 + 73.75 * s2 + spike, 0.88 + 234.2 * s1 + spike
        solid.write(f"{t:.6f},0,0,0,0,0.007,{0.6 + 1e-3 * u_x:.12f},"
                    f"{0.2 + 1e-3 * u_y:.12f},0,0\n")
        if i > 0:  # (an ifem run's force series starts after the first step)
            force.write(f"{t:.6f},0,0,0,0,{drag:.10f},{lift:.10f},0,0\n")
