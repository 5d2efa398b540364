//! How many modes are enough (docs/model.md §1.8): the arm's joints-held and joints-free
//! frequencies at the reference configuration (θ = 0, q = 0, no payload) with the file's mode
//! counts and with [`REFERENCE_MODES`] per flexible link, from the same beam data.
//!
//! Straight, every point's Jacobian column is transverse except x0's, so M(0) is a sum of
//! point masses and beam integrals of products of transverse velocities, evaluated here by
//! quadrature without the symbolic derivation; the tests check it against the derived M0.

use crate::model::{BaseKind, Boundary, Link, Model, NextFrame};
use crate::modes::LinkModes;
use crate::quadrature::GaussLegendre;
use nalgebra::{DMatrix, SymmetricEigen};

/// Modes per flexible link of the reference the file's frequencies are compared with.
pub const REFERENCE_MODES: usize = 6;
/// Relative difference from the reference above which a retained frequency is unconverged.
pub const TOLERANCE: f64 = 0.05;

/// Flexible frequencies (rad/s), ascending, with the joints held and with them free.
#[derive(Clone, Debug, PartialEq)]
pub struct Frequencies {
    /// Joints held (K v = ω² M*ff v).
    pub held: Vec<f64>,
    /// Joints free (K v = ω² S v, S the Schur complement of M*rr).
    pub free: Vec<f64>,
}

/// The file's frequencies and the reference's lowest as many.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// With the file's mode counts.
    pub model: Frequencies,
    /// With [`REFERENCE_MODES`] per flexible link, the lowest `model.held.len()` of each kind.
    pub reference: Frequencies,
}

impl Convergence {
    /// The frequencies of a model and of its reference.
    pub fn of(model: &Model) -> Convergence {
        let file = frequencies(model, |l| l.modes);
        let mut reference = frequencies(model, |l| match l.boundary {
            Boundary::Rigid => 0,
            _ => REFERENCE_MODES,
        });
        reference.held.truncate(file.held.len());
        reference.free.truncate(file.free.len());
        Convergence {
            model: file,
            reference,
        }
    }

    /// `(kind, mode index, file's ω, reference ω, relative difference)` of every retained
    /// frequency, held first.
    pub fn rows(&self) -> Vec<(&'static str, usize, f64, f64, f64)> {
        let kinds = [
            ("held", &self.model.held, &self.reference.held),
            ("free", &self.model.free, &self.reference.free),
        ];
        kinds
            .into_iter()
            .flat_map(|(kind, file, reference)| {
                file.iter()
                    .zip(reference.iter())
                    .enumerate()
                    .map(move |(k, (&w, &r))| (kind, k, w, r, (w - r) / r))
            })
            .collect()
    }
}

/// Joints-held and joints-free frequencies at θ = 0 with `modes(link)` modes per link.
pub fn frequencies(model: &Model, modes: impl Fn(&Link) -> usize) -> Frequencies {
    let links: Vec<Link> = model
        .links
        .iter()
        .map(|l| Link {
            modes: modes(l),
            // Shortening changes nothing at rest: no need for its integrals.
            foreshortening: false,
            ..l.clone()
        })
        .collect();
    let link_modes = LinkModes::chain(&links);
    let m = straight_mass_matrix(model, &links, &link_modes);
    let base = if model.is_free_floating() { 3 } else { 0 };
    let joints = links.len();
    let n = m.nrows();
    // Momentum elimination of the base (docs/model.md §3): M* = Mνν − Mνb Mbb⁻¹ Mbν.
    let nu = base..n;
    let m_star = schur(&m, 0..base, nu);
    let stiffness: Vec<f64> = link_modes
        .iter()
        .flat_map(|lm| lm.modes.iter().map(|m| m.stiffness))
        .collect();
    let flexible = joints..m_star.nrows();
    let held_mass = m_star
        .view((joints, joints), (flexible.len(), flexible.len()))
        .into_owned();
    let free_mass = schur(&m_star, 0..joints, flexible);
    Frequencies {
        held: generalised(&stiffness, &held_mass),
        free: generalised(&stiffness, &free_mass),
    }
}

