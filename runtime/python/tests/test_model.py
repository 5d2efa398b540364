"""The generated functions through the bindings: bit for bit against `flexarm eval`, batches
equal to their states one by one, the physics the matrices must satisfy, and the errors."""

import json
import zlib

import numpy as np
import pytest

import flexarm

MODELS = flexarm.models()


def random_state(model, rng, scale=0.5):
    """A state with every coordinate moved: angles in ±scale rad, modes in ±scale/10."""
    zeta = rng.uniform(-scale, scale, model.dof)
    zeta_dot = rng.uniform(-scale, scale, model.dof)
    modal = model.stiffness > 0
    zeta[modal] *= 0.1
    return zeta, zeta_dot


def evaluate(cli, model, zeta, zeta_dot, payload):
    """`flexarm eval` at the state (repr is Python's shortest round trip: exact)."""
    text = lambda v: ",".join(repr(float(x)) for x in v)
    done = cli(
        "eval",
        "--model",
        model.name,
        "--zeta",
        text(zeta),
        "--zeta-dot",
        text(zeta_dot),
        "--payload",
        repr(payload),
    )
    return json.loads(done.stdout)


def test_models_are_the_model_files(root):
    assert sorted(MODELS) == sorted(p.stem for p in (root / "models").glob("*.toml"))


@pytest.mark.parametrize("name", MODELS)
def test_bindings_equal_flexarm_eval_bit_for_bit(cli, name):
    model = flexarm.Model(name)
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    zeta, zeta_dot = random_state(model, rng)
    payload = 2.75
    ev = evaluate(cli, model, zeta, zeta_dot, payload)
    assert model.coordinates == ev["coordinates"]
    assert model.dof == len(ev["coordinates"])
    assert np.array_equal(model.stiffness, np.diag(ev["K"]))
    assert model.link_lengths == ev["link_lengths"]
    m0, cm = model.mass_matrix(zeta)
    h0, ch = model.coriolis_matrix(zeta, zeta_dot)
    exact = {
        "M0": m0,
        "Cm": cm,
        "H0": h0,
        "CH": ch,
        "M": model.mass_matrix(zeta, payload=payload),
        "H": model.coriolis_matrix(zeta, zeta_dot, payload=payload),
        "payload_position": model.payload_position(zeta),
        "payload_jacobian": model.payload_jacobian(zeta),
    }
    for key, value in exact.items():
        expected = np.array(ev[key])
        assert value.shape == expected.shape, key
        assert np.array_equal(value, expected), f"{name}: {key} differs from flexarm eval"


@pytest.mark.parametrize("name", MODELS)
def test_a_batch_equals_its_states_one_by_one(name):
    model = flexarm.Model(name)
    rng = np.random.default_rng(7)
    states = [random_state(model, rng) for _ in range(5)]
    zeta = np.array([s[0] for s in states])
    zeta_dot = np.array([s[1] for s in states])
    tau = rng.uniform(-1, 1, (5, model.joints))
    calls = {
        "mass_matrix": lambda z, zd, t: model.mass_matrix(z, payload=1.5),
        "mass_matrix split": lambda z, zd, t: np.stack(model.mass_matrix(z)),
        "coriolis_matrix": lambda z, zd, t: model.coriolis_matrix(z, zd, payload=1.5),
        "coriolis_forces": lambda z, zd, t: np.stack(model.coriolis_forces(z, zd)),
        "mass_matrix_partials": lambda z, zd, t: model.mass_matrix_partials(z, payload=0.5),
        "payload_position": lambda z, zd, t: model.payload_position(z),
        "payload_jacobian": lambda z, zd, t: model.payload_jacobian(z),
        "forward_dynamics": lambda z, zd, t: model.forward_dynamics(z, zd, t, 1.5),
    }
    for what, call in calls.items():
        batch = call(zeta, zeta_dot, tau)
        one_by_one = [call(zeta[s], zeta_dot[s], tau[s]) for s in range(5)]
        if what.endswith("split") or what == "coriolis_forces":
            batch = np.moveaxis(batch, 0, 1)
        assert np.array_equal(batch, np.stack(one_by_one)), what
    js = model.joint_space(zeta, 1.5, zeta_dot)
    for s in range(5):
        single = model.joint_space(zeta[s], 1.5, zeta_dot[s])
        for key, value in single.items():
            assert np.array_equal(js[key][s], value), key
    empty = model.mass_matrix(np.zeros((0, model.dof)), payload=1.0)
    assert empty.shape == (0, model.dof, model.dof)
    nv = model.dof - model.base
    none = model.joint_space(np.zeros((0, model.dof)), 1.0)
    assert none["m_star"].shape == (0, nv, nv)
    assert set(none) == set(js)


