//! The modal analysis of the joint-space model (`flexarm::dynamics::modal_analysis`,
//! docs/model.md §3.6) on every registered model with modes (rigid2 has none and is skipped),
//! at several payloads and joint configurations, against computations that share nothing with
//! faer's Cholesky-reduced eigensolver:
//!
//! - (a) each returned ω is a root of the characteristic determinant, by a sign change of
//!   det(K − ω² M*_ff) (held) and of det(diag(0, K) − ω² M*) (free: the whole reduced model,
//!   S never formed) across [ω(1 − 10⁻⁶), ω(1 + 10⁻⁶)], nalgebra LU; NF distinct roots of a
//!   degree-NF polynomial in ω² are all of them;
//! - (b) physical limits: a link whose modal block is the isolated Euler–Bernoulli beam's (a
//!   pinned-pinned link, or the outermost clamped-free one with no payload; frequencies
//!   (βl)²√(EI/(ρl⁴)) from the shared cantilever root and the model file) bounds the held
//!   frequencies by Rayleigh–Ritz: ω_beam,k ≤ ω_held,k+NF−n on any base (releasing the base
//!   only lowers the inertia), and ω_held,k ≤ ω_beam,k on a fixed base (the link's modes are a
//!   subspace of the held problem there);
//! - (c) Rayleigh quotients vᵀKv / vᵀBv = ω², VᵀBV = I (B = M*_ff, or S formed here with
//!   nalgebra) and φᵀM*φ = 1 for the full free mode, zero joint torque in a free mode;
//! - (d) EI × 100 (shen2023_ei100, same mass matrix) scales every frequency by exactly 10, and
//!   EI × 10 by √10;
//! - (e) interlacing: ω_held,k ≤ ω_free,k ≤ ω_held,k+NR;
//!
//! plus the inertia and mobility sums of the joint couplings, `frequency_range_along` against
//! the configurations one by one, and the typed errors.

use flexarm::catalog::JointSpaceOf;
use flexarm::control::path::Path;
use flexarm::dynamics::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use flexarm::dynamics::modal_analysis::{modes, ModalAnalysis, ModalError, Modes};
use flexarm::dynamics::plant::PlantError;
use flexarm::GeneratedModel;
use flexarm_codegen::model::Boundary;
use flexarm_registry::{Rigid2, Shen2023, Shen2023Ei10, Shen2023Ei100};
use flexarm_tests::{cantilever_root, model_file, rng};
use nalgebra::{DMatrix, SMatrix};
use rand::Rng;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Payloads (kg) every check runs at.
const PAYLOADS: [f64; 3] = [0.0, 1.5, 6.0];
/// Random configurations per model and payload, beside θ = 0 and θ = 1.
const RANDOM_CONFIGURATIONS: usize = 4;
/// Half-width of the bracket around each ω for the determinant's sign change (relative).
const BRACKET: f64 = 1e-6;
/// The bracket's linear-interpolation root against ω (relative).
const ROOT_TOLERANCE: f64 = 1e-9;
/// Rayleigh quotient against ω² (relative), and VᵀBV against I (absolute).
const RAYLEIGH_TOLERANCE: f64 = 1e-10;
/// EI × 100 against ω × 10 (relative).
const SCALING_TOLERANCE: f64 = 1e-12;
/// Slack of the inequalities (relative).
const ORDER_SLACK: f64 = 1e-12;

/// A check on a model's joint-space dimensions.
trait JointSpaceCheck {
    fn check<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        &self,
        name: &'static str,
    );
}

