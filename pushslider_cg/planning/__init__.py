"""Nominal trajectories to track: the Dubins-style path planner through goals (planner), the tracker that
windows a plan each tick (tracking), track references from shapes or files (references), obstacles (obstacles)."""
