//! The generated mode shapes and the runtime's link deflection (docs/model.md §1.4, §1.6), on
//! every registered model (every `models/*.toml`, through `flexarm_registry::for_each_model!`):
//!
//! - `LINK_LENGTHS` and `MODE_LINK` are the model file's lengths and its modes link by link;
//! - `mode_shape` is the Euler–Bernoulli eigenfunction written out here in its textbook form
//!   (√2 sin βx with β = jπ/l; cosh βx − cos βx − σ(sinh βx − sin βx) with βl the fixtures'
//!   `cantilever_root` and σ = (cosh βl + cos βl)/(sinh βl + sin βl)), to the textbook form's
//!   own rounding, 16ε(2 + 2 cosh βx), and to 1e-14 the same in the cancellation-free form
//!   ½(1 − σ)e^{βx} + ½(1 + σ)e^{−βx} − cos βx + σ sin βx with std's exp; 0.0 past the last
//!   mode;
//! - ∫φᵢφⱼ dx = l δᵢⱼ on each link by a composite Gauss–Legendre rule, to 1e-12 of l;
//! - the boundary conditions: φ(0) = 0; φ′(0) = 0 on a clamped-free link by a central
//!   difference; φ(l) = 0 on a pinned-pinned link; and φ(l) is the emitted
//!   `LINKi_MODEj_TIP` constant, read from the generated source, which is also the payload
//!   Jacobian's column of the mode at ζ = 0 (where every frame lies along x);
//! - `LinkDeflection::peaks` against a 10 000-point scan of Σ φ q with the shapes written here,
//!   at seeded random and single-mode q: never short of the scan's peak by more than
//!   max|w″|·Δx²/8, never above it by more than max|w‴|·Δx³/(9√3) (+ the scan's own shortfall),
//!   its value within the parabola's interpolation error of w at its x, and for one mode short
//!   by at most (βΔx)²/8 relative (the bound of runtime/src/model/deflection.rs), with no
//!   allocation;
//! - the payload point: r_p(ζ) − r_p(ζ with q = 0) = Σᵢ R(αᵢ)·(0, wᵢ(lᵢ)) over the links, from
//!   `mode_shape` (only clamped-free links contribute), to 1e-12 m; and on its own for the
//!   last clamped-free link;
//! - the generated core-only `exp` the cantilever shapes use is within 1 ulp of libm.

// Index loops read like the formulas they check.
#![allow(clippy::needless_range_loop)]

use flexarm::model::deflection::{LinkDeflection, LinkPeak, STATIONS};
use flexarm::model::Shape;
use flexarm::GeneratedModel;
use flexarm_codegen::model::{Boundary, Model, NextFrame};
use flexarm_tests::{
    cantilever_root, for_every_model, gauss_legendre, model_file, outboard_load, random_state, rng,
    workspace_root, LoadedCantilever, ModelCheck,
};
use rand::Rng;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::{PI, SQRT_2};

/// Points of the dense scan along each link, root to tip.
const DENSE: usize = 10_000;
/// Random modal states per model for the peaks.
const STATES: usize = 300;
/// Composite Gauss–Legendre rule for ∫φᵢφⱼ: panels × points per panel.
const PANELS: usize = 8;
const POINTS: usize = 20;
/// ∫φᵢφⱼ dx against l δᵢⱼ, relative to l.
const NORMALISATION_TOLERANCE: f64 = 1e-12;
/// `mode_shape` against the cancellation-free form (absolute; |φ| ≤ 2).
const STABLE_TOLERANCE: f64 = 1e-14;
/// Payload-point difference against the rotated tip deflections (m).
const POSITION_TOLERANCE: f64 = 1e-12;
const EPS: f64 = f64::EPSILON;

// ---------------------------------------------------------------------------------------
// Allocation count of the current thread, to show that `peaks` does not allocate.

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

// ---------------------------------------------------------------------------------------
// The eigenfunctions, written out here.