/// Runs `check` on every registered model with modes, as `for_every_model` does (a failing
/// model does not stop the others); returns the names checked.
fn for_every_model_with_modes(check: &impl JointSpaceCheck) -> Vec<&'static str> {
    /// Infers the dimensions from the model's joint-space type.
    fn one<
        C: JointSpaceCheck,
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        check: &C,
        _model: JointSpaceModel<M, N, NV, NR, NF>,
        name: &'static str,
    ) -> bool {
        if NF == 0 {
            return false;
        }
        check.check::<M, N, NV, NR, NF>(name);
        true
    }
    let (mut visited, mut failed) = (Vec::new(), Vec::new());
    macro_rules! visit {
        ($model:path, $name:literal) => {
            match catch_unwind(AssertUnwindSafe(|| {
                one(check, <JointSpaceOf<$model>>::new(0.0), $name)
            })) {
                Ok(true) => visited.push($name),
                Ok(false) => {}
                Err(_) => failed.push($name),
            }
        };
    }
    flexarm_registry::for_each_model!(visit);
    assert!(failed.is_empty(), "failed for {failed:?} (messages above)");
    assert!(visited.len() >= 7, "models with modes: {visited:?}");
    visited
}

/// θ = 0, θ = 1 and seeded random angles in ±π.
fn configurations<const NR: usize>(seed: u64) -> Vec<[f64; NR]> {
    let mut r = rng(seed);
    let mut out = vec![[0.0; NR], [1.0; NR]];
    for _ in 0..RANDOM_CONFIGURATIONS {
        out.push(std::array::from_fn(|_| {
            r.gen_range(-std::f64::consts::PI..std::f64::consts::PI)
        }));
    }
    out
}

fn nu<const NV: usize, const NR: usize>(theta: &[f64; NR]) -> [f64; NV] {
    let mut nu = [0.0; NV];
    nu[..NR].copy_from_slice(theta);
    nu
}

fn stiffness<M: GeneratedModel<N>, const N: usize, const NR: usize, const NF: usize>() -> [f64; NF]
{
    std::array::from_fn(|i| M::STIFFNESS[M::BASE + NR + i])
}

/// M*(θ, q = 0) and the modal analysis there.
fn analyse<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
>(
    payload: f64,
    theta: &[f64; NR],
) -> (SMatrix<f64, NV, NV>, ModalAnalysis<NR, NF>) {
    let model = JointSpaceModel::<M, N, NV, NR, NF>::new(payload);
    let mut ws = JointSpaceWorkspace::default();
    let m = model.mass(&mut ws, &nu(theta)).expect("M*");
    let modal = model
        .modal_analysis(&mut ws, theta)
        .unwrap_or_else(|e| panic!("{} {payload} kg {theta:?}: {e}", M::NAME));
    (m, modal)
}

/// The blocks of M* as dynamic matrices.
struct Blocks {
    rr: DMatrix<f64>,
    rf: DMatrix<f64>,
    ff: DMatrix<f64>,
    full: DMatrix<f64>,
}

fn blocks<const NV: usize, const NR: usize>(m: &SMatrix<f64, NV, NV>) -> Blocks {
    let nf = NV - NR;
    Blocks {
        rr: DMatrix::from_fn(NR, NR, |i, j| m[(i, j)]),
        rf: DMatrix::from_fn(NR, nf, |i, j| m[(i, NR + j)]),
        ff: DMatrix::from_fn(nf, nf, |i, j| m[(NR + i, NR + j)]),
        full: DMatrix::from_fn(NV, NV, |i, j| m[(i, j)]),
    }
}

/// The root of `det` bracketed around ω: asserts the sign change and returns the linear
/// interpolation's relative distance from ω.
fn bracketed_root(det: impl Fn(f64) -> f64, omega: f64, what: &str) -> f64 {
    let (lo, hi) = (omega * (1.0 - BRACKET), omega * (1.0 + BRACKET));
    let (dl, dh) = (det(lo * lo), det(hi * hi));
    assert!(
        dl.is_finite() && dh.is_finite() && dl * dh < 0.0,
        "{what}: det has no sign change around ω = {omega} ({dl:e}, {dh:e})"
    );
    let root = lo + (hi - lo) * dl / (dl - dh);
    (root - omega).abs() / omega
}