@pytest.mark.parametrize("name", MODELS)
def test_the_matrices_obey_their_definitions(name):
    model = flexarm.Model(name)
    rng = np.random.default_rng(11)
    zeta, zeta_dot = random_state(model, rng)
    m0, cm = model.mass_matrix(zeta)
    # M = M0 + m·Cm exactly as the library sums it, and Cm = J_pᵀ J_p (a point mass).
    assert np.array_equal(model.mass_matrix(zeta, payload=3.0), m0 + 3.0 * cm)
    jp = model.payload_jacobian(zeta)
    assert np.allclose(cm, jp.T @ jp, rtol=1e-12, atol=1e-12 * np.abs(cm).max())
    # H·ζ̇ is the Coriolis force vector.
    h = model.coriolis_matrix(zeta, zeta_dot, payload=3.0)
    f = model.coriolis_forces(zeta, zeta_dot, payload=3.0)
    assert np.allclose(f, h @ zeta_dot, rtol=1e-12, atol=1e-12 * np.abs(f).max())
    # ∂M/∂ζₖ against central differences of M.
    d = model.mass_matrix_partials(zeta, payload=3.0)
    step = 1e-6
    for k in range(model.dof):
        e = np.zeros(model.dof)
        e[k] = step
        fd = (model.mass_matrix(zeta + e, payload=3.0) - model.mass_matrix(zeta - e, payload=3.0)) / (2 * step)
        assert np.allclose(d[k], fd, rtol=1e-6, atol=1e-7 * max(1.0, np.abs(d).max())), k
    # The Christoffel form: Ṁ − 2H is skew-symmetric.
    mdot = np.tensordot(zeta_dot, d, axes=1)
    s = mdot - 2 * h
    assert np.allclose(s, -s.T, atol=1e-11 * max(1.0, np.abs(mdot).max()))


@pytest.mark.parametrize("name", MODELS)
def test_forward_dynamics_solves_the_equations_of_motion(name):
    model = flexarm.Model(name)
    rng = np.random.default_rng(3)
    zeta, zeta_dot = random_state(model, rng)
    tau = rng.uniform(-2, 2, model.joints)
    acc = model.forward_dynamics(zeta, zeta_dot, tau, 2.0)
    q = np.zeros(model.dof)
    q[model.base : model.base + model.joints] = tau
    m = model.mass_matrix(zeta, payload=2.0)
    residual = m @ acc + model.coriolis_forces(zeta, zeta_dot, payload=2.0) + model.stiffness * zeta - q
    assert np.abs(residual).max() < 1e-10 * max(1.0, np.abs(m @ acc).max())