/// One mode φ(x) on [0, l] with ∫φ² = l, in its textbook form.
#[derive(Clone, Copy, Debug)]
enum Eigenfunction {
    /// `√2 sin βx`, β = jπ/l.
    Pinned { beta: f64 },
    /// `cosh βx − cos βx − σ(sinh βx − sin βx)`.
    Cantilever { beta: f64, sigma: f64 },
    /// A tip-tangent link's cantilever loaded by the rigid outboard chain (the fixtures' own
    /// 4×4 solution, in a form with every term bounded).
    Loaded(LoadedCantilever),
}

impl Eigenfunction {
    fn new(model: &Model, link: usize, j: usize) -> Eigenfunction {
        let (boundary, l) = (model.links[link].boundary, model.links[link].length);
        if boundary == Boundary::ClampedFree
            && model.links[link].next_frame == NextFrame::TipTangent
        {
            let load = outboard_load(model, link);
            return Eigenfunction::Loaded(LoadedCantilever::new(
                j,
                l,
                model.links[link].density,
                load,
            ));
        }
        match boundary {
            Boundary::PinnedPinned => Eigenfunction::Pinned {
                beta: j as f64 * PI / l,
            },
            Boundary::ClampedFree => {
                let bl = cantilever_root(j);
                Eigenfunction::Cantilever {
                    beta: bl / l,
                    sigma: (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin()),
                }
            }
            Boundary::Rigid => unreachable!("rigid links have no modes"),
        }
    }

    fn beta(self) -> f64 {
        match self {
            Eigenfunction::Pinned { beta } | Eigenfunction::Cantilever { beta, .. } => beta,
            Eigenfunction::Loaded(shape) => shape.beta,
        }
    }

    /// The `d`-th derivative (d ≤ 3) at x.
    fn derivative(self, d: u32, x: f64) -> f64 {
        match self {
            Eigenfunction::Pinned { beta } => {
                let (s, c) = (beta * x).sin_cos();
                let v = [s, c, -s, -c][d as usize];
                SQRT_2 * beta.powi(d as i32) * v
            }
            Eigenfunction::Cantilever { beta, sigma } => {
                let bx = beta * x;
                let (sh, ch, s, c) = (bx.sinh(), bx.cosh(), bx.sin(), bx.cos());
                let v = match d {
                    0 => ch - c - sigma * (sh - s),
                    1 => sh + s - sigma * (ch - c),
                    2 => ch + c - sigma * (sh + s),
                    _ => sh - s - sigma * (ch + c),
                };
                beta.powi(d as i32) * v
            }
            Eigenfunction::Loaded(shape) => shape.derivative(d as i32, x),
        }
    }

    fn value(self, x: f64) -> f64 {
        self.derivative(0, x)
    }

    /// The value in the cancellation-free form ½(1 − σ)e^{βx} + ½(1 + σ)e^{−βx} − cos βx +
    /// σ sin βx, with 1 − σ = (sin βl − cos βl − e^{−βl})/(sinh βl + sin βl), for the tight
    /// comparison (the textbook form loses ε·cosh βl to cancellation).
    fn stable_value(self, x: f64, l: f64) -> f64 {
        match self {
            Eigenfunction::Pinned { .. } | Eigenfunction::Loaded(_) => self.value(x),
            Eigenfunction::Cantilever { beta, sigma } => {
                let bl = beta * l;
                let one_minus_sigma = (bl.sin() - bl.cos() - (-bl).exp()) / (bl.sinh() + bl.sin());
                let bx = beta * x;
                0.5 * one_minus_sigma * bx.exp() + 0.5 * (1.0 + sigma) * (-bx).exp() - bx.cos()
                    + sigma * bx.sin()
            }
        }
    }

    /// A bound on the rounding of [`value`](Self::value) at x: its terms are at most
    /// 2 cosh βx + 2 in size.
    fn rounding(self, x: f64) -> f64 {
        let bx = self.beta() * x;
        16.0 * EPS * (2.0 + 2.0 * bx.cosh())
    }
}

/// One link of the model file with its modes.
struct LinkShapes {
    link: usize,
    length: f64,
    /// The model file's `foreshortening`.
    foreshortening: bool,
    boundary: Boundary,
    /// Index of its first mode among all the model's modes.
    first_mode: usize,
    shapes: Vec<Eigenfunction>,
}