/// Worst figures of a check, printed once per model.
#[derive(Default)]
struct Worst(Vec<(&'static str, f64)>);

impl Worst {
    fn record(&mut self, what: &'static str, value: f64) {
        match self.0.iter_mut().find(|(w, _)| *w == what) {
            Some((_, v)) => *v = v.max(value),
            None => self.0.push((what, value)),
        }
    }
    fn print(&self, name: &str) {
        let list: Vec<String> = self.0.iter().map(|(w, v)| format!("{w} {v:.2e}")).collect();
        eprintln!("{name}: {}", list.join(", "));
    }
}

struct CharacteristicRoots;

impl JointSpaceCheck for CharacteristicRoots {
    fn check<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        &self,
        name: &'static str,
    ) {
        let k =
            DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(
                &stiffness::<M, N, NR, NF>(),
            ));
        let mut k_full = DMatrix::zeros(NV, NV);
        k_full.view_mut((NR, NR), (NF, NF)).copy_from(&k);
        let mut worst = Worst::default();
        for payload in PAYLOADS {
            for theta in configurations::<NR>(41) {
                let (m, modal) = analyse::<M, N, NV, NR, NF>(payload, &theta);
                let b = blocks::<NV, NR>(&m);
                for set in [&modal.held, &modal.free] {
                    for w in set.frequencies.windows(2) {
                        assert!(
                            w[1] > w[0] * (1.0 + 4.0 * BRACKET),
                            "{name}: frequencies {:?} not distinct enough to bracket",
                            set.frequencies
                        );
                    }
                }
                for (i, &omega) in modal.held.frequencies.iter().enumerate() {
                    let what = format!("{name} {payload} kg {theta:?} held ω{}", i + 1);
                    let det = |l: f64| (&k - &b.ff * l).lu().determinant();
                    worst.record("held root", bracketed_root(det, omega, &what));
                }
                for (i, &omega) in modal.free.frequencies.iter().enumerate() {
                    let what = format!("{name} {payload} kg {theta:?} free ω{}", i + 1);
                    let det = |l: f64| (&k_full - &b.full * l).lu().determinant();
                    worst.record("free root", bracketed_root(det, omega, &what));
                }
            }
        }
        for (what, value) in &worst.0 {
            assert!(*value < ROOT_TOLERANCE, "{name}: {what} off by {value:e}");
        }
        worst.print(name);
    }
}

#[test]
fn every_frequency_is_a_root_of_the_characteristic_determinant() {
    for_every_model_with_modes(&CharacteristicRoots);
}

/// max |VᵀBV − I| and the worst relative Rayleigh-quotient error of `modes` under mass `b`.
fn orthonormality<const NR: usize, const NF: usize>(
    modes: &Modes<NR, NF>,
    b: &DMatrix<f64>,
    k: &[f64; NF],
) -> (f64, f64) {
    let v = DMatrix::from_fn(NF, NF, |i, j| modes.shapes[(i, j)]);
    let gram = v.transpose() * b * &v;
    let ortho = (gram - DMatrix::identity(NF, NF)).abs().max();
    let mut rayleigh = 0.0f64;
    for (j, &omega) in modes.frequencies.iter().enumerate() {
        let col = v.column(j);
        let kv: f64 = (0..NF).map(|i| k[i] * col[i] * col[i]).sum();
        let bv = (col.transpose() * b * col)[(0, 0)];
        rayleigh = rayleigh.max((kv / bv - omega * omega).abs() / (omega * omega));
    }
    (ortho, rayleigh)
}

struct RayleighQuotients;

