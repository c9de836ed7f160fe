"""Chapter 7's explorer: the decay rate Theorem 1 certifies, against the neutral bound and
the exact decay rate of the linear loop."""

from __future__ import annotations

from ..errors import ParameterError
from ..explorer import Explorer, Slider, plot_layout
from ..operating import Gains
from ..parameters import NormalizedParameters, mu_max, normalize
from ..spectrum import true_decay_rate
from ..theorem1 import decay_rate

__all__ = ["theorem1_explorer", "LIVE_TOL", "N_LIVE_MAX", "BARS"]

#: Tolerance of the decay-rate search, relative to the smaller of ``mu_max`` and the exact
#: rate (coarse: an answer within 1 s up to N = 5).
LIVE_TOL = 0.02
#: Largest order of the live slider (the 1 s budget of an LMI solve covers N <= 5).
N_LIVE_MAX = 5
#: The three bars, in order.
BARS = ("certified μ<br>(Corollary 1)", "μ<sub>max</sub><br>(neutral bound)",
        "exact rate<br>(spectrum)")


def theorem1_explorer(
    *,
    N: tuple[int, ...] = (0, 2, 5),
    kp: tuple[float, ...] = (5e-4, 1e-3, 5e-3, 2e-2),
    ki: tuple[float, ...] = (1.0, 10.0, 50.0),
    tol: float = LIVE_TOL,
    params: NormalizedParameters | None = None,
) -> Explorer:
    """The certified decay rate of the linear loop, solved live, beside ``mu_max`` and the
    exact rate.

    The compute is one call of :func:`drilltutor.theorem1.decay_rate` (rigorous form, the
    library's search within ``[0, min(mu_max, exact rate)]`` to the absolute tolerance
    ``tol``; its first solve, at ``mu = 0``, is Theorem 1), one of
    :func:`drilltutor.parameters.mu_max` (the paper's Eq. (23)) and one of
    :func:`drilltutor.spectrum.true_decay_rate` (the exact spectrum).

    Parameters
    ----------
    N, kp, ki : tuple
        The static grid of the order and the normalised gains; live, the sliders cover
        ``N`` 0 to :data:`N_LIVE_MAX`, ``kp`` 1e-4 to 0.1 and ``ki`` 0.1 to 200.
    tol : float
        Width of the decay-rate bracket relative to ``min(mu_max, exact rate)``, in
        ``(0, 1)`` (default :data:`LIVE_TOL`, 2 %).
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Explorer
        Three bars (certified ``mu``, ``mu_max``, exact rate) and a summary with the
        library's verdict on Theorem 1.
    """
    p = normalize() if params is None else params
    from .. import validate

    tol = validate.positive("tol", tol)
    if tol >= 1:
        raise ParameterError(f"tol is relative and must lie in (0, 1), got {tol!r}")

    def compute(N: int, kp: float, ki: float) -> dict:
        mm = mu_max(Gains(kp=kp), params=p)
        exact = true_decay_rate(Gains(kp, ki), params=p)
        bound = min(mm, exact) if exact > 0 else mm  # no certified rate can exceed it
        width = max(tol * bound, 1e-7)
        # the search within [0, bound] (cap): no bracket growth from mu_start, one LMI solve
        # fewer at N = 5 (an LMI solve is most of an answer's time, benchmarks/bench_explorers)
        res = decay_rate(N, Gains(kp, ki), tol=width, cap=bound, form="rigorous", params=p)
        first = "feasible" if res.certified else res.certificate.verdict
        if res.certified:
            said = (f"Theorem 1 at N = {N}: <b>feasible</b>; Corollary 1 certifies "
                    f"μ = {_num(res.mu)} 1/s (to {_num(width)}), "
                    f"{100 * res.mu / mm:.0f} % of μ<sub>max</sub> = {_num(mm)} and "
                    f"{_share(res.mu, exact)} the exact rate {_num(exact)} 1/s")
        else:
            why = ("the loop is unstable" if exact < 0 else
                   "the loop is stable, but this order proves nothing")
            said = (f"Theorem 1 at N = {N}: <b>{first}</b> (no rate certified; {why}: "
                    f"exact rate {_num(exact)} 1/s, μ<sub>max</sub> = {_num(mm)})")
        if not res.certificate.delay_robust:
            said += "; k<sub>p</sub> above the small-delay bound: delay-free model only"
        return {"data": [{"y": [res.mu if res.certified else 0.0, mm, exact]}],
                "title": f"N = {N}, k<sub>p</sub> = {_num(kp)}, k<sub>i</sub> = {_num(ki)}",
                "summary": said}

    traces = (
        {"type": "bar", "x": list(BARS), "name": "decay rate",
         "marker": {"color": ["#2ca02c", "#7f7f7f", "#1f77b4"]},
         "showlegend": False},
    )
    return Explorer(
        controls=(
            Slider("N", "Legendre order N", 0, N_LIVE_MAX, tuple(N), 3, integer=True),
            Slider("kp", "proportional gain k<sub>p</sub>", 1e-4, 0.1, tuple(kp), 1e-3,
                   log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 0.1, 200.0, tuple(ki), 10.0, log=True),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("", "decay rate [1/s]", showlegend=False,
                           margin={"l": 80, "r": 20, "t": 50, "b": 110},
                           xaxis={"tickangle": 0, "automargin": True}),
        alt="Three bars for the chosen order and gains: the decay rate certified by the "
            "LMI of Corollary 1, the neutral bound mu_max and the exact decay rate from the "
            "spectrum",
    )


def _num(v: float) -> str:
    """3 significant digits, powers of ten typeset (``2·10⁻⁴``, never ``2e-04``)."""
    if v == 0 or 1e-3 <= abs(v) < 1e4:
        return f"{v:.3g}"
    s = f"{v:.2e}"
    m, e = s.split("e")
    m = m.rstrip("0").rstrip(".")
    sup = str(int(e)).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))
    return f"10{sup}" if m == "1" else f"{m}·10{sup}"


def _share(mu: float, exact: float) -> str:
    return f"{100 * mu / exact:.0f} % of" if exact > 0 else "above"