/// M(ζ = 0) of the straight arm without payload: ζ = [base, θ1…θN, modes link by link].
pub fn straight_mass_matrix(
    model: &Model,
    links: &[Link],
    link_modes: &[LinkModes],
) -> DMatrix<f64> {
    let base = if model.is_free_floating() { 3 } else { 0 };
    let joints = links.len();
    let mode_start: Vec<usize> = link_modes
        .iter()
        .scan(base + joints, |k, lm| {
            let start = *k;
            *k += lm.modes.len();
            Some(start)
        })
        .collect();
    let n = base + joints + link_modes.iter().map(|lm| lm.modes.len()).sum::<usize>();
    let mut joint_x = Vec::with_capacity(joints + 1);
    joint_x.push(model.base.joint_offset);
    for l in links {
        joint_x.push(joint_x.last().expect("joint 1") + l.length);
    }
    // Transverse velocity per unit rate of each coordinate at a point: on link `on` at x from
    // its root (x = l past its tip is the next joint), X along the arm.
    let column = |on: usize, x: f64| -> Vec<f64> {
        let big_x = joint_x[on] + x;
        let mut c = vec![0.0; n];
        if base == 3 {
            c[1] = 1.0;
            c[2] = big_x;
        }
        for k in 0..=on.min(joints - 1) {
            c[base + k] = big_x - joint_x[k];
        }
        for (i, lm) in link_modes.iter().enumerate().take(on + 1) {
            for j in 0..lm.modes.len() {
                c[mode_start[i] + j] = if i == on {
                    lm.shape(j, x)
                } else {
                    let slope = match links[i].next_frame {
                        NextFrame::TipTangent => lm.modes[j].slope,
                        NextFrame::Undeflected => 0.0,
                    };
                    lm.modes[j].tip + slope * (big_x - joint_x[i + 1])
                };
            }
        }
        c
    };
    let mut m = DMatrix::zeros(n, n);
    let mut add_point = |mass: f64, c: &[f64]| {
        for a in 0..n {
            for b in 0..n {
                m[(a, b)] += mass * c[a] * c[b];
            }
        }
    };
    if let BaseKind::FreeFloating { mass, .. } = model.base.kind {
        // The base's centre of mass moves with y0 alone (θ0 turns about it).
        let mut c = vec![0.0; n];
        c[1] = 1.0;
        add_point(mass, &c);
    }
    let quad = GaussLegendre::new(24);
    for (i, link) in links.iter().enumerate() {
        if link.hub_mass > 0.0 {
            add_point(link.hub_mass, &column(i, 0.0));
        }
        for (x, w) in quad.composite_nodes(0.0, link.length, 32) {
            add_point(link.density * w, &column(i, x));
        }
    }
    if let BaseKind::FreeFloating { mass, inertia } = model.base.kind {
        // The base's x0 row (decoupled when straight) and its attitude inertia.
        m[(0, 0)] = mass
            + links
                .iter()
                .map(|l| l.hub_mass + l.density * l.length)
                .sum::<f64>();
        m[(2, 2)] += inertia;
    }
    m
}

/// `A_kk − A_ke A_ee⁻¹ A_ek` over the index ranges `eliminate` and `keep`.
fn schur(
    a: &DMatrix<f64>,
    eliminate: std::ops::Range<usize>,
    keep: std::ops::Range<usize>,
) -> DMatrix<f64> {
    let (e0, ne) = (eliminate.start, eliminate.len());
    let (k0, nk) = (keep.start, keep.len());
    let akk = a.view((k0, k0), (nk, nk)).into_owned();
    if ne == 0 {
        return akk;
    }
    let aee = a.view((e0, e0), (ne, ne)).into_owned();
    let ake = a.view((k0, e0), (nk, ne)).into_owned();
    let solved = aee
        .cholesky()
        .expect("the eliminated block of a mass matrix is positive definite")
        .solve(&ake.transpose());
    akk - &ake * solved
}

/// ω of K v = ω² M v with K diagonal and positive, ascending.
fn generalised(stiffness: &[f64], mass: &DMatrix<f64>) -> Vec<f64> {
    let n = stiffness.len();
    if n == 0 {
        return Vec::new();
    }
    let scale: Vec<f64> = stiffness.iter().map(|k| 1.0 / k.sqrt()).collect();
    let a = DMatrix::from_fn(n, n, |i, j| scale[i] * mass[(i, j)] * scale[j]);
    let mut omega: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        // At extreme parameters the highest modes' μ = 1/ω² is rounding noise, even ≤ 0:
        // such a frequency is reported as huge but finite.
        .map(|&mu| 1.0 / mu.max(f64::MIN_POSITIVE).sqrt())
        .collect();
    omega.sort_by(f64::total_cmp);
    omega
}
