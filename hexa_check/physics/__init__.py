"""Physics simulation of the Hexa: the MJCF model and its servo parameters (MuJoCo backend)."""
