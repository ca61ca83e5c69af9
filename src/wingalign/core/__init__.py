"""wingalign.core: the inverse pipeline of the paper, pure math.

Rotations (Euler 313), the quintic trajectory, inverse kinematics, Newton-Euler wing
dynamics, the force distribution, ball-screw actuator torques, and the compiled kernel
that fuses them (compiled.py: numba on first use, and the kernels' ahead-of-time builds). Arrays are time-leading, SI units. May import :mod:`wingalign.model`
only; never I/O, plotting, servers or terminal output.
"""
