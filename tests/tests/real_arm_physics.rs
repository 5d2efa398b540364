//! The tip mount and foreshortening (docs/model.md §1.5, §1.7) against references computed
//! here by other methods: a finite-element arm (Hermite beam elements, hubs as point masses,
//! the base a rigid body) for the joints-held frequencies of tip-mounted chains, a rotating
//! finite-element beam (geometric stiffness of the centrifugal tension) and the literature's
//! coefficient for a spinning cantilever's first in-plane mode, and energy and momentum
//! conservation of the registered `tip_mount` model, which has both options on.

use flexarm::numerics::integrator::Method;
use flexarm::scenario::Scenario;
use flexarm_codegen::mode_convergence::frequencies;
use flexarm_codegen::model::{BaseKind, Model};
use flexarm_codegen::Dynamics;
use flexarm_registry::run_scenario;
use flexarm_tests::{gauss_legendre, workspace_root};
use nalgebra::DMatrix;
use std::path::Path;

fn model(text: &str) -> Model {
    Model::from_str(text, "test.toml", "test", Path::new("test.toml"))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// ω of K v = ω² M v (M positive definite), ascending, the `rigid` lowest (rigid-body
/// zeros) dropped.
fn eigenfrequencies(k: &DMatrix<f64>, m: &DMatrix<f64>, rigid: usize) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M > 0").l();
    let li = l.clone().try_inverse().expect("L invertible");
    let a = &li * k * li.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w: Vec<f64> = a
        .symmetric_eigenvalues()
        .iter()
        .map(|x| x.max(0.0).sqrt())
        .collect();
    w.sort_by(f64::total_cmp);
    w.split_off(rigid)
}

/// Hermite cubic element matrices (dofs w1, w1′, w2, w2′).
fn element(rho: f64, ei: f64, h: f64) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
    let m = [
        [156.0, 22.0 * h, 54.0, -13.0 * h],
        [22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h],
        [54.0, 13.0 * h, 156.0, -22.0 * h],
        [-13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h],
    ]
    .map(|r| r.map(|x| x * rho * h / 420.0));
    let k = [
        [12.0, 6.0 * h, -12.0, 6.0 * h],
        [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
        [-12.0, -6.0 * h, 12.0, -6.0 * h],
        [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
    ]
    .map(|r| r.map(|x| x * ei / (h * h * h)));
    (m, k)
}

/// Joints-held transverse frequencies of a straight chain of clamped-free links with every
/// joint on the previous tip's tangent (a continuous stepped beam when held), by finite
/// elements: `elements` per link, hubs as point masses at their joints, the base a rigid body
/// (y0, θ0 at its centre of mass, joint 1 at l0) or a clamp.
fn finite_element_held(model: &Model, elements: usize) -> Vec<f64> {
    let nodes = model.links.len() * elements + 1;
    let base = usize::from(model.is_free_floating()) * 2;
    let n = base + 2 * nodes;
    let (mut m, mut k) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    for (i, link) in model.links.iter().enumerate() {
        let h = link.length / elements as f64;
        let (me, ke) = element(link.density, link.flexural_rigidity, h);
        for e in 0..elements {
            let first = base + 2 * (i * elements + e);
            for a in 0..4 {
                for b in 0..4 {
                    m[(first + a, first + b)] += me[a][b];
                    k[(first + a, first + b)] += ke[a][b];
                }
            }
        }
        let node = base + 2 * i * elements;
        m[(node, node)] += link.hub_mass;
    }
    // The root node is the base's joint 1: w = y0 + l0 θ0, w′ = θ0 (or clamped).
    let mut t = DMatrix::zeros(n, n - 2);
    let mut col = 0;
    for row in 0..n {
        if row == base || row == base + 1 {
            continue;
        }
        t[(row, col)] = 1.0;
        col += 1;
    }
    if let BaseKind::FreeFloating { mass, inertia } = model.base.kind {
        m[(0, 0)] += mass;
        m[(1, 1)] += inertia;
        t[(base, 0)] = 1.0;
        t[(base, 1)] = model.base.joint_offset;
        t[(base + 1, 1)] = 1.0;
    }
    let (m, k) = (t.transpose() * m * &t, t.transpose() * k * &t);
    // A free base adds two rigid-body modes in the plane's transverse direction.
    eigenfrequencies(&k, &m, base)
}

/// The generator's joints-held frequencies at θ = 0 from its symbolic M0 (base eliminated).
fn generated_held(model: &Model) -> Vec<f64> {
    let d = Dynamics::derive(model);
    let n = d.dof();
    let values = vec![0.0; 2 * n];
    let m0 = DMatrix::from_fn(n, n, |i, j| d.store.eval(d.m0[i][j], &values));
    let base = if model.is_free_floating() { 3 } else { 0 };
    let modes = base + model.links.len();
    let nf = n - modes;
    let mff = m0.view((modes, modes), (nf, nf)).into_owned();
    let mfb = m0.view((modes, 0), (nf, base)).into_owned();
    let mbb = m0.view((0, 0), (base, base)).into_owned();
    let held = if base > 0 {
        &mff - &mfb * mbb.cholesky().expect("Mbb > 0").solve(&mfb.transpose())
    } else {
        mff
    };
    let k = DMatrix::from_fn(
        nf,
        nf,
        |i, j| if i == j { d.stiffness[modes + i] } else { 0.0 },
    );
    eigenfrequencies(&k, &held, 0)
}

const TWO_LINKS: &str = r#"
[base]
kind = "fixed"
joint_offset = 0.0

[[links]]
length = 1.3
density = 2.2
flexural_rigidity = 70.0
boundary = "clamped-free"
modes = 3
hub_mass = 0.5

[[links]]
length = 1.0
density = 1.6
flexural_rigidity = 40.0
boundary = "clamped-free"
modes = 3
hub_mass = 1.2
"#;

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b
}

