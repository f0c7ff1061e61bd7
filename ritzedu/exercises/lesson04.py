"""Checks of lesson 04 (state space and the eigenproblems, Eqs. 21-28): the student's functions, other inputs."""

import functools

import numpy as np

from . import Hint, call, close, exercise, lesson_rotor, require, second_rotor


@functools.lru_cache(maxsize=None)
def _paper_modes(speed=4.0):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    system = assemble(lesson_rotor(), "free-free-eb", 10)
    S, _ = system.state_matrices(speed, form="paper")
    return modal(system, speed=speed, form="paper"), S


@exercise(1)
def ex1(damping_ratio):
    """zeta = -Re(lambda)/|lambda| for the lesson's mode 3 and for eigenvalues the check picks."""
    result, _ = _paper_modes()
    cases = [(result.eigenvalues[2], result.damping_ratios[2])]
    cases += [(lam, -lam.real / abs(lam)) for lam in (-0.3 + 4.0j, -2.0 + 0.5j, 0.01 + 7.0j)]
    for lam, want in cases:
        close(call(damping_ratio, lam, name="damping_ratio"), want, f"damping_ratio({lam:.4g})", rtol=1e-10)
    return f"mode 3 has zeta = {damping_ratio(result.eigenvalues[2]):.4f}; an unstable root gives zeta < 0."


@exercise(2)
def ex2(s_products):
    """L^T S Phi: the identity for ritzedu's normalized vectors (Eq. 28), the plain product for others."""
    result, S = _paper_modes()
    L, P = result.left_vectors, result.vectors
    close(call(s_products, L, P, S, name="s_products"), np.eye(P.shape[1]),
          "s_products(result.left_vectors, result.vectors, S)", rtol=0, atol=1e-8)
    rng = np.random.default_rng(28)
    A, B = L[:, :3] * np.array([2.0, -1.0j, 0.5]), P[:, 1:5]
    W = rng.standard_normal(S.shape)
    close(call(s_products, A, B, W, name="s_products"), A.T @ W @ B,
          "s_products on vectors and a matrix the check picks", rtol=1e-10, atol=1e-12)
    return "the left vectors are scaled so that Phi~_j^T S Phi_k = delta_jk (Eq. 28)."


@exercise(3)
def ex3(undamped, max_real_part):
    """undamped(rotor) drops only the bearing damping; max_real_part recomputes; zero without damping."""
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    for rotor in (lesson_rotor(), second_rotor()):
        quiet = call(undamped, rotor, name="undamped")
        for b, b0 in zip(quiet.bearings, rotor.bearings):
            require(b.params["cyy"] == 0 and b.params["czz"] == 0,
                    f"undamped(rotor) keeps cyy = {b.params['cyy']}, czz = {b.params['czz']} at x = {b.x}")
            require(all(b.params[k] == b0.params[k] for k in ("kyy", "kzz", "kyz", "kzy")),
                    "undamped(rotor) should change the damping only, not the stiffness")
    ev = modal(assemble(lesson_rotor(), "free-free-eb", 10), speed=20.0).all_eigenvalues
    close(call(max_real_part, lesson_rotor(), 20.0, name="max_real_part"), np.max(np.abs(ev.real) / np.abs(ev)),
          "max_real_part(rotor, 20) for the damped rotor", rtol=1e-6)
    got = float(call(max_real_part, undamped(lesson_rotor()), 20.0, name="max_real_part"))
    if not got < 1e-8:
        raise Hint(f"max_real_part(undamped(rotor), 20) = {got:.2e}: without damping every eigenvalue is imaginary")
    return f"{got:.1e} without damping: gyroscopic coupling alone neither adds nor removes energy."
