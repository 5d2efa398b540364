//! Base clamped and joints locked, a link's modal block (payload removed) must give the
//! exact Euler–Bernoulli frequencies ω = β²√(EI/ρ) of the isolated beam. β comes from an
//! independent root search here, not from the generator.

use flexarm::GeneratedModel;
use flexarm_codegen::model::{Boundary, Model};
use flexarm_registry::{
    flexarm_model_chain3 as chain3, flexarm_model_shen2023 as shen2023, Chain3, Shen2023,
};
use flexarm_tests::{mass_matrix, model_file, random_state, rng};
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

/// Frequencies of the modal block of `link` at a random configuration with q = 0.
fn block_frequencies<M: GeneratedModel<N>, const N: usize>(
    model: &Model,
    link: usize,
    seed: u64,
) -> Vec<f64> {
    let prefix = format!("q{}", link + 1);
    let idx: Vec<usize> = (0..N)
        .filter(|&i| M::COORDINATES[i].starts_with(&prefix))
        .collect();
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

fn check<M: GeneratedModel<N>, const N: usize>(name: &str, link: usize) {
    let model = model_file(name);
    let exact = exact_frequencies(&model, link);
    for seed in 0..5 {
        let got = block_frequencies::<M, N>(&model, link, seed);
        for (g, e) in got.iter().zip(&exact) {
            assert!(
                (g - e).abs() < 1e-9 * e,
                "{name} link {}: ω = {g}, exact {e}",
                link + 1
            );
        }
    }
}

#[test]
fn paper_link2_cantilever() {
    check::<Shen2023, { shen2023::DOF }>("shen2023", 1);
}

#[test]
fn paper_link1_pinned_pinned() {
    check::<Shen2023, { shen2023::DOF }>("shen2023", 0);
}

#[test]
fn three_links_outer_cantilever_and_pinned_middle() {
    check::<Chain3, { chain3::DOF }>("chain3", 2);
    check::<Chain3, { chain3::DOF }>("chain3", 1);
}

#[test]
fn cantilever_roots_are_the_known_values() {
    assert!((cantilever_root(1) - 1.875_104_068_711_961).abs() < 1e-13);
    assert!((cantilever_root(2) - 4.694_091_132_974_175).abs() < 1e-13);
}
