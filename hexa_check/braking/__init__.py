"""Braking: where a stop started at a sample ends, and whether it stays clear (DOMAIN.md, "Braking")."""
