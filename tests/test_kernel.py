"""The fused numba kernel against the numpy reference pipeline (its oracle).

simulate_numpy is the straightforward vectorised transcription of SPEC.md (itself checked
by finite differences, conservation laws and analytic cases elsewhere); the kernel is a
separate per-sample transcription on scalar components. They must agree to roundoff on
every output, for the paper's case and for random cells (N = 3..6, yawed and offset
bases, centre of mass anywhere, full inertia, both orientation paths, friction on/off).
"""
from __future__ import annotations

import numpy as np
import pytest
from cells import cell_dict, make_cell, positioner, square_cell_dict
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import wingalign
from wingalign.core import kernel
from wingalign.model.errors import InputError
from wingalign.core.rotations import euler313_to_matrix
from wingalign.core.simulate import simulate, simulate_numpy

RTOL = 1e-12

RUN_FIELDS = ("t", "U", "joint", "velocity", "acceleration", "force", "torque", "contact_force", "contact_force_wing", "wrench")
MOTION_FIELDS = ("t", "U", "Ud", "Udd", "X", "Xd", "Xdd", "R", "omega", "omegad")


def _rel_err(a, b, scale=None):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    s = np.abs(b).max() if scale is None else scale
    return np.abs(a - b).max() / max(s, 1e-300)


def _friction_unambiguous(run):
    """Samples where no joint speed sits in the band where sign(v) is roundoff-decided
    (0 < |v| < 1e-9 m/s): there the Coulomb term may legitimately flip between engines."""
    v = run.velocity
    return np.all((np.abs(v) > 1e-9) | (v == 0.0), axis=(1, 2))


def _euler_roundoff_bound(ref, margin=2):
    """(T,) rad: how far the Euler angles of two rotation matrices equal to roundoff may
    lie apart. Near theta = 0 only phi + psi is defined: an error of ~1e-16 in R moves phi
    and psi by ~1e-16 / |sin theta|. Bounded with a margin (1e-14 / |sin theta|) and taken
    as the worst over `margin` neighbours each side (Ud, Udd are central differences of
    differences)."""
    d = 1e-14 / np.maximum(np.abs(np.sin(ref.U[:, 4])), 1e-300)
    out = d.copy()
    for s in range(1, margin + 1):
        out[s:] = np.maximum(out[s:], d[:-s])
        out[:-s] = np.maximum(out[:-s], d[s:])
    return out


def _assert_geodesic_euler_agree(k, ref, rtol):
    """The Euler output of a geodesic path: it names the same rotation everywhere and
    equals the reference up to the angles' own conditioning (numerical derivatives for
    Ud, Udd: divided by dt and dt^2)."""
    # as well as the reference's own angles do (at an exact singularity, st < 1e-12, the
    # angles reproduce R only to ~1e-12 whatever the engine)
    own = np.abs(euler313_to_matrix(ref.U[:, 3:]) - ref.motion.R).max()
    assert np.abs(euler313_to_matrix(k.U[:, 3:]) - ref.motion.R).max() <= own + 1e-13
    delta = _euler_roundoff_bound(ref)[:, None]
    dt = ref.t[1] - ref.t[0] if len(ref.t) > 1 else 1.0
    for name, amp in (("U", 1.0), ("Ud", 2.0 / dt), ("Udd", 4.0 / dt**2)):
        a, b = getattr(k.motion, name), getattr(ref.motion, name)
        assert _rel_err(a[:, :3], b[:, :3]) <= rtol, name
        tol = rtol * np.abs(b[:, 3:]).max() + amp * delta
        assert np.all(np.abs(a[:, 3:] - b[:, 3:]) <= tol), ("euler " + name, (np.abs(a[:, 3:] - b[:, 3:]) / tol).max())
    assert k.U is k.motion.U


