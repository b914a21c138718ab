"""The power-inspired singularity index I = sqrt(lambda_min) (paper section 4)."""