/// Three modes per link put the lowest four joints-held frequencies within 2 % of the
/// finite-element arm (the fifth and sixth are the truncation's highest, reported only), six
/// the lowest six within 1 %; on a fixed and a free-floating two-link arm.
#[test]
fn tip_mounted_held_frequencies_match_a_finite_element_arm() {
    let fixed = model(TWO_LINKS);
    let free = model(
        &std::fs::read_to_string(workspace_root().join("models/tip_mount.toml"))
            .expect("model file"),
    );
    for (name, m) in [("fixed two-link", fixed), ("tip_mount", free)] {
        let reference = finite_element_held(&m, 60);
        let coarser = finite_element_held(&m, 30);
        for (a, b) in reference.iter().zip(&coarser).take(6) {
            assert!(
                relative(*b, *a) < 1e-5,
                "{name}: the FE reference is converged: {b} vs {a}"
            );
        }
        let three = generated_held(&m);
        let six = frequencies(&m, |_| 6).held;
        let twelve = frequencies(&m, |_| 12).held;
        eprintln!("{name}: FE {:?}", &reference[..6]);
        for (label, w) in [("3", &three), ("6", &six), ("12", &twelve)] {
            let errors: Vec<String> = w
                .iter()
                .zip(&reference)
                .take(6)
                .map(|(w, r)| format!("{:+.3} %", 100.0 * (w - r) / r))
                .collect();
            eprintln!("{name}: {label} modes per link: {}", errors.join(", "));
        }
        for (k, (w, r)) in three.iter().zip(&reference).take(4).enumerate() {
            assert!(
                relative(*w, *r) < 0.02,
                "{name}: 3 modes, held {} = {w}, FE {r}",
                k + 1
            );
        }
        for (k, (w, r)) in six.iter().zip(&reference).take(6).enumerate() {
            assert!(
                relative(*w, *r) < 0.01,
                "{name}: 6 modes, held {} = {w}, FE {r}",
                k + 1
            );
        }
        // The generation-time check computes the same M(0) as the symbolic derivation.
        let numeric = frequencies(&m, |l| l.modes).held;
        for (a, b) in numeric.iter().zip(&three) {
            assert!(
                relative(*a, *b) < 1e-10,
                "{name}: numeric {a} vs symbolic {b}"
            );
        }
    }
}

/// In-plane frequencies of a cantilever (root at the spin axis) spinning at Ω, linearised
/// about the steady spin from the generator's Coriolis forces: ω² from (K + ∂(Hζ̇)_q/∂q, M_qq)
/// with θ̇ = Ω held, q = q̇ = 0.
fn spinning_generated(foreshortening: bool, omega: f64) -> Vec<f64> {
    let text = format!(
        "[base]\nkind = \"fixed\"\njoint_offset = 0.0\n\n[[links]]\nlength = 1.5\ndensity = 2.0\n\
         flexural_rigidity = 50.0\nboundary = \"clamped-free\"\nmodes = 3\nforeshortening = {foreshortening}\n"
    );
    let d = Dynamics::derive(&model(&text));
    let n = d.dof();
    let nf = n - 1;
    let at = |q: &[f64]| {
        let mut v = vec![0.0; 2 * n];
        v[1..n].copy_from_slice(q);
        v[n] = omega;
        v
    };
    let zero = vec![0.0; nf];
    let h = 1e-6;
    let mut k = DMatrix::from_fn(nf, nf, |i, j| if i == j { d.stiffness[1 + i] } else { 0.0 });
    for j in 0..nf {
        let (mut plus, mut minus) = (zero.clone(), zero.clone());
        plus[j] = h;
        minus[j] = -h;
        for i in 0..nf {
            let f = |q: &[f64]| d.store.eval(d.c0[1 + i], &at(q));
            k[(i, j)] += (f(&plus) - f(&minus)) / (2.0 * h);
        }
    }
    let m = DMatrix::from_fn(nf, nf, |i, j| d.store.eval(d.m0[1 + i][1 + j], &at(&zero)));
    eigenfrequencies(&k, &m, 0)
}

