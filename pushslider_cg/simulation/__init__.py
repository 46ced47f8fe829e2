"""Simulation: the hybrid plant (plant), disturbances, the experiments (scenarios, track)
and the closed loop with its metrics (simulate)."""