def assert_runs_agree(k, ref, rtol=RTOL):
    """Every output of the kernel's Run equals the reference's to rtol of its scale."""
    ok = _friction_unambiguous(ref)
    geodesic = ref.cell.move.path == "geodesic"
    for name in RUN_FIELDS:
        if geodesic and name == "U":
            continue  # checked by _assert_geodesic_euler_agree
        a, b = getattr(k, name), getattr(ref, name)
        if name in ("force", "torque"):
            a, b = a[ok], b[ok]
        assert _rel_err(a, b) <= rtol, (name, _rel_err(a, b))
    if geodesic:
        _assert_geodesic_euler_agree(k, ref, rtol)
    # displacement is a difference of joint values: its roundoff scales with |joint|
    assert _rel_err(k.displacement, ref.displacement, np.abs(ref.joint).max()) <= rtol
    assert np.all(k.displacement[0] == 0.0)
    # the internal part of W+ P is zero up to roundoff in both (3N - 6 null directions)
    fscale = np.abs(ref.contact_force_wing).max()
    assert k.internal_force.shape == ref.internal_force.shape
    assert k.internal_force.max() <= 1e-12 * fscale * ref.joint.shape[1]
    for name in MOTION_FIELDS:
        if geodesic and name in ("U", "Ud", "Udd"):
            continue
        a, b = getattr(k.motion, name), getattr(ref.motion, name)
        assert _rel_err(a, b) <= rtol, ("motion." + name, _rel_err(a, b))
    assert k.distribution == ref.distribution == "min-norm"
    assert k.cell is ref.cell


@pytest.fixture(scope="module")
def paper():
    return wingalign.load_cell(None)


@pytest.mark.parametrize("parallel", [False, True])
def test_paper_case_1khz_matches_numpy(paper, parallel):
    ref = simulate_numpy(paper, 1000.0)
    k = kernel.run_kernel(paper, 1000.0, parallel=parallel)
    assert k.joint.shape == (20001, 3, 3)
    assert_runs_agree(k, ref)
    assert k.engine == "numba" and k.friction is True


@pytest.mark.parametrize("path", ["euler313", "geodesic"])
@pytest.mark.parametrize("friction", [True, False])
def test_paper_case_paths_and_friction(paper, path, friction):
    cell = paper.with_move(path=path)
    assert_runs_agree(kernel.run_kernel(cell, 200.0, friction=friction), simulate_numpy(cell, 200.0, friction=friction))


def test_friction_switch_changes_forces(paper):
    """Friction on/off must reach the kernel (the check can fail): rails with mu = 0.02."""
    on = kernel.run_kernel(paper, 50.0, friction=True)
    off = kernel.run_kernel(paper, 50.0, friction=False)
    assert np.abs(on.force - off.force).max() > 1.0
    # at both ends the axes stand still: sign(0) = 0, no friction
    np.testing.assert_array_equal(on.force[[0, -1]], off.force[[0, -1]])


def test_square_cell_yawed_bases():
    cell = make_cell(square_cell_dict(com_mm=(120.0, -80.0, 300.0), duration=4.0, rate=50.0))
    assert_runs_agree(kernel.run_kernel(cell), simulate_numpy(cell))


# ---------------------------------------------------------------------------
# Random cells
# ---------------------------------------------------------------------------


def _rotation(a, b, c):
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    Rz = np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    Ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    Rx = np.array([[1, 0, 0], [0, cc, -sc], [0, sc, cc]])
    return Rz @ Ry @ Rx


