#!/usr/bin/env python3
"""Writes naca0012.csv: a 360-degree lift and drag model of the NACA 0012 section for the
blade-element actuator disk. Not measured data: a stated model, so that every number in the
table can be traced.
  attached flow, |alpha| <= 12 deg: cl = a alpha with a = 5.73 /rad (the aircraft files' lift
      slope; Abbott & von Doenhoff give about 0.1 /deg at Re 3e6), cd = 0.008 + 0.25 alpha^2;
  stall, 12 .. 20 deg: linear blend from the attached values at 12 deg to the flat plate at 20 deg;
  beyond, and in reverse flow: flat plate (Viterna & Corrigan), cl = 1.1 sin 2 alpha,
      cd = 0.02 + 1.8 sin^2 alpha (cd 1.82 broadside, 0.02 edge-on at 180 deg).
Run: python3 make_naca0012.py > naca0012.csv"""
import math

A, ALPHA_STALL, ALPHA_FLAT = 5.73, math.radians(12.0), math.radians(20.0)

def attached(a):
    return A * a, 0.008 + 0.25 * a * a

def flat_plate(a):
    return 1.1 * math.sin(2.0 * a), 0.02 + 1.8 * math.sin(a) ** 2

def coefficients(a):
    m, s = abs(a), 1.0 if a >= 0 else -1.0
    if m <= ALPHA_STALL:
        return attached(a)
    if m >= ALPHA_FLAT:
        return flat_plate(a)
    t = (m - ALPHA_STALL) / (ALPHA_FLAT - ALPHA_STALL)
    (cl0, cd0), (cl1, cd1) = attached(ALPHA_STALL), flat_plate(ALPHA_FLAT)
    return s * ((1 - t) * cl0 + t * cl1), (1 - t) * cd0 + t * cd1

print("# NACA 0012, 360-degree model (see make_naca0012.py for every formula)")
print("alpha_deg,cl,cd")
for d in range(-180, 181):
    cl, cd = coefficients(math.radians(d))
    print(f"{d},{cl:.6f},{cd:.6f}")
