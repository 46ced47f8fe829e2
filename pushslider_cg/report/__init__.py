"""What a run shows a person: the figures of a run (plots, track_plots) and the terminal progress bar
(progress). Nothing here computes a result."""