/// The links of the model file, each with its eigenfunctions.
fn links(model: &Model) -> Vec<LinkShapes> {
    let mut first_mode = 0;
    let mut out = Vec::new();
    for (link, l) in model.links.iter().enumerate() {
        let shapes: Vec<Eigenfunction> = (1..=l.modes)
            .map(|j| Eigenfunction::new(model, link, j))
            .collect();
        out.push(LinkShapes {
            link,
            length: l.length,
            foreshortening: l.foreshortening,
            boundary: l.boundary,
            first_mode,
            shapes,
        });
        first_mode += l.modes;
    }
    out
}

/// `R(a)·v`.
fn rot(a: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

// ---------------------------------------------------------------------------------------
// Layout.

struct LayoutIsTheModelFiles;

impl ModelCheck for LayoutIsTheModelFiles {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let model = model_file(name);
        let lengths: Vec<f64> = model.links.iter().map(|l| l.length).collect();
        assert_eq!(M::LINK_LENGTHS, lengths, "{name}: LINK_LENGTHS");
        assert_eq!(
            Shape::of::<M, N>().link_lengths,
            lengths,
            "{name}: Shape::link_lengths"
        );
        let mode_link: Vec<usize> = model
            .links
            .iter()
            .enumerate()
            .flat_map(|(i, l)| std::iter::repeat_n(i, l.modes))
            .collect();
        assert_eq!(M::MODE_LINK, mode_link, "{name}: MODE_LINK");
        let flexible: Vec<usize> = (0..model.links.len())
            .filter(|&i| model.links[i].modes > 0)
            .collect();
        let table = LinkDeflection::new::<M, N>();
        assert_eq!(table.flexible_links(), flexible.len(), "{name}");
        assert_eq!(table.links(), flexible, "{name}: flexible links");
    }
}

#[test]
fn lengths_and_mode_links_are_the_model_files() {
    for_every_model(&LayoutIsTheModelFiles);
}

// ---------------------------------------------------------------------------------------
// The shapes.

struct ShapesAreTheEigenfunctions;

impl ModelCheck for ShapesAreTheEigenfunctions {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let (mut worst, mut worst_of_budget, mut worst_stable) = (0.0f64, 0.0f64, 0.0f64);
        for link in links(&model_file(name)) {
            for (j, shape) in link.shapes.iter().enumerate() {
                let mode = link.first_mode + j;
                for k in 0..=1000 {
                    let x = if k == 1000 {
                        link.length
                    } else {
                        link.length * k as f64 / 1000.0
                    };
                    let (got, want) = (M::mode_shape(mode, x), shape.value(x));
                    let err = (got - want).abs();
                    worst = worst.max(err);
                    worst_of_budget = worst_of_budget.max(err / shape.rounding(x));
                    assert!(
                        err <= shape.rounding(x),
                        "{name}: mode {mode} (link {}) at x = {x}: {got}, textbook {want}",
                        link.link + 1
                    );
                    // The fixtures' loaded cantilever is itself in a bounded form: its root
                    // and null vector, found independently, agree to the rounding bound above.
                    if let Eigenfunction::Loaded(_) = shape {
                        continue;
                    }
                    let stable = shape.stable_value(x, link.length);
                    worst_stable = worst_stable.max((got - stable).abs());
                    assert!(
                        (got - stable).abs() <= STABLE_TOLERANCE,
                        "{name}: mode {mode} (link {}) at x = {x}: {got}, stable form {stable}",
                        link.link + 1
                    );
                }
            }
        }
        for x in [0.0, 0.5, 1.0] {
            assert_eq!(M::mode_shape(M::MODES, x), 0.0, "{name}: past the modes");
            assert_eq!(
                M::mode_shape(M::MODES + 7, x),
                0.0,
                "{name}: past the modes"
            );
        }
        eprintln!(
            "{name}: mode_shape = textbook eigenfunction to {worst:.2e} \
             ({worst_of_budget:.2} of its rounding bound), = the cancellation-free form to \
             {worst_stable:.2e}"
        );
    }
}

#[test]
fn mode_shapes_are_the_eigenfunctions() {
    for_every_model(&ShapesAreTheEigenfunctions);
}

struct ShapesAreNormalised;

