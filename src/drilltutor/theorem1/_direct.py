"""The LMI of Theorem 1 / Corollary 1 as conic data for Clarabel (no cvxpy per solve).

The problem is the one :class:`drilltutor.theorem1.Theorem1LMI` states (maximise the common
margin ``t`` under the trace normalisation, in the coordinates ``z2 = tau z2'``), built
once per gains as a :class:`drilltutor.lmi._conic.ConicFamily` in which the decay rate
``mu`` enters linearly.  The variables are ``x = [P' (upper triangle by rows), S1, S2, R1,
R2, Q11, Q12, Q22, t]``; every block is assembled from the numpy functions of
:mod:`._matrices` (``theta_mu``, ``gamma_mu``, ``S_N``) applied to the basis of each
variable, the ``P'`` part of ``Theta'`` vectorised over the basis.  A random point checks
the assembly against a direct evaluation before the family is used; the answer is then
re-checked with numpy eigenvalues by the caller, as with cvxpy.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import DrilltutorError
from ..lmi import gamma_mu, sym
from ..lmi._conic import make_family, solve_family, svec
from ._matrices import S_N, Theorem1Matrices, theta_mu

__all__ = ["Theorem1Family", "build_family"]

_N_OTHER = 7  # S1, S2, R1, R2, Q11, Q12, Q22


def _other_values(k: int) -> tuple[float, float, float, float, NDArray[np.float64]]:
    """``(S1, S2, R1, R2, Q)`` of the ``k``-th unit vector of the non-``P`` variables."""
    v = np.zeros(_N_OTHER)
    v[k] = 1.0
    Q = np.array([[v[4], v[5]], [v[5], v[6]]])
    return v[0], v[1], v[2], v[3], Q


class Theorem1Family:
    """Conic data of Theorem 1 at fixed gains, for any ``mu``.

    Parameters
    ----------
    m
        Matrices of Theorem 1 at the gains.
    scale
        The diagonal of ``T`` (``T = diag(1, tau, 1, ...)``, see ``Theorem1LMI``).
    form
        ``"rigorous"`` or ``"printed"``.
    """

    def __init__(self, m: Theorem1Matrices, scale: NDArray[np.float64], form: str) -> None:
        self.m, self.form = m, form
        nZ, nxi = m.n_Z, m.n_xi
        self.scale = np.asarray(scale, dtype=float)
        self.iu = np.triu_indices(nZ)
        nP = len(self.iu[0])
        self.nP, self.n = nP, nP + _N_OTHER + 1
        T, Tz = self.scale, self.scale[:nZ]
        # P' basis: E_ij + E_ji (i < j), E_ii; Theta'(P') = He(Dt^T P' Ft) + 2 mu Ft^T P' Ft
        B = np.zeros((nP, nZ, nZ))
        k = np.arange(nP)
        B[k, self.iu[0], self.iu[1]] = 1.0
        B[k, self.iu[1], self.iu[0]] = 1.0
        Dt = (m.D_N / Tz[:, None]) * T[None, :]
        Ft = (m.F_N / Tz[:, None]) * T[None, :]
        X = np.einsum("ai,kab,bj->kij", Dt, B, Ft)
        thP0 = X + X.transpose(0, 2, 1)
        thP1 = 2.0 * np.einsum("ai,kab,bj->kij", Ft, B, Ft)
        zero = np.zeros((nZ, nZ))
        th0, th1, g00, g01, g10, g11, sn = [], [], [], [], [], [], []
        for j in range(_N_OTHER):
            S1, S2, R1, R2, Q = _other_values(j)
            a = theta_mu(m, zero, S1, S2, R1, R2, Q, mu=0.0, form=form)
            b = theta_mu(m, zero, S1, S2, R1, R2, Q, mu=1.0, form=form)
            th0.append(T[:, None] * a * T[None, :])
            th1.append(T[:, None] * (b - a) * T[None, :])
            for x, (l0, l1) in ((0.0, (g00, g01)), (1.0, (g10, g11))):
                c0 = gamma_mu(m, S1, S2, R1, R2, Q, x, mu=0.0, form=form)
                c1 = gamma_mu(m, S1, S2, R1, R2, Q, x, mu=1.0, form=form)
                l0.append(c0)
                l1.append(c1 - c0)
            sn.append(S_N(m, S1, S2))
        n, I2 = self.n, np.eye(2)
        # blocks as stacks (n, k, k): coefficient of each variable, t last
        thA0 = np.concatenate([thP0, np.array(th0), -np.eye(nxi)[None] * 0.0])
        thA1 = np.concatenate([thP1, np.array(th1), np.zeros((1, nxi, nxi))])
        # -Theta' - t I >= 0
        th_blk0 = -thA0
        th_blk0[-1] = -np.eye(nxi)
        th_blk1 = -thA1
        pp = np.concatenate([B, np.array(sn), -np.eye(nZ)[None]])  # P' + S_N - t I
        q_other = np.zeros((_N_OTHER, 2, 2))
        for j in range(_N_OTHER):
            q_other[j] = _other_values(j)[4]
        qb = np.concatenate([np.zeros((nP, 2, 2)), q_other, -I2[None]])  # Q - t I
        gam = []
        for l0, l1 in ((g00, g01), (g10, g11)):
            gam.append((np.concatenate([np.zeros((nP, 2, 2)), np.array(l0), -I2[None]]),
                        np.concatenate([np.zeros((nP, 2, 2)), np.array(l1),
                                        np.zeros((1, 2, 2))])))
        # nonneg: S - t >= 0 (2), R >= 0 (2)
        nn = np.zeros((4, n))
        nn[0, nP], nn[1, nP + 1], nn[0, -1], nn[1, -1] = 1.0, 1.0, -1.0, -1.0
        nn[2, nP + 2], nn[3, nP + 3] = 1.0, 1.0
        # zero: tr(P' + S_N) + tr S + tr R + tr Q = 1
        tr = np.zeros((1, n))
        tr[0, :nP] = (self.iu[0] == self.iu[1]).astype(float)
        for j in range(_N_OTHER):
            S1, S2, R1, R2, Q = _other_values(j)
            tr[0, nP + j] = np.trace(sn[j]) + S1 + S2 + R1 + R2 + np.trace(Q)
        psd0 = [th_blk0, pp, qb, gam[0][0], gam[1][0]]
        psd1 = [th_blk1, np.zeros_like(pp), np.zeros_like(qb), gam[0][1], gam[1][1]]
        # A x + s = b with s = svec(sum_j x_j M_j): A = -svec(M_j) by columns, b = 0
        A0 = np.vstack([tr, -nn] + [-svec(M).T for M in psd0])
        A1 = np.vstack([np.zeros((5, n))] + [-svec(M).T for M in psd1])
        b = np.zeros(A0.shape[0])
        b[0] = 1.0
        q = np.zeros(n)
        q[-1] = -1.0
        cones = (("zero", 1), ("nonneg", 4), ("psd", nxi), ("psd", nZ), ("psd", 2),
                 ("psd", 2), ("psd", 2))
        self.family = make_family(q, A0, A1, b, cones)
        self._check()

    def unpack(self, x: NDArray[np.float64]):
        """``(P' scaled, (S1, S2), (R1, R2), Q, t)`` of a solution vector."""
        nZ, nP = self.m.n_Z, self.nP
        P = np.zeros((nZ, nZ))
        P[self.iu] = x[:nP]
        P = P + np.triu(P, 1).T
        o = x[nP:]
        Q = np.array([[o[4], o[5]], [o[5], o[6]]])
        return P, (float(o[0]), float(o[1])), (float(o[2]), float(o[3])), Q, float(o[7])

    def blocks(self, x: NDArray[np.float64], mu: float) -> list[NDArray[np.float64]]:
        """The PSD blocks at ``x`` evaluated directly from :mod:`._matrices`."""
        m, T = self.m, self.scale
        Tz = T[: m.n_Z]
        Ps, S, R, Q, t = self.unpack(x)
        P = Ps / Tz[:, None] / Tz[None, :]
        th = T[:, None] * theta_mu(m, P, *S, *R, Q, mu=mu, form=self.form) * T[None, :]
        g = [gamma_mu(m, *S, *R, Q, xx, mu=mu, form=self.form) for xx in (0.0, 1.0)]
        return [-sym(th) - t * np.eye(m.n_xi), sym(Ps + S_N(m, *S)) - t * np.eye(m.n_Z),
                Q - t * np.eye(2), sym(g[0]) - t * np.eye(2), sym(g[1]) - t * np.eye(2)]

    def _check(self) -> None:
        """The assembled data against a direct evaluation at a random point and rate."""
        rng = np.random.default_rng(7)
        x = rng.normal(size=self.n)
        mu = 0.37
        fam = self.family
        s = fam.b - (fam.A0 + mu * fam.A1) @ x
        want = np.concatenate([svec(M) for M in self.blocks(x, mu)])
        got = s[5:]
        if not np.allclose(got, want, rtol=1e-9, atol=1e-9 * (1.0 + np.abs(want).max())):
            raise DrilltutorError("internal: the conic data of Theorem 1 do not match its "
                                  "matrices (please report)")

    def solve(self, mu: float):
        """Solve at ``mu``: ``(SolveInfo, unpacked solution or None)``."""
        info, x = solve_family(self.family, mu)
        return info, None if x is None else self.unpack(x)


def build_family(m: Theorem1Matrices, scale, form: str) -> Theorem1Family:
    """The :class:`Theorem1Family` of ``m`` (see the module docstring).

    Parameters
    ----------
    m
        Matrices of Theorem 1.
    scale
        Diagonal of ``T``.
    form
        LMI form.

    Returns
    -------
    Theorem1Family
    """
    return Theorem1Family(m, scale, form)