impl JointSpaceCheck for RayleighQuotients {
    fn check<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        &self,
        name: &'static str,
    ) {
        let k = stiffness::<M, N, NR, NF>();
        let mut worst = Worst::default();
        for payload in PAYLOADS {
            let model = JointSpaceModel::<M, N, NV, NR, NF>::new(payload);
            let mut ws = JointSpaceWorkspace::default();
            for theta in configurations::<NR>(42) {
                let (m, modal) = analyse::<M, N, NV, NR, NF>(payload, &theta);
                let b = blocks::<NV, NR>(&m);
                let rr_inv = b.rr.clone().cholesky().expect("M*rr").inverse();
                let s = &b.ff - b.rf.transpose() * &rr_inv * &b.rf;
                let (o, r) = orthonormality(&modal.held, &b.ff, &k);
                worst.record("held VᵀMV−I", o);
                worst.record("held Rayleigh", r);
                let (o, r) = orthonormality(&modal.free, &s, &k);
                worst.record("free VᵀSV−I", o);
                worst.record("free Rayleigh", r);
                // The whole free mode φ = (θ, v) in ν: unit modal mass on M*, no joint torque.
                let phi = DMatrix::from_fn(NV, NF, |i, j| {
                    if i < NR {
                        modal.free.joint_motion[(i, j)]
                    } else {
                        modal.free.shapes[(i - NR, j)]
                    }
                });
                let gram = phi.transpose() * &b.full * &phi;
                worst.record(
                    "free ΦᵀM*Φ−I",
                    (gram - DMatrix::identity(NF, NF)).abs().max(),
                );
                let torque = (&b.full * &phi).rows(0, NR).abs().max();
                let scale = (&b.full * &phi).abs().max();
                worst.record("free joint torque", torque / scale);
                assert!(
                    modal.held.joint_motion.iter().all(|&x| x == 0.0),
                    "{name}: held θ"
                );
                // Couplings: Γ = M*_rf V in both; the held effective inertias and the joints'
                // high-frequency inertia S_j (joint_inverse_dynamics) add up to M*_rr; the free
                // joint motions' outer products add up to N_rr − M*_rr⁻¹.
                let (s_joint, _) = model
                    .joint_inverse_dynamics(&mut ws, &nu(&theta), &[0.0; NV])
                    .expect("inverse dynamics");
                let mut sum = DMatrix::from_fn(NR, NR, |i, j| s_joint[(i, j)]);
                for kk in 0..NF {
                    let g = modal.held.coupling.column(kk);
                    for i in 0..NR {
                        for j in 0..NR {
                            sum[(i, j)] += g[i] * g[j];
                        }
                    }
                    let inertia = modal.held.effective_inertia();
                    for i in 0..NR {
                        assert!((inertia[(i, kk)] - g[i] * g[i]).abs() <= 1e-15 * g[i] * g[i]);
                    }
                }
                worst.record(
                    "Σ ΓΓᵀ + S_j − M*rr",
                    (sum - &b.rr).abs().max() / b.rr.abs().max(),
                );
                let n_rr = b
                    .full
                    .clone()
                    .cholesky()
                    .expect("M*")
                    .inverse()
                    .view((0, 0), (NR, NR))
                    .into_owned();
                let mut mobility = rr_inv.clone();
                for kk in 0..NF {
                    let t = modal.free.joint_motion.column(kk);
                    for i in 0..NR {
                        for j in 0..NR {
                            mobility[(i, j)] += t[i] * t[j];
                        }
                    }
                }
                worst.record(
                    "Σ θθᵀ + M*rr⁻¹ − Nrr",
                    (mobility - &n_rr).abs().max() / n_rr.abs().max(),
                );
            }
        }
        for (what, value) in &worst.0 {
            assert!(*value < RAYLEIGH_TOLERANCE, "{name}: {what} = {value:e}");
        }
        worst.print(name);
    }
}

#[test]
fn mode_shapes_are_mass_orthonormal_with_the_frequencies_as_rayleigh_quotients() {
    for_every_model_with_modes(&RayleighQuotients);
}

struct Interlacing;

impl JointSpaceCheck for Interlacing {
    fn check<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        &self,
        name: &'static str,
    ) {
        let mut closest = f64::INFINITY;
        for payload in PAYLOADS {
            for theta in configurations::<NR>(43) {
                let (_, modal) = analyse::<M, N, NV, NR, NF>(payload, &theta);
                let (held, free) = (&modal.held.frequencies, &modal.free.frequencies);
                for kk in 0..NF {
                    assert!(
                        free[kk] >= held[kk] * (1.0 - ORDER_SLACK),
                        "{name} {payload} kg {theta:?}: free ω{} = {} below held {}",
                        kk + 1,
                        free[kk],
                        held[kk]
                    );
                    closest = closest.min(free[kk] / held[kk] - 1.0);
                    if kk + NR < NF {
                        assert!(
                            free[kk] <= held[kk + NR] * (1.0 + ORDER_SLACK),
                            "{name} {payload} kg {theta:?}: free ω{} = {} above held ω{} = {}",
                            kk + 1,
                            free[kk],
                            kk + NR + 1,
                            held[kk + NR]
                        );
                    }
                }
            }
        }
        eprintln!("{name}: ω_free/ω_held − 1 ≥ {closest:.3e}");
    }
}