impl ModelCheck for ShapesAreNormalised {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let base = gauss_legendre(POINTS);
        let mut worst = 0.0f64;
        for link in links(&model_file(name)) {
            let (l, n) = (link.length, link.shapes.len());
            let h = l / PANELS as f64;
            let mut gram = vec![vec![0.0; n]; n];
            for p in 0..PANELS {
                for &(t, w) in &base {
                    let x = (p as f64 + 0.5) * h + 0.5 * h * t;
                    let phi: Vec<f64> = (0..n)
                        .map(|j| M::mode_shape(link.first_mode + j, x))
                        .collect();
                    for i in 0..n {
                        for j in 0..n {
                            gram[i][j] += 0.5 * h * w * phi[i] * phi[j];
                        }
                    }
                }
            }
            let loaded = matches!(link.shapes.first(), Some(Eigenfunction::Loaded(_)));
            for i in 0..n {
                for j in 0..n {
                    // A loaded cantilever's shapes are orthogonal only with the tip body's terms.
                    if loaded && i != j {
                        continue;
                    }
                    let want = if i == j { l } else { 0.0 };
                    let err = (gram[i][j] - want).abs() / l;
                    worst = worst.max(err);
                    assert!(
                        err <= NORMALISATION_TOLERANCE,
                        "{name}: link {} ∫φ{}φ{} dx = {}, want {want}",
                        link.link + 1,
                        i + 1,
                        j + 1,
                        gram[i][j]
                    );
                }
            }
        }
        eprintln!("{name}: ∫φiφj dx = l δij to {worst:.2e} of l (< {NORMALISATION_TOLERANCE:e})");
    }
}

#[test]
fn mode_shapes_are_normalised_to_the_length() {
    for_every_model(&ShapesAreNormalised);
}

/// The emitted `LINKi_MODEj_TIP` constants of the model's generated source, by (link, mode),
/// both 1-based.
fn emitted_tips(name: &str) -> Vec<((usize, usize), f64)> {
    let path = workspace_root().join(format!("models/{name}/src/dynamics.rs"));
    let source =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    source
        .lines()
        .filter_map(|line| {
            let rest = line.trim().strip_prefix("pub const LINK")?;
            let (link, rest) = rest.split_once("_MODE")?;
            let (mode, value) = rest.split_once("_TIP: f64 = ")?;
            let value = value.strip_suffix(';')?;
            Some((
                (link.parse().ok()?, mode.parse().ok()?),
                value.parse().ok()?,
            ))
        })
        .collect()
}

struct BoundaryConditions;

