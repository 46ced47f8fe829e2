"""Sweeps of many closed loops: the design of the runs (design), their rows on disk (rows), the
statistics over them (aggregate) and the engines that run them (engines: processes or Dask)."""