#[test]
fn free_frequencies_interlace_with_the_held_joint_ones() {
    for_every_model_with_modes(&Interlacing);
}

/// The exact Euler–Bernoulli frequencies of link `link` from the model file.
fn beam_frequencies(name: &str, link: usize) -> Vec<f64> {
    let l = &model_file(name).links[link];
    (1..=l.modes)
        .map(|j| {
            let beta_l = match l.boundary {
                Boundary::PinnedPinned => j as f64 * std::f64::consts::PI,
                Boundary::ClampedFree => cantilever_root(j),
                Boundary::Rigid => unreachable!("a rigid link has no modes"),
            };
            beta_l * beta_l * (l.flexural_rigidity / (l.density * l.length.powi(4))).sqrt()
        })
        .collect()
}

struct BeamLimits;

impl JointSpaceCheck for BeamLimits {
    fn check<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
    >(
        &self,
        name: &'static str,
    ) {
        let model = model_file(name);
        let last = model.links.len() - 1;
        let mut checked = Vec::new();
        for (link, l) in model.links.iter().enumerate() {
            let isolated = l.modes > 0
                && match l.boundary {
                    Boundary::PinnedPinned => true,
                    Boundary::ClampedFree => link == last,
                    Boundary::Rigid => false,
                };
            if !isolated {
                continue;
            }
            let beam = beam_frequencies(name, link);
            let shift = NF - l.modes;
            let mut margins = (f64::INFINITY, f64::INFINITY);
            for theta in configurations::<NR>(44) {
                let (_, modal) = analyse::<M, N, NV, NR, NF>(0.0, &theta);
                let held = &modal.held.frequencies;
                for (j, &wb) in beam.iter().enumerate() {
                    assert!(
                        wb <= held[j + shift] * (1.0 + ORDER_SLACK),
                        "{name} link {}: beam ω{} = {wb} above held ω{} = {}",
                        link + 1,
                        j + 1,
                        j + shift + 1,
                        held[j + shift]
                    );
                    margins.0 = margins.0.min(held[j + shift] / wb - 1.0);
                    if !M::FREE_FLOATING {
                        assert!(
                            held[j] <= wb * (1.0 + ORDER_SLACK),
                            "{name} link {}: held ω{} = {} above beam ω{} = {wb}",
                            link + 1,
                            j + 1,
                            held[j],
                            j + 1
                        );
                        margins.1 = margins.1.min(wb / held[j] - 1.0);
                    }
                }
            }
            checked.push(format!(
                "link {} beam {beam:.4?}: ω_held,k+{shift}/ω_beam − 1 ≥ {:.3e}{}",
                link + 1,
                margins.0,
                if M::FREE_FLOATING {
                    String::new()
                } else {
                    format!(", ω_beam/ω_held,k − 1 ≥ {:.3e}", margins.1)
                }
            ));
        }
        eprintln!("{name}: {}", checked.join("; "));
    }
}

#[test]
fn isolated_beams_bound_the_held_joint_frequencies() {
    for_every_model_with_modes(&BeamLimits);
}