@st.composite
def random_cells(draw):
    """A random valid cell: N in 3..6, attachments spread on a wing-sized footprint,
    yawed and offset bases, com anywhere, full 3x3 inertia of a real box, random move."""
    N = draw(st.integers(3, 6))
    fl = lambda lo, hi: st.floats(lo, hi, allow_nan=False, allow_infinity=False)  # noqa: E731
    P = []
    for i in range(N):
        ang = 2 * np.pi * i / N + draw(fl(-0.4, 0.4))
        rad = draw(fl(800.0, 3000.0))
        attach = (rad * np.cos(ang), rad * np.sin(ang), draw(fl(500.0, 1500.0)))
        P.append(
            positioner(
                f"A{i}",
                attach,
                origin_mm=(draw(fl(-2000.0, 2000.0)), draw(fl(-2000.0, 2000.0)), draw(fl(-100.0, 100.0))),
                yaw_deg=draw(fl(-180.0, 180.0)),
                masses_kg=(draw(fl(20.0, 300.0)), draw(fl(20.0, 300.0)), draw(fl(5.0, 80.0))),
                lead_mm=(draw(fl(2.0, 20.0)), draw(fl(2.0, 20.0)), draw(fl(2.0, 20.0))),
                reduction=(draw(fl(0.05, 1.0)), draw(fl(0.05, 1.0)), draw(fl(0.01, 1.0))),
                rotor_inertia_kg_mm2=(draw(fl(0.0, 500.0)), draw(fl(0.0, 500.0)), draw(fl(0.0, 500.0))),
                friction=(draw(fl(0.0, 0.1)), draw(fl(0.0, 0.1)), draw(fl(0.0, 0.1))),
            )
        )
    mass = draw(fl(50.0, 3000.0))
    dims = np.array([draw(fl(1.0, 10.0)), draw(fl(0.5, 6.0)), draw(fl(0.05, 1.0))])
    principal = mass / 12.0 * np.array([dims[1] ** 2 + dims[2] ** 2, dims[0] ** 2 + dims[2] ** 2, dims[0] ** 2 + dims[1] ** 2])
    Q = _rotation(draw(fl(-3.0, 3.0)), draw(fl(-1.5, 1.5)), draw(fl(-3.0, 3.0)))
    inertia = Q @ np.diag(principal) @ Q.T
    inertia = 0.5 * (inertia + inertia.T)
    com = (draw(fl(-500.0, 500.0)), draw(fl(-500.0, 500.0)), draw(fl(-300.0, 800.0)))
    start = [draw(fl(-80.0, 80.0)) for _ in range(3)] + [draw(fl(-0.5, 0.5)), draw(fl(-0.3, 0.3)), draw(fl(-0.5, 0.5))]
    target = [draw(fl(-80.0, 80.0)) for _ in range(3)] + [draw(fl(-0.5, 0.5)), draw(fl(-0.3, 0.3)), draw(fl(-0.5, 0.5))]
    d = cell_dict(
        P,
        gravity=draw(fl(0.0, 12.0)),
        mass_kg=mass,
        inertia=inertia.tolist(),
        com_mm=com,
        start=start,
        target=target,
        duration=draw(fl(0.5, 30.0)),
        rate=draw(fl(5.0, 40.0)),
        path=draw(st.sampled_from(["euler313", "geodesic"])),
    )
    return make_cell(d), draw(st.booleans())


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_cells())
def test_random_cells_match_numpy(case):
    cell, friction = case
    ref = simulate_numpy(cell, friction=friction)
    assert_runs_agree(kernel.run_kernel(cell, friction=friction, parallel=False), ref)
    assert_runs_agree(kernel.run_kernel(cell, friction=friction, parallel=True), ref)


# ---------------------------------------------------------------------------
# simulate() engine selection
# ---------------------------------------------------------------------------


def test_simulate_uses_kernel_by_default(paper):
    run = simulate(paper)
    assert run.engine == "numba"
    ref = simulate(paper, engine="numpy")
    assert ref.engine != "numba"
    assert_runs_agree(run, ref)


