"""Control: the fixed-pattern QP data (qp), the QP solvers (solvers), the Family of Modes
(fom, families), the exact MIQP and its branch and bound (miqp, bnb, perspective), the
planners (planner, tracking, references, obstacles) and the generated C controller
(controller_codegen, csrc, ccontroller)."""
