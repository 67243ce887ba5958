"""Learning from experience: accumulation into the memory bank (and later distillation and reflection)."""
