"""Tissue classes of the simulated scene and their acoustic properties.

Each class has a backscatter amplitude (``echo``, relative to soft tissue's speckle), a one-way
attenuation (dB/mm at the imaging frequency, about 3.5 MHz) and an acoustic impedance (MRayl), from
which interface reflections and transmission losses follow. Class 0 means "not fetus" in the fetal
grid (the mother's tissue shows through).
"""

from __future__ import annotations

import numpy as np

# name: (echo amplitude, attenuation dB/mm one way, impedance MRayl)
_TABLE = {
    "none": (0.0, 0.0, 1.54),
    "fluid": (0.006, 0.0005, 1.50),      # amniotic fluid: anechoic
    "skin": (0.9, 0.10, 1.70),
    "fat": (0.14, 0.05, 1.38),
    "muscle": (0.3, 0.09, 1.70),
    "myometrium": (0.3, 0.07, 1.62),
    "placenta": (0.4, 0.06, 1.63),
    "fetal_soft": (0.26, 0.05, 1.60),
    "bone": (3.5, 2.4, 4.2),             # fetal bone: bright, shadows but partly transmits
    "brain": (0.13, 0.03, 1.56),
    "csf": (0.008, 0.0005, 1.51),
    "falx": (0.7, 0.05, 1.68),
    "choroid": (0.75, 0.05, 1.66),
    "lens": (0.9, 0.05, 1.65),
    "organ": (0.2, 0.05, 1.60),
    "gel": (0.007, 0.01, 1.52),          # phantom medium
    "phantom_skin": (0.85, 0.08, 1.75),
    "septum": (0.9, 0.08, 1.72),         # fascia, septa in fat: thin bright lines
    "fetal_skin": (0.6, 0.08, 1.66),     # the fetus's skin: a bright line on its surface
    "thin_bone": (2.2, 1.0, 2.8),        # thin, less mineralised bone (fontanelle rims)
}

NAMES = tuple(_TABLE)
ID = {name: i for i, name in enumerate(NAMES)}
ECHO = np.array([v[0] for v in _TABLE.values()], dtype=np.float32)
ATTENUATION_DB_MM = np.array([v[1] for v in _TABLE.values()], dtype=np.float32)
IMPEDANCE_MRAYL = np.array([v[2] for v in _TABLE.values()], dtype=np.float32)
BONE_IDS = (ID["bone"],)
FLUID_IDS = (ID["fluid"], ID["csf"], ID["gel"])