/// The same beam by 60 finite elements with the tension ρΩ²(l² − x²)/2 of the spin:
/// K + Ω²(Kg − M) for in-plane bending.
fn spinning_finite_element(omega: f64) -> Vec<f64> {
    let (l, rho, ei, elements) = (1.5, 2.0, 50.0, 60);
    let nodes = elements + 1;
    let n = 2 * nodes;
    let h = l / elements as f64;
    let (mut m, mut k, mut kg) = (
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
    );
    let rule = gauss_legendre(8);
    for e in 0..elements {
        let (me, ke) = element(rho, ei, h);
        let x0 = e as f64 * h;
        for a in 0..4 {
            for b in 0..4 {
                m[(2 * e + a, 2 * e + b)] += me[a][b];
                k[(2 * e + a, 2 * e + b)] += ke[a][b];
            }
        }
        for &(t, w) in &rule {
            let s = 0.5 * (t + 1.0);
            let x = x0 + s * h;
            let tension = 0.5 * rho * (l * l - x * x);
            // Derivatives d/dx of the Hermite shapes.
            let dn = [
                (-6.0 * s + 6.0 * s * s) / h,
                1.0 - 4.0 * s + 3.0 * s * s,
                (6.0 * s - 6.0 * s * s) / h,
                -2.0 * s + 3.0 * s * s,
            ];
            for a in 0..4 {
                for b in 0..4 {
                    kg[(2 * e + a, 2 * e + b)] += 0.5 * h * w * tension * dn[a] * dn[b];
                }
            }
        }
    }
    let keep: Vec<usize> = (2..n).collect();
    let pick = |a: &DMatrix<f64>| DMatrix::from_fn(n - 2, n - 2, |i, j| a[(keep[i], keep[j])]);
    let stiff = pick(&k) + (pick(&kg) - pick(&m)) * (omega * omega);
    eigenfrequencies(&stiff, &pick(&m), 0)
}

/// The classic rotating-beam result: ω² = ω0² + (K − 1)Ω² for the first in-plane mode, K ≈
/// 1.193 with no hub radius (Southwell's coefficient of the flapwise mode), within 5 %; the
/// finite-element beam within 1 %; without foreshortening the linear model's ω² = ω0² − Ω².
#[test]
fn a_spinning_cantilever_stiffens_with_foreshortening_and_softens_without() {
    let omega = 2.0;
    let w0 = spinning_generated(true, 0.0);
    let with = spinning_generated(true, omega);
    let without = spinning_generated(false, omega);
    let fe0 = spinning_finite_element(0.0);
    let fe = spinning_finite_element(omega);
    let coefficient = |w: &[f64], w0: &[f64]| (w[0] * w[0] - w0[0] * w0[0]) / (omega * omega) + 1.0;
    let (k_gen, k_fe) = (coefficient(&with, &w0), coefficient(&fe, &fe0));
    eprintln!("Southwell coefficient of mode 1: generated {k_gen:.4}, finite elements {k_fe:.4}, literature 1.193");
    assert!(relative(k_gen, 1.193) < 0.05, "generated K = {k_gen}");
    assert!(
        relative(k_gen, k_fe) < 0.01,
        "generated K = {k_gen}, FE {k_fe}"
    );
    for (w, w0) in without.iter().zip(&w0) {
        let shift = (w * w - w0 * w0) / (omega * omega);
        assert!(
            (shift + 1.0).abs() < 1e-6,
            "without foreshortening ω² − ω0² = {shift} Ω²"
        );
    }
}

/// Free vibration of `tip_mount` (tip mount and foreshortening) from bent links and spinning
/// joints: energy and momentum conserved by the tight adaptive integrator.
#[test]
fn tip_mount_conserves_energy_and_momentum() {
    let text = "model = \"tip_mount\"\nduration = 5.0\ncontrol_rate = 100.0\noutput_rate = 100.0\n\n\
                [plant]\npayload = 0.8\n\n[integrator]\nkind = \"dormand-prince\"\nrtol = 1e-12\natol = 1e-14\n\n\
                [initial]\nzeta = [0.0, 0.0, 0.0, 0.4, -0.6, 0.05, -0.01, 0.002, 0.08, -0.01, 0.003]\n\
                zeta_dot = [0.0, 0.0, 0.0, 1.5, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\nzero_momentum = true\n";
    let sc = Scenario::from_str(text, "tip-mount.toml").unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(sc.run.method, Method::DormandPrince { .. }));
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let s = &o.summary;
    eprintln!(
        "tip_mount: energy drift {:.2e} of {:.3} J, momentum {:.2e}",
        s.max_abs_energy_change / s.energy_initial,
        s.energy_initial,
        s.max_abs_momentum().expect("free-floating")
    );
    assert!(s.energy_initial > 1.0, "{s:?}");
    assert!(s.max_abs_energy_change < 1e-9 * s.energy_initial, "{s:?}");
    assert!(s.max_abs_momentum().expect("free-floating") < 1e-9, "{s:?}");
}