#[test]
fn one_link_held_modes_approach_the_cantilever_from_above() {
    // One clamped-free link (3 kg) on a free 20 kg, 8 kg·m² base, no payload: releasing the
    // base (zero momentum) only lowers the inertia the modes move, so each held-joint
    // frequency is at or above the clamped cantilever's; the base's rotation raises the first
    // by about a fifth, the second (whose mode moves less of the link's mass) by a few percent.
    type OneLink = JointSpaceOf<flexarm_registry::OneLink>;
    let beam = beam_frequencies("one_link", 0);
    let held = OneLink::new(0.0)
        .held_joint_frequencies(&mut JointSpaceWorkspace::default(), &[0.7])
        .expect("frequencies");
    for (w, wb) in held.iter().zip(&beam) {
        let excess = w / wb - 1.0;
        eprintln!("one_link: held {w:.6} vs cantilever {wb:.6} rad/s ({excess:+.3e})");
        assert!((0.0..0.3).contains(&excess), "{w} vs {wb}");
    }
}

/// The modal analyses of two models of the same dimensions at the same payload and θ.
fn pair<A, B, const N: usize, const NV: usize, const NR: usize, const NF: usize>(
    payload: f64,
    theta: &[f64; NR],
) -> [(SMatrix<f64, NV, NV>, ModalAnalysis<NR, NF>); 2]
where
    A: GeneratedModel<N>,
    B: GeneratedModel<N>,
{
    [
        analyse::<A, N, NV, NR, NF>(payload, theta),
        analyse::<B, N, NV, NR, NF>(payload, theta),
    ]
}

#[test]
fn stiffer_links_scale_every_frequency_by_the_square_root() {
    const N: usize = flexarm_registry::flexarm_model_shen2023::DOF;
    const NV: usize = N - 3;
    let mut worst = (0.0f64, 0.0f64);
    for payload in PAYLOADS {
        for theta in configurations::<2>(45) {
            for (factor, [(m1, a), (m2, b)]) in [
                (
                    10f64,
                    pair::<Shen2023, Shen2023Ei100, N, NV, 2, 4>(payload, &theta),
                ),
                (
                    10f64.sqrt(),
                    pair::<Shen2023, Shen2023Ei10, N, NV, 2, 4>(payload, &theta),
                ),
            ] {
                assert!(
                    (m1 - m2).abs().max() <= 1e-15 * m1.abs().max(),
                    "EI changed the mass matrix"
                );
                for (x, y) in [(&a.held, &b.held), (&a.free, &b.free)] {
                    for kk in 0..4 {
                        let err = (y.frequencies[kk] / (factor * x.frequencies[kk]) - 1.0).abs();
                        assert!(
                            err < SCALING_TOLERANCE,
                            "{payload} kg {theta:?} ω{}: {} vs {factor}·{} ({err:e})",
                            kk + 1,
                            y.frequencies[kk],
                            x.frequencies[kk]
                        );
                        worst.0 = worst.0.max(err);
                    }
                    worst.1 = worst.1.max((x.shapes - y.shapes).abs().max());
                }
            }
        }
    }
    eprintln!(
        "EI × 10, × 100: frequencies scale by √10, 10 to {:.2e}; shapes equal to {:.2e}",
        worst.0, worst.1
    );
}

#[test]
fn paper_frequencies_at_theta_one_one() {
    // The figures the report quotes: shen2023 and its stiffer variants at θ = (1, 1).
    const N: usize = flexarm_registry::flexarm_model_shen2023::DOF;
    fn show<M: GeneratedModel<N>>(payload: f64) {
        let (_, modal) = analyse::<M, N, { N - 3 }, 2, 4>(payload, &[1.0, 1.0]);
        eprintln!(
            "{:15} {payload:3} kg: held {:.4?} free {:.4?} rad/s; held effective inertia \
             (joint 1, joint 2) {:.4?} kg·m²",
            M::NAME,
            modal.held.frequencies,
            modal.free.frequencies,
            modal
                .held
                .effective_inertia()
                .column_iter()
                .map(|c| (c[0], c[1]))
                .collect::<Vec<_>>()
        );
    }
    for payload in [1.5, 6.0] {
        show::<Shen2023>(payload);
        show::<Shen2023Ei10>(payload);
        show::<Shen2023Ei100>(payload);
    }
}

