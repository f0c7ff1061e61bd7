"""Shared fixtures: the paper's rotor and small closed-form rotors."""

import os

# the matrices here are small (tens to a few hundred rows): threaded BLAS only fights over the cores
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import matplotlib  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import settings  # noqa: E402

# CI runs one fixed set of examples (no luck); local runs stay random and find new cases.
# The per-test settings (max_examples, health checks) stay as each test states them.
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
    settings.load_profile("ci")

matplotlib.use("Agg")
os.environ.setdefault("MPLBACKEND", "Agg")

import ritzedu as rz  # noqa: E402


@pytest.fixture(scope="session")
def lee2002():
    return rz.load("lee2002")


@pytest.fixture(scope="session")
def lee_system(lee2002):
    return rz.assemble(lee2002, "free-free-eb", 10)


@pytest.fixture(scope="session")
def lee_campbell(lee_system):
    return rz.campbell(lee_system, max_speed=50.0, count=201)


def rigid_rotor(k=1e-3, mu=1.0, r_polar=0.3, r_trans=0.2, c=0.0, radius=0.025):
    """A uniform shaft with a centre disk on two isotropic bearings at the ends.

    Soft bearings (k << the first flexible stiffness, about 500) make the rotor
    move as a rigid body, for which closed forms exist (see rigid_closed_form).
    """
    shaft = rz.Shaft(kappa_prime=2.0 * (10 / 9) / (1.3 * radius**2), radius=radius)
    disks = (rz.Disk(0.5, mu, r_polar, r_trans),)
    bearings = (rz.Bearing(0.0, "isotropic", {"k": k, "c": c}), rz.Bearing(1.0, "isotropic", {"k": k, "c": c}))
    return rz.Rotor(shaft, disks, bearings, name="rigid")


def rigid_closed_form(rotor, speed):
    """Rigid-body whirl frequencies of ``rigid_rotor`` (undamped), from Newton-Euler.

    Translation: m w^2 = 2k. Conical: I_t w^2 - I_p Omega w - k_theta = 0 with
    k_theta = 2 k (1/2)^2; forward root w_f > 0, backward root w_b = |negative root|.
    I_t and I_p about the centre: shaft (1/12 + r^2/4, r^2/2) plus the disk (mu r_T^2, mu r_L^2).
    """
    r = rotor.shaft.radius
    d = rotor.disks[0]
    k = rotor.bearings[0].params["k"]
    m = 1.0 + d.mass_ratio
    it = 1.0 / 12.0 + r**2 / 4.0 + d.mass_ratio * d.transverse_gyration**2
    ip = r**2 / 2.0 + d.mass_ratio * d.polar_gyration**2
    kt = 2.0 * k * 0.25
    disc = np.sqrt((ip * speed) ** 2 + 4.0 * it * kt)
    return {
        "translation": np.sqrt(2.0 * k / m),
        "forward": (ip * speed + disc) / (2.0 * it),
        "backward": (-ip * speed + disc) / (2.0 * it),
        "I_t": it, "I_p": ip, "k_theta": kt, "m": m, "k": k,
    }


@pytest.fixture(scope="module")
def single_blas_thread():
    """Kept for the tests that ask for it: the environment above already pins BLAS to one thread
    (threadpoolctl, when installed, also pins a BLAS loaded before this file)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        yield
        return
    with threadpool_limits(1):
        yield


# Tests that take more than a few seconds each, marked ``slow`` here in one place so that
# ``python -m pytest -m "not slow"`` is a quick loop (about a minute) while plain
# ``python -m pytest`` still runs everything. Keys are test files; values are test-name
# prefixes (``"*"``: the whole file).
SLOW = {
    "test_lessons.py": ("test_runs_top_to_bottom", "test_self_checks"),
    "test_browser.py": ("*",),
    "test_properties.py": ("test_bi_orthonormality_for_any_rotor",
                           "test_undamped_conservative_rotors_have_imaginary_eigenvalues"),
    "test_estimate.py": ("test_estimate_bounds_the_true_error_for_every_family_and_size",
                         "test_estimate_is_never_below_the_true_error",
                         "test_reference_agrees_with_the_finite_element_model"),
    "test_estimate_random.py": ("test_random_rotors_every_family", "test_three_disks_three_bearings"),
    "test_accuracy_default.py": ("test_disk_at_a_shaft_end_the_issue_cases",),
    "test_cli_converge.py": ("test_converge_fem_bad_elements", "test_converge_with_fem_and_estimates"),
    "test_plugin_journal.py": ("*",),
    "test_plugin_chebyshev.py": ("*",),
    "test_eigen.py": ("test_lee2002_rezoning_has_converged_by_n10",),
    "test_rezoning.py": ("test_one_assembly_matches_separate_assemblies",),
    "test_cli.py": ("test_console_script_and_module_entry_point",),
    "test_analysis_core.py": ("test_campbell_memory_is_per_speed",),
}


# The files that take longest (minutes each on a 2-core machine). The suite runs on every core with one
# file per worker (pyproject: -n auto --dist loadfile), and a worker takes files in collection order:
# these go first, so that the run does not end with one long file on one core while the others idle.
LONGEST_FIRST = ("test_nbgrader_course.py", "test_ross_validation.py", "test_rotor_modes.py", "test_shear_rigid.py", "test_lesson_exercises.py",
                 "test_estimate.py", "test_lessons.py", "test_docs.py", "test_sections.py", "test_estimate_random.py",
                 "test_station_sensitivity.py", "test_inputs_silent_answers.py", "test_widgets_more.py",
                 "test_grading_06_10.py", "test_course_release.py", "test_grading_11_15.py", "test_grading_01_05.py")


def pytest_collection_modifyitems(config, items):
    for item in items:
        prefixes = SLOW.get(item.path.name, ())
        if "*" in prefixes or item.name.startswith(tuple(prefixes)):
            item.add_marker(pytest.mark.slow)
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: the order within a file stays