@pytest.mark.parametrize("name", MODELS)
def test_joint_space_is_the_base_eliminated_model(name):
    model = flexarm.Model(name)
    rng = np.random.default_rng(5)
    zeta, zeta_dot = random_state(model, rng)
    js = model.joint_space(zeta, 1.0, zeta_dot)
    m = model.mass_matrix(zeta, payload=1.0)
    b = model.base
    m_star = m[b:, b:] - m[b:, :b] @ np.linalg.solve(m[:b, :b], m[:b, b:]) if b else m
    assert np.allclose(js["m_star"], m_star, rtol=1e-12, atol=1e-12 * np.abs(m_star).max())
    if model.modes == 0:
        assert "mu" not in js
        return
    nr, nf = model.joints, model.modes
    # N̄ = M*(θ, q = 0)⁻¹, computed here from the full M at q = 0.
    z0 = zeta.copy()
    z0[b + nr :] = 0.0
    m0 = model.mass_matrix(z0, payload=1.0)
    ms0 = m0[b:, b:] - m0[b:, :b] @ np.linalg.solve(m0[:b, :b], m0[:b, b:]) if b else m0
    n = np.linalg.inv(ms0)
    for key, block in [("n_rr", n[:nr, :nr]), ("n_rf", n[:nr, nr:]), ("n_fr", n[nr:, :nr]), ("n_ff", n[nr:, nr:])]:
        assert np.allclose(js[key], block, rtol=1e-9, atol=1e-9 * np.abs(n).max()), key
    assert np.allclose(js["m_rr"], ms0[:nr, :nr], rtol=1e-12)
    k = model.stiffness[b + nr :]
    assert js["mu"] == 1.0 / np.sqrt(k.min())
    a_f = js["a_f"]
    assert np.array_equal(a_f[:nf, nf:], np.eye(nf)) and not a_f[:nf, :nf].any()
    assert np.allclose(a_f[nf:, :nf], -js["n_ff"] @ js["k_tilde"], rtol=1e-14)
    assert np.array_equal(js["b_f"][nf:], js["n_fr"])


@pytest.mark.parametrize("name", MODELS)
def test_deflection_is_what_flexarm_eval_reports(cli, name):
    """eval's peak is the best of 65 stations, refined by a parabola through its neighbours."""
    model = flexarm.Model(name)
    zeta, zeta_dot = random_state(model, np.random.default_rng(zlib.crc32(name.encode()) + 1))
    ev = evaluate(cli, model, zeta, zeta_dot, 1.0)
    flexible = [link for link, modes in enumerate(model.modes_per_link) if modes > 0]
    assert [p["link"] for p in ev["link_deflection"]] == flexible
    for peak in ev["link_deflection"]:
        link, length = peak["link"], model.link_lengths[peak["link"]]
        dx = length / 64
        stations = np.arange(65) * dx
        w = model.deflection(zeta, link, stations)
        best = int(np.argmax(np.abs(w)))
        assert abs(peak["deflection"]) >= abs(w[best])
        assert abs(peak["deflection"]) - abs(w[best]) <= 1e-3 * abs(peak["deflection"])
        assert abs(peak["x"] - stations[best]) <= dx / 2
        assert np.isclose(model.deflection(zeta, link, peak["x"]), peak["deflection"], rtol=1e-4)
        assert peak["ratio"] == abs(peak["deflection"]) / length
        batch = model.deflection(np.stack([zeta, 2 * zeta]), link, stations)
        assert batch.shape == (2, 65) and np.array_equal(batch[0], w)