impl ModelCheck for BoundaryConditions {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let model = model_file(name);
        let tips = emitted_tips(name);
        assert_eq!(tips.len(), M::MODES, "{name}: one TIP constant per mode");
        // At ζ = 0 every frame lies along x, so column q of J_p is (0, φ_q(l)) as the
        // generated payload point uses it.
        let mut jp = [[0.0; N]; 2];
        let zero = [0.0; N];
        M::payload_jacobian(&zero, &M::trig(&zero), &mut jp);
        let mode_start = M::BASE + M::JOINTS;
        let (mut root, mut slope, mut pinned_end, mut tip) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for link in links(&model_file(name)) {
            let l = link.length;
            for (j, shape) in link.shapes.iter().enumerate() {
                let mode = link.first_mode + j;
                let what = format!("{name}: link {} mode {}", link.link + 1, j + 1);
                let phi = |x: f64| M::mode_shape(mode, x);
                root = root.max(phi(0.0).abs());
                assert!(phi(0.0).abs() <= 1e-15, "{what}: φ(0) = {}", phi(0.0));
                let beta = shape.beta();
                match link.boundary {
                    Boundary::ClampedFree => {
                        // (φ(h) − φ(−h))/2h = φ′(0) − σβ³h²/3 + O(h⁴), rounding ≈ 4ε/h: both
                        // far below 1e-9·β at h = 1e-5/β.
                        let h = 1e-5 / beta;
                        let d = (phi(h) - phi(-h)) / (2.0 * h);
                        slope = slope.max(d.abs() / beta);
                        assert!(d.abs() <= 1e-9 * beta, "{what}: φ′(0) ≈ {d}");
                    }
                    Boundary::PinnedPinned => {
                        pinned_end = pinned_end.max(phi(l).abs());
                        assert!(phi(l).abs() <= 1e-14, "{what}: φ(l) = {}", phi(l));
                    }
                    Boundary::Rigid => unreachable!(),
                }
                let emitted = tips
                    .iter()
                    .find(|(k, _)| *k == (link.link + 1, j + 1))
                    .unwrap_or_else(|| panic!("{what}: no TIP constant"))
                    .1;
                tip = tip.max((phi(l) - emitted).abs());
                assert!(
                    (phi(l) - emitted).abs() <= 1e-13,
                    "{what}: φ(l) = {} but TIP = {emitted}",
                    phi(l)
                );
                let column = [jp[0][mode_start + mode], jp[1][mode_start + mode]];
                match shape {
                    // The tip slope turns everything outboard: the payload, Σ outboard lengths
                    // further along the straight arm, moves by φ(l) + φ′(l)·that distance.
                    Eigenfunction::Loaded(s) => {
                        let reach: f64 =
                            model.links[link.link + 1..].iter().map(|l| l.length).sum();
                        let want = emitted + s.slope(l) * reach;
                        assert!(
                            column[0] == 0.0 && (column[1] - want).abs() <= 1e-12 * want.abs(),
                            "{what}: J_p column at ζ = 0 is {column:?}, want [0, {want}]"
                        );
                    }
                    _ => assert_eq!(column, [0.0, emitted], "{what}: J_p column at ζ = 0"),
                }
            }
        }
        eprintln!(
            "{name}: |φ(0)| ≤ {root:.1e}, clamped-free |φ′(0)|/β ≤ {slope:.1e}, pinned-pinned \
             |φ(l)| ≤ {pinned_end:.1e}, |φ(l) − TIP| ≤ {tip:.1e}"
        );
    }
}

#[test]
fn mode_shapes_meet_the_boundary_conditions_and_the_tip_constants() {
    for_every_model(&BoundaryConditions);
}

// ---------------------------------------------------------------------------------------
// Peaks.

/// Worst figures of the peaks over one model.
#[derive(Default)]
struct PeakFigures {
    /// Largest shortfall below the dense peak, relative to the bound M2·Δx²/8.
    short_of_bound: f64,
    /// Largest excess over the dense peak, relative to its bound.
    over_of_bound: f64,
    /// Largest relative error |peak − dense| / dense, refined and station only.
    relative: f64,
    relative_stations: f64,
    /// Largest shortfall of one mode relative to (βΔx)²/8.
    single_of_bound: f64,
}

/// One flexible link on the dense grid.
struct DenseLink {
    /// `grid[k][j]` = φⱼ at x = l·k/(DENSE − 1).
    grid: Vec<Vec<f64>>,
    /// max|φⱼ″| and max|φⱼ‴| of each mode.
    c2: Vec<f64>,
    c3: Vec<f64>,
}

struct PeaksMatchADenseScan;

