"""Pipelines: whole jobs built from the evaluation, training and the job queue (the main job, the paper's
experiments, the closed dual-process loop), as plain functions over typed inputs with progress callbacks; the
command line and the API only parse and call them."""