/// The paper's desired path θd = (cos Ωt, 1 + sin Ωt) over one period, at `samples` instants.
fn paper_path(samples: usize) -> Vec<[f64; 2]> {
    let period = 2.0 * std::f64::consts::PI / flexarm::control::path::PAPER_OMEGA;
    (0..samples)
        .map(|i| {
            let (mut theta, mut rate, mut acc) = ([0.0; 2], [0.0; 2], [0.0; 2]);
            Path::Paper.evaluate(
                period * i as f64 / samples as f64,
                &mut theta,
                &mut rate,
                &mut acc,
            );
            theta
        })
        .collect()
}

#[test]
fn frequency_range_along_the_paper_path_is_the_extremes_of_its_samples() {
    let path = paper_path(64);
    for payload in [0.0, 1.5, 6.0] {
        let model = JointSpaceOf::<Shen2023>::new(payload);
        let mut ws = JointSpaceWorkspace::default();
        let range = model.frequency_range_along(&mut ws, &path).expect("range");
        let each: Vec<_> = path
            .iter()
            .map(|t| model.modal_analysis(&mut ws, t).expect("modes"))
            .collect();
        let lowest = each
            .iter()
            .map(|m| m.held.frequencies[0])
            .fold(f64::INFINITY, f64::min);
        let highest = each
            .iter()
            .map(|m| m.free.frequencies[3].max(m.held.frequencies[3]))
            .fold(0.0, f64::max);
        assert_eq!(range.lowest_held, lowest);
        assert_eq!(range.highest, highest);
        assert_eq!(each[range.lowest_held_at].held.frequencies[0], lowest);
        assert_eq!(
            each[range.highest_at].free.frequencies[3], highest,
            "the highest retained frequency is a free one (interlacing)"
        );
        eprintln!(
            "shen2023 {payload} kg along the paper path (64 samples): lowest held ω1 {:.4} rad/s \
             at θ = {:.3?}, highest ω {:.4} rad/s at θ = {:.3?}",
            range.lowest_held, path[range.lowest_held_at], range.highest, path[range.highest_at]
        );
    }
}

#[test]
fn errors_are_typed() {
    let mut ws = JointSpaceWorkspace::default();
    let model = JointSpaceOf::<Shen2023>::new(1.5);
    assert_eq!(
        model.frequency_range_along(&mut ws, &[]),
        Err(ModalError::EmptyPath)
    );
    assert_eq!(
        JointSpaceOf::<Rigid2>::new(1.5)
            .frequency_range_along(&mut JointSpaceWorkspace::default(), &[[0.0, 1.0]]),
        Err(ModalError::NoModes)
    );
    assert_eq!(
        model.modal_analysis(&mut ws, &[f64::NAN, 1.0]),
        Err(ModalError::Plant(PlantError::NonFiniteState { index: 3 }))
    );
    assert_eq!(
        model.held_joint_frequencies(&mut ws, &[1.0, f64::INFINITY]),
        Err(PlantError::NonFiniteState { index: 4 })
    );
    // An indefinite modal block, then a definite modal block with an indefinite M*.
    let mut m = SMatrix::<f64, 3, 3>::identity();
    m[(2, 2)] = -1.0;
    assert_eq!(
        modes::<3, 1, 2>(&m, &[1.0, 2.0]),
        Err(ModalError::Plant(PlantError::SingularMassMatrix))
    );
    let mut m = SMatrix::<f64, 3, 3>::identity();
    m[(0, 1)] = 2.0;
    m[(1, 0)] = 2.0;
    let held = flexarm::dynamics::modal_analysis::held_modes::<3, 1, 2>(&m, &[1.0, 4.0])
        .expect("the modal block is the identity");
    assert_eq!(held.frequencies, [1.0, 2.0]);
    assert_eq!(
        modes::<3, 1, 2>(&m, &[1.0, 4.0]),
        Err(ModalError::Plant(PlantError::SingularMassMatrix))
    );
    // A payload that makes the mass matrix indefinite.
    assert!(JointSpaceOf::<Shen2023>::new(-1e6)
        .modal_analysis(&mut ws, &[1.0, 1.0])
        .is_err());
}