impl ModelCheck for PeaksMatchADenseScan {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let links: Vec<LinkShapes> = links(&model_file(name))
            .into_iter()
            .filter(|l| !l.shapes.is_empty())
            .collect();
        let table = LinkDeflection::new::<M, N>();
        let mut out = vec![LinkPeak::default(); table.flexible_links()];
        let modes = M::MODES;
        // Per link: the shapes on the dense grid and max|φ″|, max|φ‴| of each mode (the
        // grid's own shortfall on these is (βl/DENSE)²/8 < 1e-6 relative, hence the margin).
        let dense: Vec<DenseLink> = links
            .iter()
            .map(|link| {
                let xs = (0..DENSE).map(|k| link.length * k as f64 / (DENSE - 1) as f64);
                let grid: Vec<Vec<f64>> = xs
                    .map(|x| link.shapes.iter().map(|s| s.value(x)).collect())
                    .collect();
                let max_of = |d: u32| -> Vec<f64> {
                    link.shapes
                        .iter()
                        .map(|s| {
                            (0..DENSE)
                                .map(|k| {
                                    let x = link.length * k as f64 / (DENSE - 1) as f64;
                                    s.derivative(d, x).abs()
                                })
                                .fold(0.0, f64::max)
                                * (1.0 + 1e-6)
                        })
                        .collect()
                };
                let (c2, c3) = (max_of(2), max_of(3));
                // The module's claim: max|φ″| = β² max|φ| for each retained shape.
                for (j, s) in link.shapes.iter().enumerate() {
                    let peak = grid.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
                    let ratio = c2[j] / (s.beta().powi(2) * peak);
                    // A tip-loaded cantilever's curvature peaks at the root, above β² max|φ|:
                    // its sampling bound uses the measured max|φ″| (below), at most 4β² max|φ|.
                    if let Eigenfunction::Loaded(_) = s {
                        assert!(
                            (1.0..4.0).contains(&ratio),
                            "{name}: link {} mode {}: loaded max|φ″| / (β² max|φ|) = {ratio}",
                            link.link + 1,
                            j + 1
                        );
                        continue;
                    }
                    assert!(
                        (ratio - 1.0).abs() < 1e-5,
                        "{name}: link {} mode {}: max|φ″| / (β² max|φ|) = {ratio}",
                        link.link + 1,
                        j + 1
                    );
                }
                DenseLink { grid, c2, c3 }
            })
            .collect();
        // Seeded random q, each mode alone at two amplitudes, and q = 0.
        let mut r = rng(41);
        let mut states: Vec<(Vec<f64>, Option<usize>)> = (0..STATES)
            .map(|_| ((0..modes).map(|_| r.gen_range(-0.3..0.3)).collect(), None))
            .collect();
        for k in 0..modes {
            for amplitude in [0.1, -0.25] {
                let mut q = vec![0.0; modes];
                q[k] = amplitude;
                states.push((q, Some(k)));
            }
        }
        states.push((vec![0.0; modes], None));
        let mut f = PeakFigures::default();
        for (q, single) in &states {
            let before = allocations();
            table.peaks(q, &mut out);
            assert_eq!(allocations(), before, "{name}: peaks allocated");
            for ((link, DenseLink { grid, c2, c3 }), peak) in links.iter().zip(&dense).zip(&out) {
                let l = link.length;
                let q = &q[link.first_mode..link.first_mode + link.shapes.len()];
                let w = |row: &[f64]| -> f64 { row.iter().zip(q).map(|(p, q)| p * q).sum() };
                let scan = grid.iter().map(|row| w(row).abs()).fold(0.0, f64::max);
                let weight = |c: &[f64]| -> f64 { c.iter().zip(q).map(|(c, q)| c * q.abs()).sum() };
                let (m2, m3) = (weight(c2), weight(c3));
                let dx = l / (STATIONS - 1) as f64;
                let h = l / (DENSE - 1) as f64;
                let short_bound = m2 * dx * dx / 8.0 + 1e-14;
                let over_bound = m3 * dx.powi(3) / (9.0 * 3f64.sqrt()) + m2 * h * h / 8.0 + 1e-14;
                let what = format!("{name}: link {} at q = {q:?}", link.link + 1);
                assert_eq!(peak.link, link.link, "{what}");
                assert!((0.0..=l).contains(&peak.x), "{what}: x = {}", peak.x);
                assert_eq!(peak.ratio, peak.deflection.abs() / l, "{what}: ratio");
                let d = peak.deflection.abs() - scan;
                assert!(
                    -short_bound <= d && d <= over_bound,
                    "{what}: peak {peak:?}, dense scan {scan} (bounds −{short_bound:e}, \
                     +{over_bound:e})"
                );
                // The value is w at its x, within the parabola's interpolation error.
                let at_x: f64 = link
                    .shapes
                    .iter()
                    .zip(q)
                    .map(|(s, q)| s.value(peak.x) * q)
                    .sum();
                assert!(
                    (at_x - peak.deflection).abs() <= m3 * dx.powi(3) / (9.0 * 3f64.sqrt()) + 1e-14,
                    "{what}: peak {peak:?} but w(x) = {at_x}"
                );
                if scan == 0.0 {
                    assert_eq!((peak.deflection, peak.x), (0.0, 0.0), "{what}: at rest");
                    continue;
                }
                f.short_of_bound = f.short_of_bound.max(-d / short_bound);
                f.over_of_bound = f.over_of_bound.max(d / over_bound);
                f.relative = f.relative.max(d.abs() / scan);
                let stations = (0..STATIONS)
                    .map(|s| {
                        let x = s as f64 * dx;
                        link.shapes
                            .iter()
                            .zip(q)
                            .map(|(sh, q)| sh.value(x) * q)
                            .sum::<f64>()
                            .abs()
                    })
                    .fold(0.0, f64::max);
                // The stations alone: short by at most max|w″|·Δx²/8.
                assert!(
                    scan - stations <= short_bound,
                    "{what}: best station {stations}, dense scan {scan}, bound {short_bound:e}"
                );
                f.relative_stations = f.relative_stations.max((scan - stations) / scan);
                // One mode on this link: short by at most (βΔx)²/8 relative.
                if let Some(k) = single.filter(|&k| M::MODE_LINK[k] == link.link) {
                    let beta = link.shapes[k - link.first_mode].beta();
                    let bound = (beta * dx).powi(2) / 8.0;
                    let short = (scan - peak.deflection.abs()) / scan;
                    assert!(
                        short <= bound,
                        "{what}: one mode short by {short:e} > (βΔx)²/8 = {bound:e}"
                    );
                    f.single_of_bound = f.single_of_bound.max(short / bound);
                }
            }
        }
        eprintln!(
            "{name}: peaks against the {DENSE}-point scan: worst relative error {:.2e} \
             ({:.2e} at the {STATIONS} stations alone); worst shortfall {:.3} of \
             M2·Δx²/8, excess {:.3} of its bound, one mode {:.3} of (βΔx)²/8",
            f.relative, f.relative_stations, f.short_of_bound, f.over_of_bound, f.single_of_bound
        );
    }
}

