"""Reporters: each output format is one module that only reads the validation results."""
