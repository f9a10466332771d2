"""The per-step control law: signals, state, faults, input checks, and the step that composes the blocks."""