#[test]
fn peaks_match_a_dense_scan() {
    for_every_model(&PeaksMatchADenseScan);
}

// ---------------------------------------------------------------------------------------
// The payload point.

struct TipDeflectionIsThePayloadPoint;

impl ModelCheck for TipDeflectionIsThePayloadPoint {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let links = links(&model_file(name));
        let (base, mode_start) = (M::BASE, M::BASE + M::JOINTS);
        // The frame angle of each link: θ0 (free-floating) plus the joint angles so far.
        let alphas = |zeta: &[f64; N]| -> Vec<f64> {
            // … and past a tip-tangent link its tip slope Σj φ′j(l) qj.
            let mut alpha = if M::FREE_FLOATING { zeta[2] } else { 0.0 };
            (0..M::JOINTS)
                .map(|i| {
                    if i > 0 {
                        let prev = &links[i - 1];
                        for (j, shape) in prev.shapes.iter().enumerate() {
                            if let Eigenfunction::Loaded(s) = shape {
                                alpha +=
                                    s.slope(prev.length) * zeta[mode_start + prev.first_mode + j];
                            }
                        }
                    }
                    alpha += zeta[base + i];
                    alpha
                })
                .collect()
        };

        let tip = |link: &LinkShapes, zeta: &[f64; N]| -> f64 {
            (0..link.shapes.len())
                .map(|j| {
                    let mode = link.first_mode + j;
                    M::mode_shape(mode, M::LINK_LENGTHS[link.link]) * zeta[mode_start + mode]
                })
                .sum()
        };
        // What link i's modes add to r_p: R(αi)(li, wi(li)) − R(ᾱi)(li, 0), ᾱ at q = 0.
        let offset = |link: &LinkShapes, zeta: &[f64; N]| -> [f64; 2] {
            let mut rigid = *zeta;
            rigid[mode_start..].iter_mut().for_each(|q| *q = 0.0);
            let l = link.length;
            // Foreshortening pulls the end in by u(l) = −½∫₀ˡ (w′)² dx.
            let shortening = if link.foreshortening {
                let w_prime = |x: f64| -> f64 {
                    (0..link.shapes.len())
                        .map(|j| {
                            link.shapes[j].derivative(1, x) * zeta[mode_start + link.first_mode + j]
                        })
                        .sum()
                };
                let h = l / PANELS as f64;
                let rule = gauss_legendre(POINTS);
                -0.5 * (0..PANELS)
                    .flat_map(|p| {
                        rule.iter()
                            .map(move |&(t, w)| ((p as f64 + 0.5 + 0.5 * t) * h, 0.5 * h * w))
                    })
                    .map(|(x, w)| w * w_prime(x).powi(2))
                    .sum::<f64>()
            } else {
                0.0
            };
            let a = rot(alphas(zeta)[link.link], [l + shortening, tip(link, zeta)]);
            let b = rot(alphas(&rigid)[link.link], [l, 0.0]);
            [a[0] - b[0], a[1] - b[1]]
        };
        let moved = |zeta: &[f64; N]| -> [f64; 2] {
            let mut rigid = *zeta;
            rigid[mode_start..].iter_mut().for_each(|q| *q = 0.0);
            let (a, b) = (
                M::payload_position(zeta, &M::trig(zeta)),
                M::payload_position(&rigid, &M::trig(&rigid)),
            );
            [a[0] - b[0], a[1] - b[1]]
        };
        let last_clamped = links
            .iter()
            .rfind(|l| l.boundary == Boundary::ClampedFree && !l.shapes.is_empty());
        let mut r = rng(42);
        let mut worst = 0.0f64;
        for _ in 0..50 {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let mut want = [0.0; 2];
            for link in &links {
                let d = offset(link, &zeta);
                want = [want[0] + d[0], want[1] + d[1]];
            }
            let got = moved(&zeta);
            // Only the last clamped-free link deflected: R(α)·(0, w(l)) of that link alone.
            let mut alone = zeta;
            let mut want_alone = [0.0; 2];
            if let Some(last) = last_clamped {
                for (mode, &link) in M::MODE_LINK.iter().enumerate() {
                    if link != last.link {
                        alone[mode_start + mode] = 0.0;
                    }
                }
                want_alone = offset(last, &alone);
            } else {
                alone[mode_start..].iter_mut().for_each(|q| *q = 0.0);
            }
            let got_alone = moved(&alone);
            for axis in 0..2 {
                for (g, w) in [(got, want), (got_alone, want_alone)] {
                    let err = (g[axis] - w[axis]).abs();
                    worst = worst.max(err);
                    assert!(
                        err <= POSITION_TOLERANCE,
                        "{name}: r_p moved by {g:?} with the modes, the rotated tip \
                         deflections give {w:?} at {zeta:?}"
                    );
                }
            }
        }
        eprintln!(
            "{name}: r_p(ζ) − r_p(q = 0) = Σ R(αi)(li, wi(li)) − R(ᾱi)(li, 0) to {worst:.2e} m \
             (< {POSITION_TOLERANCE:e})"
        );
    }
}

