"""Simulated vehicles and sensors: a kinematic UAV, a semantic camera, and a MAVLink autopilot.

Sims know the field's geometry and, for the camera, the ground-truth map; they know nothing of
beliefs or planning.
"""
