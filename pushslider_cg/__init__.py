"""pushslider_cg: the pusher-slider of Hogan & Rodriguez (WAFR 2016) as generated C and
real-time Family-of-Modes MPC."""

from .params import SliderParams

__all__ = ["SliderParams"]
__version__ = "0.1.0"
