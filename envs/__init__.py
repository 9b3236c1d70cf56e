"""Gymnasium environments for control experiments (observations are what the sensors report)."""
