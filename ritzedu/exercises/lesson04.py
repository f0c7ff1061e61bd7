"""Checks of lesson 04 (state space and the eigenproblems, Eqs. 23-28): the student's functions, other inputs."""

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
    """zeta for the lesson's mode 3 (ritzedu's own damping ratio) and for eigenvalues the check picks."""
    result, _ = _paper_modes()
    cases = [(result.eigenvalues[2], result.damping_ratios[2])]
    # zeta = -cos(arg lambda): the angle of the eigenvalue from the imaginary axis, another route
    cases += [(lam, -np.cos(np.angle(lam))) for lam in (-0.3 + 4.0j, -2.0 + 0.5j, 0.01 + 7.0j)]
    for lam, want in cases:
        close(call(damping_ratio, lam, name="damping_ratio"), want, f"damping_ratio({lam:.4g})", rtol=1e-10)
    return f"mode 3 has zeta = {float(damping_ratio(result.eigenvalues[2])):.4f}; an unstable root gives zeta < 0."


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
    want = np.einsum("ij,ik,kl->jl", A, W, B)
    close(call(s_products, A, B, W, name="s_products"), want,
          "s_products on vectors and a matrix the check picks (a plain transpose, no complex conjugate)",
          rtol=1e-10, atol=1e-12)
    return "the left vectors are scaled so that Phi~_j^T S Phi_k = delta_jk (Eq. 28)."


@exercise(3)
def ex3(undamped, max_real_part):
    """undamped(rotor) drops only the bearing damping; max_real_part on two rotors and speeds; zero without damping."""
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    for rotor in (lesson_rotor(), second_rotor()):
        quiet = call(undamped, rotor, name="undamped")
        for b, b0 in zip(quiet.bearings, rotor.bearings):
            require(float(b.params["cyy"]) == 0 and float(b.params["czz"]) == 0,
                    f"undamped(rotor) keeps cyy = {b.params['cyy']}, czz = {b.params['czz']} at x = {b.x}")
            require(all(float(b.params[k]) == float(b0.params[k]) for k in ("kyy", "kzz", "kyz", "kzy")),
                    "undamped(rotor) should change the damping only, not the stiffness")
    for rotor, speed, which in ((lesson_rotor(), 20.0, "the lesson's rotor"), (second_rotor(), 9.0, "a second rotor")):
        result = modal(assemble(rotor, "free-free-eb", 10), speed=speed)
        # |Re lambda| / |lambda| = |cos(arg lambda)|: the largest damping ratio in magnitude
        want = np.abs(np.cos(np.angle(result.all_eigenvalues))).max()
        close(call(max_real_part, rotor, speed, name="max_real_part"), want,
              f"max_real_part on {which} at speed {speed} (the prompt fixes free-free-eb, N = 10, all modes)",
              rtol=1e-6)
    got = float(call(max_real_part, undamped(lesson_rotor()), 20.0, name="max_real_part"))
    if not got < 1e-8:
        raise Hint(f"max_real_part(undamped(rotor), 20) = {got:.2e}: without damping every eigenvalue is imaginary")
    return f"{got:.1e} without damping: gyroscopic coupling alone neither adds nor removes energy."
