"""The LMI of Theorem 2 as conic data for Clarabel (no cvxpy per solve).

The problem is the one :class:`drilltutor.practical._lmi._PracticalLMI` states with cvxpy
(phase 1: maximise ``eps``; phase 2: maximise the common margin ``t`` with ``eps >=
eps_lo``), posed in the same scaled units (``V_max = x_unit^2``, torque and constant of
``xi_bar`` divided by ``x_unit``, each multiplier in the unit ``x_unit^degree``).  It is
built once per ``(pm, options)`` as a :class:`drilltutor.lmi._conic.AffineFamily` whose
parameters ``p = (tau0, 1 / x_unit, 1 / x_unit^2, eps_lo)`` enter ``A`` and ``b``
linearly, exactly as the cvxpy parameters enter the cvxpy problem.

The variables are ``x = [P (upper triangle by rows), S1, S2, R1, R2, Q11, Q12, Q22, the
S-procedure multipliers, the Finsler multipliers (row by row), eps]`` and, in phase 2,
``t``.  The coefficients are assembled by evaluating the blocks (``theta1``, ``Q_N``,
``S_N``, ``gamma_extra``, ``W_matrix``, the selectors and the sector forms) on every unit
vector at once.  Two random points check the assembled data against an independent direct
evaluation -- the variables unpacked to the original units and the blocks rebuilt by
:func:`base_matrix` and :func:`region_matrix`, the numpy re-check's own code path -- before
the family is used; every answer is then re-checked with numpy eigenvalues by the caller,
as with cvxpy.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import DrilltutorError
from ..lmi import W_matrix, gamma_extra, gamma_mu, sym
from ..lmi._conic import AffineFamily, make_affine_family, solve_affine, svec
from ..lmi._core import SolveInfo
from ..theorem1 import Q_N, S_N, theta1
from ._lmi import _PHASE2_MAX_MARGIN, PracticalVariables, _degree, _eps_direction, _split
from ._matrices import PracticalMatrices, base_matrix, selectors
from ._options import BoundOptions
from ._regions import region_matrix, sector_regions

__all__ = ["PracticalFamily"]

_N_OTHER = 7  # S1, S2, R1, R2, Q11, Q12, Q22
_PARTS = 5  # constant, tau0, 1 / x_unit, 1 / x_unit^2, eps_lo


def _tr(M: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.swapaxes(M, -1, -2)


def _sy(M: NDArray[np.float64]) -> NDArray[np.float64]:
    return 0.5 * (M + _tr(M))


class PracticalFamily:
    """Conic data of Theorem 2 at one ``(pm, options)``, for any ``tau0``, state unit and
    (phase 2) ``eps_lo``.

    Parameters
    ----------
    pm
        Data of Theorem 2.
    opts
        The options (form, sectors, ``which_eps``, margin, ``v_max``).
    """

    def __init__(self, pm: PracticalMatrices, opts: BoundOptions) -> None:
        self.pm, self.opts = pm, opts
        m = pm.m
        nZ, nb = m.n_Z, pm.n_bar
        self.regions = sector_regions(pm, opts.sectors, opts.breakpoints)
        forms = [C for r in self.regions for C in r.forms]
        self.degrees = np.array([_degree(pm, C) for C in forms], dtype=int)
        Es, Eo = _split(pm)
        # each form split into its state, cross and (T, 1) blocks
        self._Cs = np.array([Es @ C @ Es for C in forms]).reshape(len(forms), nb, nb)
        self._Cc = np.array([Es @ C @ Eo + Eo @ C @ Es for C in forms]).reshape(len(forms), nb,
                                                                                  nb)
        self._Co = np.array([Eo @ C @ Eo for C in forms]).reshape(len(forms), nb, nb)
        self.iu = np.triu_indices(nZ)
        self.nP = len(self.iu[0])
        self.i_tau = self.nP + _N_OTHER
        self.nf = len(forms)
        self.lam_slices: list[slice | None] = []
        k = self.i_tau + self.nf
        for r in self.regions:
            if r.equality is None:
                self.lam_slices.append(None)
            else:
                size = r.equality.size
                self.lam_slices.append(slice(k, k + size))
                k += size
        self.i_eps = k
        self.n1 = k + 1  # phase 1 variables; phase 2 adds t
        sel = selectors(pm)
        self._Ft, self._pi3 = sel["F_tilde"], sel["pi3"]
        self._r = sel["pi2"] - pm.T0_s * sel["pi3"]
        self._Es, self._Eo = Es, Eo
        self._families: dict[bool, AffineFamily] = {}
        self.family(False)

    # -- the blocks, vectorised over a batch of variable vectors ---------------------------

    def _blocks(self, X: NDArray[np.float64], phase2: bool) -> list[NDArray[np.float64]]:
        """The linear part of every cone's slack at each row of ``X``, per parameter part:
        ``(parts, k, rows)``."""
        pm, opts, m = self.pm, self.opts, self.pm.m
        nZ, nb, nxi = m.n_Z, pm.n_bar, m.n_xi
        k = X.shape[0]
        P = np.zeros((k, nZ, nZ))
        P[:, self.iu[0], self.iu[1]] = X[:, : self.nP]
        P[:, self.iu[1], self.iu[0]] = X[:, : self.nP]
        o = X[:, self.nP : self.nP + _N_OTHER]
        S1, S2, R1, R2 = (o[:, i, None, None] for i in range(4))
        Q = np.zeros((k, 2, 2))
        Q[:, 0, 0], Q[:, 0, 1], Q[:, 1, 0], Q[:, 1, 1] = o[:, 4], o[:, 5], o[:, 5], o[:, 6]
        tv = X[:, self.i_tau : self.i_tau + self.nf]
        eps = X[:, self.i_eps, None, None]
        t = X[:, self.n1, None, None] if phase2 else np.zeros((k, 1, 1))
        # Theta_N padded to xi_bar; the tau0 term; the torque term (times 1 / x_unit)
        th = np.zeros((k, nb, nb))
        dpf = m.D_N.T @ P @ m.F_N
        th[:, :nxi, :nxi] = m.c * theta1(m, S1, S2, R1, R2) + dpf + _tr(dpf) - Q_N(m, Q)
        SN = S_N(m, S1, S2)
        M = P + SN
        PP = M if opts.form == "printed" else P
        Ft = self._Ft
        tau_term = Ft.T @ PP @ Ft
        row = P[:, 0:1, :] @ Ft
        cross = -pm.alpha2_s * (self._r.T @ row)
        cross = cross + _tr(cross)
        parts: list[list] = [[] for _ in range(_PARTS)]  # each: [nonneg, psd blocks...]
        eye = np.eye
        # nonneg rows: S - t, R, taus, (eps1: S - eps / 2), (phase 2: eps, -t)
        nn = [o[:, 0] - t[:, 0, 0], o[:, 1] - t[:, 0, 0], o[:, 2], o[:, 3]]
        nn += list(tv.T)
        if opts.which_eps != "printed":
            nn += [o[:, 0] - 0.5 * eps[:, 0, 0], o[:, 1] - 0.5 * eps[:, 0, 0]]
        if phase2:
            nn += [X[:, self.i_eps], -t[:, 0, 0]]
        nn0 = np.stack(nn, axis=1)
        parts[0].append(nn0)
        for j in range(1, _PARTS):
            parts[j].append(np.zeros_like(nn0))

        def put(*blocks):
            for j in range(_PARTS):
                parts[j].append(blocks[j] if j < len(blocks) and blocks[j] is not None
                                else np.zeros_like(blocks[0]))

        put(_sy(Q) - t * eye(2))
        kf = 0
        for reg, sl in zip(self.regions, self.lam_slices, strict=True):
            idx = np.arange(kf, kf + len(reg.forms))
            kf += len(reg.forms)
            deg = self.degrees[idx]
            w = [tv[:, idx] * (deg == d) for d in (0, 1, 2)]  # multipliers of degree d

            def forms(C, ws, _idx=idx):
                return np.einsum("kf,fij->kij", ws, C[_idx])
            p0 = th + forms(self._Cs, w[0]) + forms(self._Cc, w[1]) + forms(self._Co, w[2])
            pix = cross + forms(self._Cc, w[0]) + forms(self._Co, w[1])
            pix2 = forms(self._Co, w[0])
            if sl is not None:
                eq = reg.equality
                lam = X[:, sl].reshape(k, *eq.shape)
                a = (eq @ self._Es).T @ lam
                b = (eq @ self._Eo).T @ lam
                p0 = p0 + a + _tr(a)
                pix = pix + b + _tr(b)
            put(-_sy(p0) - t * eye(nb), -_sy(tau_term), -_sy(pix), -_sy(pix2))
        for x in (0.0, 1.0):
            g0 = _sy(gamma_extra(m, S1, S2, R1, R2, Q, x)) - t * eye(2)
            gt = None if opts.form == "printed" else -_sy(W_matrix(S1, S2, R1, R2, x))
            put(g0, gt)
        if opts.form == "printed":
            put(_sy(M) - t * eye(nZ))
        put(_sy(M) - eps * _eps_direction(m, opts.which_eps))
        return [np.concatenate([parts[j][0]] + [svec(B) for B in parts[j][1:]], axis=1)
                for j in range(_PARTS)]

    def _constants(self, phase2: bool) -> NDArray[np.float64]:
        """``b_0, ..., b_4`` (the slack at ``x = 0``), ``(parts, rows)``."""
        pm, opts, m = self.pm, self.opts, self.pm.m
        nZ, nb = m.n_Z, pm.n_bar
        mg = 0.0 if phase2 else opts.margin
        nn = np.zeros((_PARTS, self._n_nonneg(phase2)))
        nn[0, :2] = -mg
        if phase2:
            nn[0, -1] = _PHASE2_MAX_MARGIN
            nn[4, -2] = -1.0
        rows = [nn]
        blocks = [[-mg * np.eye(2)] + [np.zeros((2, 2))] * 4]
        tau_const = self._pi3.T @ self._pi3
        for _ in self.regions:
            blocks.append([-mg * np.eye(nb), tau_const] + [np.zeros((nb, nb))] * 3)
        for _ in range(2):
            blocks.append([-mg * np.eye(2)] + [np.zeros((2, 2))] * 4)
        if opts.form == "printed":
            blocks.append([-mg * np.eye(nZ)] + [np.zeros((nZ, nZ))] * 4)
        blocks.append([np.zeros((nZ, nZ))] * 5)
        out = [np.concatenate([rows[0][j]] + [svec(b[j]) for b in blocks]) for j in range(_PARTS)]
        return np.array(out)

    def _n_nonneg(self, phase2: bool) -> int:
        """Rows of the nonnegative cone: S - t (two), R (two), the multipliers, with eps_1
        the two ``S >= eps / 2``, in phase 2 ``eps >= eps_lo`` and ``t <= max``."""
        return 4 + self.nf + (0 if self.opts.which_eps == "printed" else 2) + (2 if phase2 else 0)

    def cones(self, phase2: bool) -> tuple[tuple[str, int], ...]:
        """The cones in row order."""
        opts, nZ, nb = self.opts, self.pm.m.n_Z, self.pm.n_bar
        out = [("nonneg", self._n_nonneg(phase2)), ("psd", 2)] + [("psd", nb)] * len(self.regions)
        out += [("psd", 2), ("psd", 2)] + ([("psd", nZ)] if opts.form == "printed" else [])
        return tuple(out + [("psd", nZ)])

    def family(self, phase2: bool) -> AffineFamily:
        """The conic data of phase 1 or phase 2 (built and checked on first use)."""
        if phase2 not in self._families:
            n = self.n1 + (1 if phase2 else 0)
            L = self._blocks(np.eye(n), phase2)  # (parts, n, rows): slack = b + L^T x
            q = np.zeros(n)
            q[self.n1 if phase2 else self.i_eps] = -1.0
            fam = make_affine_family(q, [-Lj.T for Lj in L], self._constants(phase2),
                                     self.cones(phase2))
            self._check(fam, phase2)
            self._families[phase2] = fam
        return self._families[phase2]

    # -- answers -----------------------------------------------------------------------

    def unpack(self, x: NDArray[np.float64], tau0: float, x_unit: float, *,
               clip: bool = True) -> PracticalVariables:
        """The variables of a solution vector in the original units with the options'
        ``V_max`` (``R`` and the multipliers clipped at 0 unless ``clip=False``), as the
        cvxpy path returns them."""
        pm, v = self.pm, self.opts.v_max
        nZ = pm.m.n_Z
        k = v / x_unit**2  # homogeneity: from V_max = x_unit^2 to V_max = v
        P = np.zeros((nZ, nZ))
        P[self.iu] = x[: self.nP]
        P = P + np.triu(P, 1).T
        o = x[self.nP : self.i_tau]
        Q = np.array([[o[4], o[5]], [o[5], o[6]]])
        back = np.ones(pm.n_bar)
        back[pm.n_xi :] = x_unit

        def pos(a: float) -> float:
            return max(float(a), 0.0) if clip else float(a)
        tv = x[self.i_tau : self.i_tau + self.nf]
        taus = [k * pos(t) * x_unit ** int(g) for t, g in zip(tv, self.degrees, strict=True)]
        lams = tuple(None if sl is None else
                     k * x[sl].reshape(r.equality.shape) * back[None, :]
                     for r, sl in zip(self.regions, self.lam_slices, strict=True))
        return PracticalVariables(
            P=k * sym(P), S1=k * float(o[0]), S2=k * float(o[1]), R1=k * pos(o[2]),
            R2=k * pos(o[3]), Q=k * sym(Q), taus=tuple(taus), tau0=float(tau0), v_max=v,
            lambdas=lams)

    def direct_slacks(self, x: NDArray[np.float64], tau0: float, x_unit: float,
                      eps_lo: float, phase2: bool) -> NDArray[np.float64]:
        """Every cone's slack at ``x`` evaluated directly: the variables unpacked to the
        original units and the blocks rebuilt by :func:`base_matrix`, :func:`region_matrix`
        and :func:`gamma_mu` (the numpy re-check's code path), in the solve's scaling."""
        pm, opts, m = self.pm, self.opts, self.pm.m
        nb, nxi = pm.n_bar, pm.n_xi
        c = self.unpack(x, tau0, x_unit, clip=False)
        s = x_unit**2 / c.v_max
        d = np.full(nb, 1.0 / x_unit)
        d[:nxi] = 1.0
        D = s * d[:, None] * d[None, :]
        eps = float(x[self.i_eps])
        t = float(x[self.n1]) if phase2 else 0.0
        mg = t if phase2 else opts.margin
        scaled_taus = [s * tau / x_unit ** int(g)
                       for tau, g in zip(c.taus, self.degrees, strict=True)]
        nn = [s * c.S1 - mg, s * c.S2 - mg, s * c.R1, s * c.R2, *scaled_taus]
        if opts.which_eps != "printed":
            nn += [s * c.S1 - 0.5 * eps, s * c.S2 - 0.5 * eps]
        if phase2:
            nn += [eps - eps_lo, _PHASE2_MAX_MARGIN - t]
        out = [np.array(nn), svec(s * c.Q - mg * np.eye(2))]
        base = base_matrix(pm, c.P, c.S1, c.S2, c.R1, c.R2, c.Q, tau0, c.v_max, form=opts.form)
        k = 0
        for i, reg in enumerate(self.regions):
            n = len(reg.forms)
            X = region_matrix(base, reg, c.taus[k : k + n], c.lambdas[i])
            k += n
            out.append(svec(-sym(D * X) - mg * np.eye(nb)))
        mu = 0.0 if opts.form == "printed" else 0.5 * tau0
        for xx in (0.0, 1.0):
            g = gamma_mu(m, c.S1, c.S2, c.R1, c.R2, c.Q, xx, mu=mu)
            out.append(svec(s * sym(g) - mg * np.eye(2)))
        M = s * sym(c.P + S_N(m, c.S1, c.S2))
        if opts.form == "printed":
            out.append(svec(M - mg * np.eye(m.n_Z)))
        out.append(svec(M - eps * _eps_direction(m, opts.which_eps)))
        return np.concatenate(out)

    def _check(self, fam: AffineFamily, phase2: bool) -> None:
        """The assembled data against :meth:`direct_slacks` at two random points."""
        rng = np.random.default_rng(11)
        for tau0, x_unit in ((0.37, 41.0), (0.013, 2.7e3)):
            x = rng.normal(size=fam.shape[1])
            eps_lo = 0.29
            p = (tau0, 1.0 / x_unit, 1.0 / x_unit**2, eps_lo)
            got = fam.rhs(p) - fam.A(p) @ x
            want = self.direct_slacks(x, tau0, x_unit, eps_lo, phase2)
            if got.shape != want.shape or not np.allclose(
                    got, want, rtol=1e-9, atol=1e-9 * (1.0 + np.abs(want).max())):
                raise DrilltutorError("internal: the conic data of Theorem 2 do not match its "
                                      "matrices (please report)")

    def solve(self, tau0: float, x_unit: float, eps_lo: float | None = None
              ) -> tuple[SolveInfo, NDArray[np.float64] | None]:
        """One Clarabel solve: phase 1, or phase 2 when ``eps_lo`` is given; the raw
        solution vector (``None`` when there is none)."""
        phase2 = eps_lo is not None
        p = (float(tau0), 1.0 / x_unit, 1.0 / x_unit**2, float(eps_lo) if phase2 else 0.0)
        return solve_affine(self.family(phase2), p)
