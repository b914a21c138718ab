"""Kinematics of the Hexa: closed-form leg IK, Newton direct kinematics, Jacobians."""
