"""Von Neumann analysis of two ways to step density in the paper's leapfrog,
on the linear acoustic system rho' = -rho0 i k u, u' = -(c^2/rho0) i k rho
(scaled: c = rho0 = 1, alpha = c k tau). Prints the spectral radius of each
scheme's amplification matrix; above 1 means every acoustic mode grows.

    /usr/bin/python3 tools/acoustic_stability.py
"""
import numpy as np


def same_scheme_as_velocity(alpha):
    # state (u_half, rho_half, u_full, rho_full); rates from the full-step values:
    # tau a = -i alpha rho_full, tau D = -i alpha u_full
    # u_half' = u_half + tau a, u_full' = u_half' + tau a / 2 (eq. 10), density alike.
    i = 1j
    return np.array([[1, 0, 0, -i * alpha], [0, 1, -i * alpha, 0],
                     [1, 0, 0, -1.5 * i * alpha], [0, 1, -1.5 * i * alpha, 0]])


def density_drifted_like_position(alpha):
    # state (u_half, rho): u_half' = u_half - i alpha rho ; rho' = rho - i alpha u_half'
    i = 1j
    return np.array([[1, -i * alpha], [-i * alpha, 1 - alpha * alpha]])


if __name__ == "__main__":
    print("c k tau   same scheme as velocity   density drifted like position")
    for alpha in (0.1, 0.3, 0.5, 0.63, 1.0, 1.5):
        a = max(abs(np.linalg.eigvals(same_scheme_as_velocity(alpha))))
        b = max(abs(np.linalg.eigvals(density_drifted_like_position(alpha))))
        print(f"{alpha:7.2f}   {a:23.6f}   {b:29.6f}")
