"""The co-simulation loop: cases, the libsumo world, the action executor, scoring and the parallel runner."""
