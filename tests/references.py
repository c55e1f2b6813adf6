"""The cited reference cases the tests check against, each with its source.

Exact unit factors, the paper's Mini-Baja numbers and the textbook systems that
several test modules repeat.  A test imports them from here rather than typing
the literal again, so a reference is stated (and cited) once.
"""

import math

# ------------------------------------------------ exact unit factors (by definition)
#: 1 international inch in m (exact; NIST SP 811, 2008, B.8; international yard and pound agreement, 1959).
INCH = 0.0254
#: 1 international foot in m (exact, 12 in).
FT = 0.3048
#: 1 mile per hour in m/s (exact: 1609.344 m / 3600 s; NIST SP 811 B.8).
MPH = 0.44704
#: Standard acceleration of gravity in m/s^2 (exact; 3rd CGPM, 1901), the package's ``g``.
STANDARD_GRAVITY = 9.80665
#: 1 pound-force in N (exact: 0.45359237 kg x 9.80665 m/s^2; NIST SP 811 B.8).
LBF = 4.4482216152605
#: 1 slug in kg: 1 lbf s^2 / ft = LBF / FT (pint's value; LBF / FT in double differs by 1 ulp).
SLUG = 14.593902937206364
#: Standard gravity in ft/s^2 (9.80665 / 0.3048 = 32.17404855643...).
G_FT = STANDARD_GRAVITY / FT

# ------------------------------------------------ the paper's Mini-Baja quarter car
# ss.QuarterCar.mini_baja(): the paper's Figures 5-7 (see its docstring and README "Quick start").
#: Shock rate (lbf/in), lower A-arm mount and arm lengths (in), shock angle (deg).
MINI_BAJA_SHOCK_LBF_IN, MINI_BAJA_MOUNT_IN, MINI_BAJA_ARM_IN, MINI_BAJA_ANGLE_DEG = 200.0, 8.0, 14.0, 56.0
#: Tire rate (lbf/in), sprung and unsprung masses (slug).
MINI_BAJA_TIRE_LBF_IN, MINI_BAJA_SPRUNG_SLUG, MINI_BAJA_UNSPRUNG_SLUG = 75.0, 5.4, 0.30
#: The sheet's single-ratio wheel rate 200 (8/14) cos 56 deg = 63.91 lbf/in (paper, worksheet).
MINI_BAJA_WHEEL_RATE_LBF_IN = MINI_BAJA_SHOCK_LBF_IN * (MINI_BAJA_MOUNT_IN / MINI_BAJA_ARM_IN) * math.cos(
    math.radians(MINI_BAJA_ANGLE_DEG))
#: The paper's worked-out natural frequencies, rad/s (README "Quick start": 8.705 and 74.98).
MINI_BAJA_OMEGA = (8.705, 74.98)
#: The same in Hz, as the paper's frequency plots mark them (1.385 and 11.93 Hz).
MINI_BAJA_F_HZ = (1.385, 11.93)
#: The paper's assumed modal damping ratios.
MINI_BAJA_ZETA = (0.5, 0.15)

# ------------------------------------------------ Inman's two-degree-of-freedom system
# D. J. Inman, Engineering Vibration (Prentice Hall), ch. 4, the two-DOF example
# M = diag(9, 1), K = [[27, -3], [-3, 3]]: omega = sqrt(2) and 2 rad/s; the mass-normalised
# symmetric problem's eigenvectors (1, 1)/sqrt(2) and (-1, 1)/sqrt(2).
INMAN_MASS = ((9.0, 0.0), (0.0, 1.0))
INMAN_STIFFNESS = ((27.0, -3.0), (-3.0, 3.0))
INMAN_OMEGA = (math.sqrt(2.0), 2.0)
