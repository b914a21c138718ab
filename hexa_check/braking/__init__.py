"""Braking: where a stop started at a sample ends, and whether it stays clear (docs/domain.md, "Braking")."""
