"""Stationary output variances of the vehicle models on random roads: the exact solvers.

Exact stationary RMS (random roads)
-----------------------------------
The road filter and the vehicle form ``x' = A x + sum_j B_j w(t - d_j)`` with one unit white
noise ``w`` and delays ``d_j`` (0 for the front axle, ``(a+b)/u`` for the rear;
:meth:`vehicle.models.car.VehicleModel.shaping_state_space`). Its stationary covariance is exact:

``method="sylvester"`` (reference, one design at a time; ``shared/theory/VEHICLE.md``)
    ``P = P11 + P22 + E X + (E X)^T`` with ``A P_jj + P_jj A^T + B_j B_j^T = 0``,
    ``A X + X A^T + B_1 B_2^T = 0`` (a Sylvester equation) and ``E = expm(A tau)``.
``method="modal"`` (default, batched: the hot path)
    The same covariance in the eigenbasis ``A = V diag(lambda) V^-1``: with ``g_j = (C V)_k *
    (V^-1 B_j)``, ``var y_k = Re sum_{j,l} g_j W_jl g_l^H`` where ``W_jl[i,i'] =
    -exp(lambda_i (d_l - d_j)) / (lambda_i + conj(lambda_i'))`` (for ``d_l >= d_j``). This is
    the modal form of the Lyapunov/Sylvester solution and of ``E X``; one batched eigen-
    decomposition per design and no approximation. Designs whose modal sum loses more than
    about 1e-8 to cancellation (nearly defective ``A``) are recomputed by the Sylvester route.
    The same sums give cross-covariances (bilinear instead of quadratic forms; :class:`_Cross`),
    which :mod:`vehicle.analysis.energy` reads the absorbed power from.
``method="frequency"`` (independent cross-check, one design at a time)
    ``var y = (1/pi) int_0^inf |sum_j H_j(jw) exp(-jw d_j)|^2 S(w) dw`` with the wheels
    eliminated analytically (a 2 x 2 complex system per frequency,
    :meth:`~vehicle.models.car.VehicleModel.axle_responses`) and ``S(w) = g^2 / (w^2 + alpha^2)``.
    The non-oscillating part is integrated by composite Gauss-Legendre in ``t = w/(w + w_c)``
    (the whole half-line, tails included), the part with ``exp(jw tau)`` on ``[0, W]`` with
    panels of at most a quarter period and beyond ``W`` by an integration by parts with a
    bound on its remainder; panels are refined around every lightly damped mode. Its error is
    *estimated* (the remainder bound plus the change when every other panel edge is removed),
    not proven; the two routes above are exact up to rounding.


No Padé approximation and no Monte-Carlo is used for any variance.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np

from netsynth.errors import InvalidValueError

from ..models.car import (
    StateSpaceBatch,
    VehicleModel,
)
from ..models.road import Road

__all__: list[str] = []  # internal: used by vehicle.analysis.rms and .energy

# A modal sum whose terms exceed the result by this factor may have lost ~1e-8 to rounding.
_CANCELLATION_LIMIT = 1e7
# Designs per thread below which the batch is not split.
_CHUNK = 512


def _check_model(model: Any) -> None:
    if not isinstance(model, VehicleModel):
        raise InvalidValueError(
            f"expected a vehicle model (half_car(...) or quarter_car(...)), got "
            f"{type(model).__name__}"
        )


def _finite_designs(ss: StateSpaceBatch) -> np.ndarray:
    """Mask of the designs whose matrices are finite (numpy's eig refuses inf and nan)."""
    ok = np.ones(ss.n_designs, dtype=bool)
    for M in (ss.A, ss.B, ss.C, ss.D):
        ok &= np.all(np.isfinite(M.reshape(ss.n_designs, -1)), axis=1)
    return ok


def _unstable(A: np.ndarray) -> np.ndarray:
    lam = np.linalg.eigvals(A)
    return _unstable_from_eigenvalues(lam)


def _unstable_from_eigenvalues(lam: np.ndarray) -> np.ndarray:
    scale = np.max(np.abs(lam), axis=-1)
    return np.max(lam.real, axis=-1) >= -1e-10 * scale


@dataclass(frozen=True)
class _Cross:
    """Cross-covariances to compute with the variances: ``E[(w_k . y) (C_q A x)]`` for each k.

    ``C_q A x`` is the derivative of output ``q = right[k]`` when ``C_q B = 0`` (the output holds
    no white noise), as a strut's deflection ``d`` does: then ``C_q A x = d'``, its velocity.

    Attributes
    ----------
    weights : ndarray (k, n_out)
        The left factor of each covariance as a combination of the output rows.
    right : ndarray of int (k,)
        The output whose derivative is the right factor.
    """

    weights: np.ndarray
    right: np.ndarray


def _variance_modal_threaded(
    ss: StateSpaceBatch, workers: int | None
) -> tuple[np.ndarray, np.ndarray]:
    var, _, unstable = _moments_modal_threaded(ss, None, workers)
    return var, unstable


def _moments_modal_threaded(
    ss: StateSpaceBatch, cross: _Cross | None, workers: int | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_moments_modal` on chunks of the batch in threads (numpy releases the GIL)."""
    n = ss.n_designs
    if workers is None:
        workers = min(os.cpu_count() or 1, 8)
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InvalidValueError(f"workers must be an integer >= 1, got {workers!r}")
    chunks = min(workers, max(1, n // _CHUNK))
    if chunks <= 1:
        return _moments_modal(ss, cross)
    bounds = np.linspace(0, n, chunks + 1).astype(int)
    parts = [_take_ss(ss, slice(a, b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]
    with ThreadPoolExecutor(max_workers=chunks) as pool:
        results = list(pool.map(lambda part: _moments_modal(part, cross), parts))
    return (
        np.concatenate([r[0] for r in results]),
        np.concatenate([r[1] for r in results]),
        np.concatenate([r[2] for r in results]),
    )


def _take_ss(ss: StateSpaceBatch, index: Any) -> StateSpaceBatch:
    return StateSpaceBatch(
        ss.A[index],
        ss.B[index],
        ss.C[index],
        ss.D[index],
        ss.inputs,
        ss.delays,
        ss.outputs,
        ss.filter_states,
        ss.filter_pole,
    )


def _moments_modal(
    ss: StateSpaceBatch, cross: _Cross | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stationary output variances, and cross-covariances, by the modal form of the
    Lyapunov/Sylvester solution.

    With ``A = V diag(lam) V^-1``, ``g_j = (C V) * (V^-1 B_j)`` (per output, per mode) and
    ``Q[i, i'] = -1/(lam_i + conj(lam_i'))``, inputs ordered by delay::

        var = Re [ sum_j g_j Q g_j^H + 2 sum_{j<l} (g_j * exp(lam (d_l - d_j))) Q g_l^H ]

    (the cross term is the modal form of ``E X``), evaluated as ``sum_i a_i conj((b Q)_i)``
    with one batched product ``Y_j = g_j Q`` for all outputs and inputs (``Q`` is Hermitian).

    Cross-covariances (``cross``, see :class:`_Cross`) are the bilinear forms of the same
    modal covariance: ``E[p r] = Re [ sum_j p_j Q r_j^H + sum_{j<l} ((p_j e_jl) Q r_l^H +
    (r_j e_jl) Q p_l^H) ]`` with ``e_jl = exp(lam (d_l - d_j))`` (the delayed covariance
    ``E[x_j x_l^T] = expm(A tau) X_jl`` for ``d_l >= d_j`` and its transpose for the reverse
    pair; ``shared/theory/VEHICLE.md``). For ``p = w . y`` (a combination of outputs) ``p_j Q =
    w . Y_j`` is already formed. For ``r = C_q A x``, ``C_q A V = (C V)_q diag(lam)`` gives
    ``r_j = lam * g_qj``, and ``conj(lam_i') Q[i, i'] = -1 - lam_i Q[i, i']`` gives
    ``(Q r_j^H)_i = -conj(C_q B_j) - lam_i (Q g_qj^H)_i``: the derivative's product with ``Q``
    follows from ``Y_qj`` elementwise. So a cross-covariance costs a few elementwise products
    over the modes, and no product with ``Q``, once both outputs are among the rows (the
    Sylvester/Lyapunov equation solved by diagonalisation: A. C. Antoulas, *Approximation of
    Large-Scale Dynamical Systems*, SIAM 2005, ch. 6; the delayed covariance as in
    ``shared/theory/VEHICLE.md``; checked against scipy's solvers in
    ``tests/test_vehicle_power_cross.py``).

    The trailing road-filter states form a diagonal block of ``A`` with the known eigenvalue
    ``-pole``; their eigenvectors are found by one linear solve, so the eigen-decomposition is
    of the vehicle part only. Designs whose sum of term magnitudes exceeds a variance by more
    than ``1e7`` (a nearly defective ``A``, where rounding could reach ~1e-8) are recomputed by
    :func:`_variance_sylvester` (:func:`_moments_sylvester` with cross-covariances, which are
    checked through the variances of their two factors: ``|E[p r]| <= sqrt(var p var r)``, and
    a covariance much smaller than that bound is ill-conditioned by every route alike).

    Returns
    -------
    var : ndarray (n, n_out)
    cov : ndarray (n, k)
        The cross-covariances (``k = 0`` without ``cross``).
    unstable : ndarray of bool (n,)
    """
    A, B, C = ss.A, ss.B, ss.C
    nf = ss.filter_states
    size = A.shape[1]
    core = size - nf
    order = np.argsort(ss.delays, kind="stable")
    lam0, V0 = np.linalg.eig(A[:, :core, :core])
    with np.errstate(all="ignore"):
        if nf:
            # eigenvectors [v_j; e_j] of the filter block (eigenvalue -pole):
            # (A0 + pole I) v_j = -A[:core, core + j], so V0^-1 v_j = -(V0^-1 a_j)/(lam0 + pole)
            pole = ss.filter_pole
            W = np.linalg.solve(V0, np.concatenate([B[:, :core, :], A[:, :core, core:]], axis=2))
            WB, WA = W[:, :, : B.shape[2]], W[:, :, B.shape[2] :]
            inv_shift = 1.0 / (lam0 + pole)[:, :, None]
            lam = np.concatenate([lam0, np.full(lam0.shape[:1] + (nf,), -pole)], axis=1)
            Bm = np.concatenate([WB + inv_shift * (WA @ B[:, core:, :]), B[:, core:, :]], axis=1)
            Cm0 = C[:, :, :core] @ V0
            Cm = np.concatenate([Cm0, -Cm0 @ (inv_shift * WA)], axis=2)
        else:
            lam = lam0
            Bm = np.linalg.solve(V0, B.astype(complex))
            Cm = C @ V0
        unstable = _unstable_from_eigenvalues(lam)
        Q = np.reciprocal(lam[:, :, None] + lam.conj()[:, None, :])  # -Q of the docstring
        n_in = len(order)
        G = Cm[:, None, :, :] * np.moveaxis(Bm[:, :, order], 2, 1)[:, :, None, :]
        n, n_out = C.shape[0], C.shape[1]
        # Y_j = g_j Q, and sum_{i,i'} a_i Q[i,i'] conj(b_i') = sum_i a_i conj((b Q)_i) (Q = Q^H)
        Y = (G.reshape(n, n_in * n_out, -1) @ Q).reshape(G.shape)
        d = ss.delays[order]
        shifts = {
            (j, l): np.exp(lam.conj() * float(d[l] - d[j]))[:, None, :]
            for l in range(1, n_in)
            for j in range(l)
        }
        acc = Y.copy()
        for (j, l), e in shifts.items():
            acc[:, j] += 2.0 * e * Y[:, l]
        var = -np.sum(G * acc.conj(), axis=(1, 3)).real
        # rounding indicator: |Q[i,i']| <= 1/(2 sqrt(a_i a_i')), a = -Re(lam) > 0
        scale = 1.0 / np.sqrt(2.0 * np.abs(lam.real))
        size_g = np.sum(np.abs(G) * scale[:, None, None, :], axis=(1, 3))  # (n, n_out)
        suspect = ~(size_g**2 <= _CANCELLATION_LIMIT * np.abs(var))
        if cross is None:
            cov = np.zeros((n, 0))
        else:
            cov, ok = _cross_modal(G, Y, acc, size_g, lam, shifts, B[:, :, order], C, cross)
            suspect = np.concatenate([suspect, ~ok], axis=1)
    redo = np.nonzero(np.any(suspect, axis=1) & ~unstable)[0]
    if redo.size:
        if cross is None:
            var[redo], unstable[redo] = _variance_sylvester(_take_ss(ss, redo))
        else:
            var[redo], cov[redo], unstable[redo] = _moments_sylvester(_take_ss(ss, redo), cross)
    return var, cov, unstable


def _cross_modal(
    G: np.ndarray,
    Y: np.ndarray,
    acc: np.ndarray,
    size_g: np.ndarray,
    lam: np.ndarray,
    shifts: dict[tuple[int, int], np.ndarray],
    B: np.ndarray,
    C: np.ndarray,
    cross: _Cross,
) -> tuple[np.ndarray, np.ndarray]:
    """The cross-covariances of :func:`_moments_modal`, and whether the modal sums of both
    factors' variances pass the rounding indicator.

    ``G``, ``Y`` and ``acc`` (``Y_j + 2 sum_{l>j} e_jl Y_l``) are ``(n, inputs, outputs,
    modes)`` with the inputs in delay order (as ``B`` here), ``size_g`` the rows' sums of term
    magnitudes; ``shifts[j, l]`` is ``conj(e_jl)``. With ``E_j = sum_{l>j} e_jl Y_l`` and the code's
    ``Q`` (``-Q`` of :func:`_moments_modal`), ``E[(w . y) r_q] = -Re sum_c w_c sum_j sum_i
    [g_cj conj(S_qj) + lam (g_qj conj(E_cj) - g_cj conj(Y_qj + E_qj))]`` with ``S_qj = s_qj +
    sum_{l>j} e_jl s_ql``, ``s = C_q B`` (zero for a deflection): only the rows that ``w`` and
    ``q`` name are touched, and every sum is a real dot product.
    """
    w = np.asarray(cross.weights, dtype=float)
    q = np.asarray(cross.right, dtype=int)
    cols = np.nonzero(np.any(w, axis=0))[0]  # the outputs the left factors combine
    wc = w[:, cols]

    def later(y: np.ndarray) -> np.ndarray:
        out = np.zeros_like(y)  # sum_{l>j} e_jl y_l at the earlier input j
        for (j, l), e in shifts.items():
            out[:, j] += e * y[:, l]
        return out

    def re_dot(spec: str, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """``Re sum a conj(b)`` over inputs and modes: a real dot product of the (re, im) pairs."""
        return np.einsum(spec, a.view(np.float64), b.view(np.float64))

    gc, gq = G[:, :, cols], G[:, :, q]
    ec, yq = later(Y[:, :, cols]), Y[:, :, q]
    lam4 = lam[:, None, None, :]
    lgq = lam4 * gq
    # X[n, c, k] = Re sum lam (g_q conj(E_c) - g_c conj(Y_q + E_q)) for q = right[k]
    X = re_dot("njkx,njcx->nck", lgq, ec) - re_dot("njcx,njkx->nck", lam4 * gc, yq + later(yq))
    var_r = re_dot("njkx,njkx->nk", lam4 * lgq, acc[:, :, q])
    # C_q B_j (n, inputs, k), zero where it is within its own rounding, n u |C_q| |B_j|
    # (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., 3.1): a deflection's
    # T S = 0 comes out as ~1e-17
    s = np.swapaxes(C[:, q] @ B, 1, 2)
    noise = np.swapaxes(np.abs(C[:, q]) @ np.abs(B), 1, 2) * (C.shape[2] * np.finfo(float).eps)
    s = np.where(np.abs(s) <= noise, 0.0, s)
    if np.any(s):  # outputs whose derivative holds white noise
        # S_qj is constant over the modes but for its shifted terms: sum over the modes first
        gsum, lsum = np.sum(gc, axis=3), np.sum(lgq, axis=3)  # (n, inputs, c), (n, inputs, k)
        Xs = np.einsum("njc,njk->nck", gsum, s.conj())
        vs = np.einsum("njk,njk->nk", lsum, s.conj())
        for (j, l), e in shifts.items():
            e = e[:, 0, :]  # (n, modes): conj(e_jl)
            Xs += np.sum(gc[:, j] * e.conj()[:, None, :], axis=2)[:, :, None] * s[:, None, l].conj()
            vs += 2.0 * np.sum(lgq[:, j] * e.conj()[:, None, :], axis=2) * s[:, l].conj()
        X += Xs.real
        var_r -= vs.real
    cov = -np.sum(wc.T * X, axis=1)
    # the rounding indicator of each factor's own variance (as for the output rows): a
    # cross-covariance much smaller than sqrt(var p var r) is ill-conditioned by any route, and
    # only a modal sum that loses accuracy on p or r is worth redoing by the Sylvester route;
    # the left factor's term sizes are bounded by those of its rows
    cov_c = -re_dot("njcx,njdx->ncd", gc, acc[:, :, cols])
    var_p = np.sum(wc.T * (cov_c @ wc.T), axis=1)
    size_p = size_g[:, cols] @ np.abs(wc).T
    weight = np.abs(lam) / np.sqrt(2.0 * np.abs(lam.real))
    size_r = np.einsum("njkm,nm->nk", np.abs(gq), weight)
    ok = (size_p**2 <= _CANCELLATION_LIMIT * np.abs(var_p)) & (
        size_r**2 <= _CANCELLATION_LIMIT * np.abs(var_r)
    )
    return cov, ok


def _variance_sylvester(ss: StateSpaceBatch) -> tuple[np.ndarray, np.ndarray]:
    """Stationary output variances: Lyapunov equations plus the delayed cross-covariance."""
    var, _, unstable = _moments_sylvester(ss, None)
    return var, unstable


def _moments_sylvester(
    ss: StateSpaceBatch, cross: _Cross | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Variances and the cross-covariances of ``cross`` from the state covariance ``P``
    (``shared/theory/VEHICLE.md``): ``diag(C P C^T)`` and ``(w C) P (C_q A)^T``."""
    from scipy.linalg import expm, solve_continuous_lyapunov, solve_sylvester

    n = ss.n_designs
    var = np.zeros((n, ss.C.shape[1]))
    k = 0 if cross is None else len(cross.right)
    cov = np.zeros((n, k))
    unstable = _unstable(ss.A)
    for i in range(n):
        if unstable[i]:
            var[i] = math.nan
            cov[i] = math.nan
            continue
        A, B, C = ss.A[i], ss.B[i], ss.C[i]
        P = np.zeros_like(A)
        nin = B.shape[1]
        for j in range(nin):
            bj = B[:, j : j + 1]
            P += solve_continuous_lyapunov(A, -bj @ bj.T)
        for j in range(nin):
            for l in range(j + 1, nin):
                first, second = (j, l) if ss.delays[l] >= ss.delays[j] else (l, j)
                tau = abs(float(ss.delays[l] - ss.delays[j]))
                b1, b2 = B[:, first : first + 1], B[:, second : second + 1]
                X = solve_sylvester(A, A.T, -b1 @ b2.T)
                EX = expm(A * tau) @ X
                P += EX + EX.T
        var[i] = np.einsum("ij,jk,ik->i", C, P, C)
        if cross is not None:
            left = np.asarray(cross.weights, dtype=float) @ C
            right = C[np.asarray(cross.right, dtype=int)] @ A
            cov[i] = np.einsum("ij,jk,ik->i", left, P, right)
    return var, cov, unstable


def _gauss_panels(edges: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre nodes and weights on the panels between ``edges``."""
    x, w = np.polynomial.legendre.leggauss(order)
    h = np.diff(edges)
    nodes = (edges[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)).reshape(-1)
    return nodes, (0.5 * h[:, None] * w[None, :]).reshape(-1)


def _resonance_edges(lam: np.ndarray, limit: float) -> np.ndarray:
    """Panel edges around each lightly damped mode: ``w_d +- sigma 2^k`` (k = -2, -1, ...).

    A Gauss panel then never spans much more than a resonance's half-width ``sigma``, however
    small, which keeps the rule accurate for nearly undamped modes.
    """
    edges: list[np.ndarray] = []
    for z in lam:
        wd, sigma = abs(float(z.imag)), abs(float(z.real))
        if wd <= 0.0 or wd > limit or sigma <= 0.0 or sigma > 0.5 * wd:
            continue
        k = np.arange(-2, 60)
        offsets = sigma * 2.0**k
        offsets = offsets[offsets < 0.5 * wd]
        edges.append(np.concatenate([[wd], wd - offsets, wd + offsets]))
    return np.concatenate(edges) if edges else np.zeros(0)


def _variance_frequency(
    model: VehicleModel, road: Road, speed: float, panels: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Variances by frequency-domain integration, one design at a time, with error estimates.

    ``|sum_j H_j e^{-jw d_j}|^2 = sum_j |H_j|^2 + 2 Re sum_{j<l} F_jl e^{jw (d_l - d_j)}``
    with ``F_jl = H_j conj(H_l)``. The first part is smooth and integrated over the whole
    half-line in ``t = w/(w + w_c)``; the oscillating part on ``[0, W]`` with panels no wider
    than a quarter period, and beyond ``W`` by one integration by parts,
    ``int_W^inf F e^{jwD} dw = -F(W) e^{jWD}/(jD) + R`` with ``|R| <= 2 |F'(W)| / D^2`` for a
    derivative decaying monotonically past ``W`` (true beyond every pole of a rational ``F``).
    Panels are refined around every lightly damped mode (the modes only place the panel edges;
    the integrand comes from :meth:`~vehicle.models.car.VehicleModel.axle_responses`). The estimate
    adds ``|R|`` to the difference from the rules with every other panel edge removed.
    """
    if isinstance(panels, bool) or not isinstance(panels, int) or panels < 4:
        raise InvalidValueError(f"panels must be an integer >= 4, got {panels!r}")
    lam = np.linalg.eigvals(model.shaping_state_space(road, speed).A)
    unstable = _unstable_from_eigenvalues(lam)
    n = model.n_designs
    var = np.full((n, len(model.output_names)), math.nan)
    err = np.full_like(var, math.nan)
    for i in np.nonzero(~unstable)[0]:
        single = model.design(int(i)) if n > 1 else model
        var[i], err[i] = _variance_frequency_one(single, road, speed, panels, lam[i])
    return var, err, unstable


def _variance_frequency_one(
    model: VehicleModel, road: Road, speed: float, panels: int, lam: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    lay = model.layout()
    wheel = [float(lay.masses @ lay.U[i]) for i in range(lay.kt.size)]
    omega_c = 0.5 * math.sqrt(float(np.max(lay.kt)) / min(wheel))
    g, alpha = road.gain(speed), road.pole(speed)
    delays = model.delays(speed)
    names = model.output_names
    nax = delays.size
    ridges = _resonance_edges(lam, 1e3 * omega_c)

    def spectrum(omega: np.ndarray) -> np.ndarray:
        return g**2 / (omega**2 + alpha**2) / math.pi

    def rule(edges: np.ndarray, mapped: bool) -> tuple[np.ndarray, np.ndarray]:
        nodes, weights = _gauss_panels(edges, 16)
        if not mapped:
            return nodes, weights
        return omega_c * nodes / (1.0 - nodes), weights * omega_c / (1.0 - nodes) ** 2

    # smooth part, in t = w / (w + w_c) on [0, 1)
    t_edges = np.unique(
        np.concatenate([np.linspace(0.0, 1.0, panels + 1), ridges / (ridges + omega_c)])
    )
    smooth = []
    for edges in (t_edges, _every_other(t_edges)):
        omega, weight = rule(edges, True)
        resp = model.axle_responses(1j * omega)
        sw = spectrum(omega) * weight
        smooth.append(np.array([np.sum(np.abs(resp[k][0]) ** 2 * sw) for k in names]))
    total = smooth[0]
    err_abs = np.abs(smooth[0] - smooth[1])
    for j in range(nax):
        for l in range(j + 1, nax):
            gap = float(delays[l] - delays[j])
            if gap <= 0.0:
                raise InvalidValueError("the frequency method needs increasing axle delays")
            omega_max = min(100.0 * omega_c, 2000 * 0.25 * math.pi / gap)
            width = min(0.25 * math.pi / gap, omega_max / panels)
            w_edges = np.unique(
                np.concatenate(
                    [
                        [0.0],
                        np.geomspace(1e-3 * omega_c, omega_max, 4 * panels),
                        np.arange(0.0, omega_max, width),
                        ridges[ridges < omega_max],
                        [omega_max],
                    ]
                )
            )
            osc = []
            for edges in (w_edges, _every_other(w_edges)):
                omega, weight = rule(edges, False)
                resp = model.axle_responses(1j * omega)
                ow = np.exp(1j * gap * omega) * spectrum(omega) * weight
                osc.append(
                    np.array([np.sum(resp[k][0, j] * resp[k][0, l].conj() * ow) for k in names])
                )
            # the tail beyond omega_max: one integration by parts, and a bound on the rest
            ends = np.array([omega_max, omega_max * (1 + 1e-4)])
            resp = model.axle_responses(1j * ends)
            F = np.array([resp[k][0, j] * resp[k][0, l].conj() * spectrum(ends) for k in names])
            tail = -F[:, 0] * np.exp(1j * gap * omega_max) / (1j * gap)
            slope = np.abs(F[:, 1] - F[:, 0]) / (ends[1] - ends[0])
            total = total + 2.0 * (osc[0] + tail).real
            err_abs = err_abs + 2.0 * np.abs(osc[0] - osc[1]) + 4.0 * slope / gap**2
    with np.errstate(divide="ignore", invalid="ignore"):
        err = 0.5 * err_abs / np.abs(total)  # relative error of the RMS (half the variance's)
    return total, err


def _every_other(edges: np.ndarray) -> np.ndarray:
    """Every other edge, keeping both ends (a coarser rule for the error estimate)."""
    coarse = edges[::2]
    return coarse if coarse[-1] == edges[-1] else np.append(coarse, edges[-1])
