//! Base clamped and joints locked, a link's modal block (payload removed) must give the
//! exact Euler–Bernoulli frequencies ω = β²√(EI/ρ) of the isolated beam. β comes from an
//! independent root search here, not from the generator; the links, their boundaries and
//! properties from the model file, for every registered model (every `models/*.toml`, through
//! `flexarm_registry::for_each_model!`).
//!
//! The block is the isolated beam's when nothing rides on the link's deflection: a
//! pinned-pinned link (the next joint stays on the chord) or the outermost link (the payload
//! removed). A clamped-free link with links outboard carries their mass at its free end
//! (block ρl·I + m_out·φ(l)φ(l)ᵀ), so it is not checked here; nor are rigid links (no modes).
//! The free-floating base is clamped by the choice of check (the modal block of M does not
//! involve the base); a fixed base is clamped anyway.

use approx::{assert_abs_diff_eq, relative_eq};
use flexarm::GeneratedModel;
use flexarm_codegen::model::{Boundary, Model};
use flexarm_tests::{for_every_model, mass_matrix, model_file, random_state, rng, ModelCheck};
use nalgebra::DMatrix;

/// The j-th root of cos x cosh x = −1, by bisection on cos x + 1/cosh x.
fn cantilever_root(j: usize) -> f64 {
    let c = (j as f64 - 0.5) * std::f64::consts::PI;
    let f = |x: f64| x.cos() + 1.0 / x.cosh();
    let (mut a, mut b) = (c - 0.7, c + 0.7);
    let fa = f(a);
    while b - a > 1e-15 * c {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

fn exact_frequencies(model: &Model, link: usize) -> Vec<f64> {
    let l = &model.links[link];
    (1..=l.modes)
        .map(|j| {
            let beta = match l.boundary {
                Boundary::PinnedPinned => j as f64 * std::f64::consts::PI / l.length,
                Boundary::ClampedFree => cantilever_root(j) / l.length,
                Boundary::Rigid => unreachable!(),
            };
            beta * beta * (l.flexural_rigidity / l.density).sqrt()
        })
        .collect()
}

/// The links (0-based) whose modal block is the isolated beam's: pinned-pinned, or
/// clamped-free and outermost.
fn isolated_beams(model: &Model) -> Vec<usize> {
    let last = model.links.len() - 1;
    (0..model.links.len())
        .filter(|&i| {
            model.links[i].modes > 0
                && match model.links[i].boundary {
                    Boundary::PinnedPinned => true,
                    Boundary::ClampedFree => i == last,
                    Boundary::Rigid => false,
                }
        })
        .collect()
}

/// Frequencies of the modal block of `link` at a random configuration with q = 0.
fn block_frequencies<M: GeneratedModel<N>, const N: usize>(
    model: &Model,
    link: usize,
    seed: u64,
) -> Vec<f64> {
    let first = M::BASE + M::JOINTS + M::MODES_PER_LINK[..link].iter().sum::<usize>();
    let idx: Vec<usize> = (first..first + M::MODES_PER_LINK[link]).collect();
    for &i in &idx {
        assert!(
            M::COORDINATES[i].starts_with(&format!("q{}", link + 1)),
            "{}: ζ[{i}] = {} is not a mode of link {}",
            M::NAME,
            M::COORDINATES[i],
            link + 1
        );
    }
    let (mut zeta, _) = random_state::<M, N>(&mut rng(seed));
    for (i, z) in zeta.iter_mut().enumerate() {
        if M::COORDINATES[i].starts_with('q') {
            *z = 0.0;
        }
    }
    assert_eq!(idx.len(), model.links[link].modes);
    let m = mass_matrix::<M, N>(&zeta, 0.0);
    let mb = DMatrix::from_fn(idx.len(), idx.len(), |a, b| m[idx[a]][idx[b]]);
    let kb = DMatrix::from_fn(idx.len(), idx.len(), |a, b| {
        if a == b {
            M::STIFFNESS[idx[a]]
        } else {
            0.0
        }
    });
    // K v = ω² M v  ⇒  L⁻¹ K L⁻ᵀ w = ω² w with M = L Lᵀ.
    let l = mb.cholesky().expect("modal block is positive definite").l();
    let li = l.clone().try_inverse().expect("invertible");
    let a = &li * kb * li.transpose();
    let mut w: Vec<f64> = a.symmetric_eigenvalues().iter().map(|x| x.sqrt()).collect();
    w.sort_by(f64::total_cmp);
    w
}

struct IsolatedBeamFrequencies;

impl ModelCheck for IsolatedBeamFrequencies {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let model = model_file(name);
        let links = isolated_beams(&model);
        let mut worst = 0.0f64;
        for &link in &links {
            let exact = exact_frequencies(&model, link);
            for seed in 0..5 {
                let got = block_frequencies::<M, N>(&model, link, seed);
                assert_eq!(got.len(), exact.len(), "{name} link {}", link + 1);
                for (g, e) in got.iter().zip(&exact) {
                    worst = worst.max((g - e).abs() / e);
                    assert!(
                        relative_eq!(*g, *e, epsilon = 0.0, max_relative = 1e-9),
                        "{name} link {}: ω = {g}, exact {e}",
                        link + 1
                    );
                }
            }
        }
        let numbered: Vec<usize> = links.iter().map(|i| i + 1).collect();
        if links.is_empty() {
            eprintln!("{name}: no pinned-pinned or outermost flexible link: nothing to check");
        } else {
            eprintln!(
                "{name}: links {numbered:?} of {} give the isolated beam's frequencies within \
                 {worst:.3e} relative (< 1e-9)",
                model.links.len()
            );
        }
    }
}

#[test]
fn modal_blocks_give_isolated_beam_frequencies() {
    for_every_model(&IsolatedBeamFrequencies);
}

/// The links checked above include those the paper's model and chain3 were checked on by
/// name: both of shen2023's (pinned-pinned, outer cantilever) and chain3's pinned-pinned
/// middle and outer cantilever, but not its inner cantilever.
#[test]
fn isolated_beams_of_the_paper_and_chain3() {
    assert_eq!(isolated_beams(&model_file("shen2023")), [0, 1]);
    assert_eq!(isolated_beams(&model_file("chain3")), [1, 2]);
}

#[test]
fn cantilever_roots_are_the_known_values() {
    assert_abs_diff_eq!(cantilever_root(1), 1.875_104_068_711_961, epsilon = 1e-13);
    assert_abs_diff_eq!(cantilever_root(2), 4.694_091_132_974_175, epsilon = 1e-13);
}
