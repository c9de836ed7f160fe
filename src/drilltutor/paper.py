"""The numbers the paper prints, kept in one place as labelled reference values.

Nothing in the library computes with these: they exist only to be shown *beside* the values
drilltutor computes (the paper-vs-drilltutor page, ``drilltutor reproduce``'s numbers.json
and the tests that compare).  Keys name the paper's labels.
"""

from __future__ import annotations

from types import MappingProxyType

__all__ = ["PRINTED"]

PRINTED = MappingProxyType(
    {
        # tab:normParameters
        "tab:normParameters/c_t": 1.57,
        "tab:normParameters/c_a": 2.5,
        "tab:normParameters/alpha1": 5.3,
        "tab:normParameters/beta1": 8.75,
        "tab:normParameters/alpha2": 1.12e-2,
        "tab:normParameters/beta2": 2.5e-5,
        "tab:normParameters/g": 2.1e-3,
        "tab:normParameters/h": 2.86e-7,
        # eq:alphamax and sec:kp (kp = 1e-3, ki = 10)
        "eq:alphamax/mu_max": 7.73e-3,
        "sec:kp/kp_bound": 2.1e-3,
        # tab:alpha: certified decay rate mu(N) (kp = 1e-3, ki = 10)
        "tab:alpha/N=0": 0.87e-3,
        "tab:alpha/N=1": 4.24e-3,
        "tab:alpha/N=2": 7.31e-3,
        "tab:alpha/N=3": 7.59e-3,
        "tab:alpha/N=6": 7.73e-3,
        # fig:smallOmega0 (Omega0 = 5): stick-slip frequency [Hz] and amplitude [rad/s]
        "fig:smallOmega0/frequency_hz": 0.2,
        "fig:smallOmega0/amplitude": 15.0,
        # fig:stickslip (field data, not computable): 0.17 Hz, 10 to 25 rad/s
        "fig:stickslip/frequency_hz": 0.17,
        # sec. 6.2: tau0 maximum and X_bound (Omega0 = 5, kp = 1e-3, ki = 10)
        "fig:xboundOrder/tau0_max": 0.0155,
        "fig:xboundOrder/X_bound": 28.0,
        "fig:xboundOmega0/tau0": 0.0153,
        # fig:energy: (X_bound - max attractor) / X_bound "around 53 %", max|z1 - Omega0|
        "fig:energy/error_percent": 53.0,
        "fig:energy/max_abs_z1_minus_omega0": 11.7,
        "fig:energy/max_abs_z1_over_X_bound": 0.4,
        # fig:bestKi: X_bound from 25 to 43 for ki in [0.5, 16], infeasible beyond
        "fig:bestKi/X_bound_at_ki=0.5": 25.0,
        "fig:bestKi/X_bound_at_ki=16": 43.0,
        "fig:bestKi/ki_feasible_max": 16.0,
    }
)
