"""The calibration issue's acceptance perturbation, shared by the calibration tests."""

# the acceptance perturbation: radius +0.3 mm, phase +2 deg, bias +-100 um, seeded
ACCEPTANCE = """
seed = 1
radius = { offset = "0.3 mm" }
phase = { offset = "2 deg" }
bias = { offset = "100 um", random_sign = true }
"""
