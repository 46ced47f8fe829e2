"""The Family-of-Modes MPC: the fixed-pattern QP of one mode schedule (qp), the schedules (families),
the controller that solves one QP per family and applies the cheapest (fom), and the QP backends (solvers)."""