def test_simulate_auto_engine_picks_by_size(paper):
    """engine="auto" (what the commands use): the numpy pipeline up to AUTO_NUMPY_MAX
    positioner-samples, the kernel above; the same Run either way."""
    from wingalign.core.simulate import AUTO_NUMPY_MAX, pick_engine

    kernel.run_kernel(paper)  # by size only: a loaded kernel changes nothing
    small = simulate(paper, engine="auto")  # 2,001 samples x 3 at the cell's 100 Hz
    assert paper.move.samples * paper.n <= AUTO_NUMPY_MAX
    assert small.engine == "numpy" == pick_engine(paper)
    assert_runs_agree(simulate(paper, engine="numba"), small)
    rate = (AUTO_NUMPY_MAX // paper.n + 10) / paper.move.duration  # just over the threshold
    assert pick_engine(paper, rate) == "numba"
    big = simulate(paper, rate, engine="auto")
    assert big.engine == "numba" and len(big.t) * paper.n > AUTO_NUMPY_MAX
    assert_runs_agree(big, simulate_numpy(paper, rate))
    edge = AUTO_NUMPY_MAX // paper.n - 1  # samples - 1 at the threshold itself: numpy
    assert pick_engine(paper, edge / paper.move.duration) == "numpy"


def test_commands_run_no_kernel_for_small_moves(tmp_path):
    """A fresh ``wingalign simulate`` of the paper's move (2,001 samples) loads no numba."""
    import subprocess
    import sys

    code = ("import sys; from wingalign.cli import main; sys.argv = ['wingalign', 'simulate', '--no-figures', '--out', sys.argv[1]]\n"
            "try:\n    main()\nexcept SystemExit:\n    pass\nprint('numba' in sys.modules)")
    p = subprocess.run([sys.executable, "-c", code, str(tmp_path / "out")], capture_output=True, text=True, timeout=300)
    assert p.stdout.strip().splitlines()[-1] == "False", p.stdout + p.stderr
    assert (tmp_path / "out" / "summary.json").is_file()


def test_simulate_rejects_unknown_engine(paper):
    with pytest.raises(ValueError, match="engine.*'fortran'"):
        simulate(paper, engine="fortran")


def test_kernel_rejects_bad_rate(paper):
    with pytest.raises(ValueError, match="rate"):
        kernel.run_kernel(paper, 0.0)


def test_single_sample_move(paper):
    """duration x rate rounding to 0 gives one sample (t = 0): both engines agree."""
    cell = paper.with_move(duration=0.01)
    assert_runs_agree(kernel.run_kernel(cell, 10.0), simulate_numpy(cell, 10.0))


# ---------------------------------------------------------------------------
# Many moves
# ---------------------------------------------------------------------------


def _random_moves(rng, M):
    starts = np.concatenate([rng.uniform(-0.08, 0.08, (M, 3)), rng.uniform(-0.05, 0.05, (M, 3))], axis=1)
    targets = np.concatenate([rng.uniform(-0.08, 0.08, (M, 3)), rng.uniform(-0.05, 0.05, (M, 3))], axis=1)
    return starts, targets, rng.uniform(2.0, 30.0, M)


@pytest.mark.parametrize("path", ["euler313", "geodesic"])
@pytest.mark.parametrize("parallel", [False, True])
def test_simulate_many_matches_numpy_move_by_move(path, parallel):
    cell = make_cell(square_cell_dict(com_mm=(50.0, 40.0, 200.0)))
    rng = np.random.default_rng(7)
    M, T = 12, 41
    starts, targets, durations = _random_moves(rng, M)
    batch = kernel.simulate_many(cell, starts, targets, durations, T, path=path, outputs=kernel.BATCH_OUTPUTS, parallel=parallel)
    assert batch.torque.shape == (M, T, cell.n, 3)
    for m in range(M):
        c = cell.with_move(start=starts[m], target=targets[m], duration=durations[m], rate=(T - 1) / durations[m], path=path)
        ref = simulate_numpy(c)
        assert ref.t.shape == (T,)
        assert _rel_err(batch.t[m], ref.t) <= RTOL
        ok = _friction_unambiguous(ref)
        for name in ("joint", "velocity", "acceleration", "force", "torque", "contact_force"):
            a, b = getattr(batch, name)[m], getattr(ref, name)
            if name in ("force", "torque"):
                a, b = a[ok], b[ok]
            assert _rel_err(a, b) <= RTOL, (m, name, _rel_err(a, b))
        assert _rel_err(batch.displacement[m], ref.displacement, np.abs(ref.joint).max()) <= RTOL


def test_simulate_many_outputs_subset():
    cell = make_cell(cell_dict())
    rng = np.random.default_rng(1)
    starts, targets, durations = _random_moves(rng, 5)
    full = kernel.simulate_many(cell, starts, targets, durations, 21, outputs=kernel.BATCH_OUTPUTS)
    sub = kernel.simulate_many(cell, starts, targets, durations, 21, outputs=("torque",))
    assert sub.joint is None and sub.force is None and sub.contact_force is None
    np.testing.assert_array_equal(sub.torque, full.torque)
    empty = kernel.simulate_many(cell, starts[:0], targets[:0], durations[:0], 21)
    assert empty.torque.shape == (0, 21, 3, 3)


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(starts=np.zeros((4, 5))), r"starts must have shape \(M, 6\)"),
        (dict(targets=np.zeros((3, 6))), "targets must have shape"),
        (dict(durations=np.ones(3)), "durations must have shape"),
        (dict(durations=np.array([1.0, -2.0, 1.0, 1.0])), r"durations\[1\] = -2.0"),
        (dict(starts=np.array([[0, 0, np.nan, 0, 0, 0]] + [[0] * 6] * 3, float)), r"starts\[0, 2\] = nan"),
        (dict(samples=1), "samples = 1"),
        (dict(samples=2.5), "samples = 2.5"),
        (dict(outputs=("torque", "jerk")), "jerk"),
        (dict(path="spline"), "path = 'spline'"),
    ],
)
def test_simulate_many_bad_input(change, match):
    cell = make_cell(cell_dict())
    args = dict(starts=np.zeros((4, 6)), targets=np.full((4, 6), 0.01), durations=np.ones(4), samples=11)
    args.update(change)
    with pytest.raises(InputError, match=match):
        kernel.simulate_many(cell, **args)
