"""Physical constants and unit factors, stated once for the whole project.

Factors are named ``<TO>_PER_<FROM>``: ``speed_mps = speed_kmh * MPS_PER_KMH``.
"""

import math

GRAVITY_MPS2 = 9.80665  # standard gravity (CGPM 1901; ISO 80000-3)

MPS_PER_KMH = 1.0 / 3.6
KMH_PER_MPS = 3.6
MPS_PER_MPH = 0.44704  # international mile (1959): 1609.344 m per 3600 s
RADPS_PER_RPM = math.pi / 30.0