def test_mode_shapes_meet_their_boundary_conditions_and_are_orthogonal(root):
    """Each mode at its link's ends, and ∫φᵢφⱼ dx = l·δᵢⱼ by Gauss–Legendre quadrature here."""
    tomllib = pytest.importorskip("tomllib", reason="tomllib needs Python 3.11")
    nodes, weights = np.polynomial.legendre.leggauss(48)
    checked = set()
    for name in MODELS:
        model = flexarm.Model(name)
        links = tomllib.loads((root / "models" / f"{name}.toml").read_text())["links"]
        first = 0
        for link, modes in enumerate(model.modes_per_link):
            length, boundary = model.link_lengths[link], links[link]["boundary"]
            if modes == 0:
                continue
            x = 0.5 * length * (nodes + 1)
            phi = np.array([model.mode_shape(first + j, x) for j in range(modes)])
            gram = (phi * weights) @ phi.T * (0.5 * length)
            # A tip-tangent clamped-free link (the default with a successor) carries the
            # tip-loaded cantilever's shapes, orthogonal only with the tip body's terms
            # (docs/model.md §1.8): there ∫φᵢ² = l alone holds.
            loaded = (
                boundary == "clamped-free"
                and link + 1 < len(links)
                and links[link].get("next_frame", "tip-tangent") == "tip-tangent"
            )
            want = np.diag(np.diag(gram)) if loaded else gram
            assert np.allclose(want, length * np.eye(modes), atol=1e-10 * length), (name, link)
            h = 1e-4 * length
            for j in range(first, first + modes):
                at = lambda p: float(model.mode_shape(j, p))
                assert at(0.0) == pytest.approx(0.0, abs=1e-12), (name, j)
                second = lambda p, s: (at(p) - 2 * at(p + s) + at(p + 2 * s)) / h**2
                grid = np.linspace(0.0, length, 201)
                on_grid = model.mode_shape(j, grid)
                steepest = np.abs(np.diff(on_grid)).max() / (grid[1] - grid[0])
                bending = np.abs(np.diff(on_grid, 2)).max() / (grid[1] - grid[0]) ** 2
                if boundary == "clamped-free":
                    assert abs(at(h) - at(0.0)) / h < 1e-2 * steepest, "zero slope at the clamp"
                    # A loaded tip carries the successor's moment; tests/tests/deflection.rs
                    # checks those shapes against the loaded tip conditions.
                    if not loaded:
                        assert abs(second(length, -h)) < 1e-2 * bending, "no moment at the tip"
                elif boundary == "pinned-pinned":
                    assert at(length) == pytest.approx(0.0, abs=1e-12)
                    assert abs(second(0.0, h)) < 1e-2 * bending, "no moment at the pins"
                    assert abs(second(length, -h)) < 1e-2 * bending, "no moment at the pins"
                checked.add(boundary)
            first += modes
    assert checked == {"clamped-free", "pinned-pinned"}
    with pytest.raises(ValueError, match=r"x: positions along link 1 in m, within \[0, 1.2\] \(its length\), got 2"):
        flexarm.Model("chain3").deflection(np.zeros(12), 1, [2.0])
    with pytest.raises(ValueError, match="link: model chain3 has links 0 to 2, got 3; its flexible links: 0, 1, 2"):
        flexarm.Model("chain3").deflection(np.zeros(12), 3, [0.0])
    with pytest.raises(ValueError, match="link: link 0 of model chain4 is rigid"):
        flexarm.Model("chain4").deflection(np.zeros(flexarm.Model("chain4").dof), 0, [0.0])
    with pytest.raises(ValueError, match=r"mode: model chain3 has 6 modal coordinates \(0 to 5\), got 6"):
        flexarm.Model("chain3").mode_shape(6, 0.0)
    assert flexarm.Model("chain3").mode_shape(0, np.zeros((2, 3))).shape == (2, 3)


def test_shapes_and_dtypes_are_refused_with_the_argument_named():
    model = flexarm.Model("shen2023")
    cases = [
        (lambda: model.mass_matrix([0.0] * 8), "zeta: model shen2023 needs shape (9,) or (K, 9)", "got shape (8,)"),
        (lambda: model.mass_matrix(np.zeros((2, 3, 9))), "zeta:", "got shape (2, 3, 9)"),
        (lambda: model.mass_matrix(["a"] * 9), "zeta:", "got a list"),
        (lambda: model.mass_matrix(None), "zeta:", "got None"),
        (lambda: model.mass_matrix(3.0), "zeta:", "got shape ()"),
        (lambda: model.mass_matrix(np.zeros(9, dtype=complex)), "zeta:", "got an array of dtype complex128"),
        (lambda: model.mass_matrix(np.zeros(9, dtype=bool)), "zeta:", "got an array of dtype bool"),
        (lambda: model.mass_matrix([0.0] * 8 + [np.nan]), "zeta[8] (q22) must be finite", "got NaN"),
        (lambda: model.mass_matrix(np.full((3, 9), np.inf)), "zeta[0, 0] (x0) must be finite", "got inf"),
        (lambda: model.mass_matrix([0.0] * 9, payload=-1), "payload: must be a finite mass >= 0 kg", "-1"),
        (lambda: model.mass_matrix([0.0] * 9, payload="6"), "payload: must be a finite mass", "'6'"),
        (lambda: model.coriolis_matrix(np.zeros((2, 9)), np.zeros(9)), "zeta_dot: give one per zeta", "2 vectors"),
        (lambda: model.forward_dynamics([0.0] * 9, [0.0] * 9, [1.0], 1.0), "tau: model shen2023 needs shape (2,)", "(tau1, tau2)"),
        (lambda: model.joint_space([0.0] * 9, None), "payload:", "None"),
        (lambda: model.mass_matrix(np.array(["a"] * 9, dtype=object)), "zeta:", "got a ndarray that is not"),
    ]
    for call, start, detail in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert str(e.value).startswith(start), str(e.value)
        assert detail in str(e.value), str(e.value)
    with pytest.raises(ValueError, match="unknown model \"nope\"; allowed .*shen2023"):
        flexarm.Model("nope")


