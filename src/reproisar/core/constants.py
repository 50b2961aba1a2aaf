"""Physical constants [SI units] used by the equations of the paper."""

import math

#: speed of light [m/s]
SPEED_OF_LIGHT_MPS = 299_792_458.0
#: Boltzmann's constant [J/K]
BOLTZMANN_JPK = 1.380649e-23
#: (4π)³, the spreading factor of the bistatic radar equation (eq 9) [1]
FOUR_PI_CUBED = (4.0 * math.pi) ** 3
