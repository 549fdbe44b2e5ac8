"""Generic serial chains: URDF-style joints with batched kinematics (``serial``), chains from
Denavit-Hartenberg parameters (``dh``) and numeric inverse kinematics (``ik``).

Units: metres and radians.
"""

from __future__ import annotations

from robsim.robots.chain.dh import chain_from_dh
from robsim.robots.chain.ik import ChainKinematics
from robsim.robots.chain.serial import Chain, Joint, JointKind

__all__ = ["Joint", "Chain", "ChainKinematics", "chain_from_dh", "JointKind"]