def test_a_result_too_large_for_memory_is_a_memory_error():
    try:
        with open("/proc/sys/vm/overcommit_memory") as f:
            if f.read().strip() == "1":
                pytest.skip("the kernel grants any allocation (overcommit_memory = 1)")
    except OSError:
        pass
    model = flexarm.Model("shen2023")
    # 10 million zero states (untouched pages) whose ∂M/∂ζ at a payload would take 58 GB.
    states = np.zeros((10_000_000, model.dof))
    with pytest.raises(MemoryError, match=r"the result needs 7290000000 numbers \(58.320 GB\)"):
        model.mass_matrix_partials(states, payload=1.0)


def test_a_model_pickles_by_name():
    import pickle

    model = pickle.loads(pickle.dumps(flexarm.Model("chain3")))
    assert model.name == "chain3" and model.coordinates == flexarm.Model("chain3").coordinates


def test_inputs_need_not_be_float64_arrays():
    model = flexarm.Model("shen2023")
    z = np.linspace(-0.1, 0.1, 9)
    as_float = model.mass_matrix(z, payload=6)
    assert np.array_equal(model.mass_matrix(list(z), payload=6), as_float)
    assert np.array_equal(model.mass_matrix(z.astype(np.float32).astype(np.float64), payload=6.0),
                          model.mass_matrix(z.astype(np.float32), payload=6.0))
    strided = np.zeros((9, 2))
    strided[:, 0] = z
    assert np.array_equal(model.mass_matrix(strided[:, 0], payload=6.0), as_float)
    assert np.array_equal(model.mass_matrix([0] * 9, payload=6), model.mass_matrix(np.zeros(9), payload=6.0))
    misaligned = np.frombuffer(bytearray(8 * 9 + 1), np.float64, count=9, offset=1)
    assert not misaligned.flags["ALIGNED"]
    assert np.array_equal(model.mass_matrix(misaligned, payload=6.0), model.mass_matrix(np.zeros(9), payload=6.0))
    as_objects = np.array(list(z), dtype=object)
    assert np.array_equal(model.mass_matrix(as_objects, payload=6), as_float)


def test_modal_analysis_is_what_flexarm_modes_reports(cli):
    """The dict equals `flexarm modes --json`, and held modes lie below free ones (S ≤ M*ff)."""
    m = flexarm.Model("tip_mount")
    report = m.modal_analysis(theta=[0.4, -0.7], payload=1.5)
    done = cli("modes", "--model", "tip_mount", "--theta", "0.4,-0.7", "--payload", "1.5", "--json")
    assert report == json.loads(done.stdout)
    held = [mode["frequency"] for mode in report["held"]]
    free = [mode["frequency"] for mode in report["free"]]
    assert len(held) == m.modes and all(h <= f for h, f in zip(held, free))
    for mode in report["held"] + report["free"]:
        assert abs(sum(mode["link_strain_energy"]) - 1.0) < 1e-9
    with pytest.raises(ValueError, match="--theta: tip_mount has 2 joints, got 1 angle"):
        m.modal_analysis(theta=[0.1])
