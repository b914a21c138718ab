"""Timing of the programmed moves: path geometry, jerk-limited path profiles (Ruckig)."""