#[test]
fn tip_deflection_is_what_moves_the_payload_point() {
    for_every_model(&TipDeflectionIsThePayloadPoint);
}

// ---------------------------------------------------------------------------------------
// The generated exp.

#[test]
fn generated_exp_matches_libm_within_one_ulp() {
    use flexarm_registry::flexarm_model_shen2023::{exp, EXP_MAX_ABS};
    let ulps = |got: f64, want: f64| {
        let ulp = f64::from_bits(want.to_bits() + 1) - want;
        (got - want).abs() / ulp
    };
    let mut r = rng(43);
    let mut worst = 0.0f64;
    let mut check = |x: f64| {
        let u = ulps(exp(x), x.exp());
        worst = worst.max(u);
        assert!(
            u <= 1.0,
            "exp({x}) = {}, libm {} ({u} ulp)",
            exp(x),
            x.exp()
        );
    };
    for _ in 0..200_000 {
        check(r.gen_range(-1.0..1.0));
        check(r.gen_range(-20.0..20.0));
        check(r.gen_range(-EXP_MAX_ABS..EXP_MAX_ABS));
    }
    for x in [
        0.0,
        -0.0,
        1e-300,
        -1e-300,
        1e-17,
        -1e-17,
        EXP_MAX_ABS,
        -EXP_MAX_ABS,
    ] {
        check(x);
    }
    assert_eq!(exp(0.0), 1.0);
    eprintln!("exp within {worst:.2} ulp of libm on |x| ≤ {EXP_MAX_ABS}");
}
