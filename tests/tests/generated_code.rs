//! The emitted Rust (after Horner nesting, CSE and formatting) evaluates to the same values as
//! the canonical symbolic expressions it was generated from (M0, Cm, H0, CH, the forces, the
//! partials, the payload point and its Jacobian), for every registered model (every
//! `models/*.toml`, derived afresh here from the model file of the name the registry gives).

use approx::relative_eq;
use flexarm::GeneratedModel;
use flexarm_codegen::Dynamics;
use flexarm_tests::{for_every_model, model_file, random_state, rng, ModelCheck};

/// Entries agree within `TOLERANCE` of the largest entry (or of 1, when all are smaller).
const TOLERANCE: f64 = 1e-12;

struct EmittedMatchesSymbolic;

impl ModelCheck for EmittedMatchesSymbolic {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let d = Dynamics::derive(&model_file(name));
        let mut r = rng(11);
        let mut worst = 0.0f64;
        for _ in 0..20 {
            let (zeta, zeta_dot) = random_state::<M, N>(&mut r);
            let values: Vec<f64> = zeta.iter().chain(&zeta_dot).copied().collect();
            let trig = M::trig(&zeta);
            let (mut m0, mut cm, mut h0, mut ch) =
                ([[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N]);
            let mut dm0 = Box::new([[[0.0; N]; N]; N]);
            let mut dcm = Box::new([[[0.0; N]; N]; N]);
            M::mass_matrix(&zeta, &trig, &mut m0, &mut cm);
            M::coriolis_matrix(&zeta, &zeta_dot, &trig, &mut h0, &mut ch);
            M::mass_matrix_partials(&zeta, &trig, &mut dm0, &mut dcm);
            let mut cache = Vec::new();
            // Largest difference relative to the scale, after asserting each entry.
            let mut compare =
                |what: &str, got: &[[f64; N]; N], exprs: &[Vec<flexarm_codegen::expr::ExprId>]| {
                    let scale = got.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
                    let mut worst = 0.0f64;
                    for i in 0..N {
                        for j in 0..N {
                            let want = d.store.eval_cached(exprs[i][j], &values, &mut cache);
                            worst = worst.max((got[i][j] - want).abs() / scale);
                            assert!(
                                relative_eq!(
                                    got[i][j],
                                    want,
                                    epsilon = TOLERANCE * scale,
                                    max_relative = TOLERANCE
                                ),
                                "{name} {what}[{i}][{j}]: generated {} vs symbolic {want}",
                                got[i][j]
                            );
                        }
                    }
                    worst
                };
            for (what, got, exprs) in [
                ("M0", &m0, &d.m0),
                ("Cm", &cm, &d.cm),
                ("H0", &h0, &d.h0),
                ("CH", &ch, &d.ch),
            ] {
                worst = worst.max(compare(what, got, exprs));
            }
            let (mut h0v, mut chv) = ([0.0; N], [0.0; N]);
            M::coriolis_forces(&zeta, &zeta_dot, &trig, &mut h0v, &mut chv);
            for (what, got, exprs, mat) in [("H0·ζ̇", &h0v, &d.c0, &h0), ("CH·ζ̇", &chv, &d.cc, &ch)]
            {
                let scale = got.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                for i in 0..N {
                    let want = d.store.eval(exprs[i], &values);
                    let product: f64 = (0..N).map(|j| mat[i][j] * zeta_dot[j]).sum();
                    worst = worst.max((got[i] - want).abs() / scale);
                    worst = worst.max((got[i] - product).abs() / scale);
                    assert!(
                        relative_eq!(
                            got[i],
                            want,
                            epsilon = TOLERANCE * scale,
                            max_relative = TOLERANCE
                        ),
                        "{name} {what}[{i}]: {} vs symbolic {want}",
                        got[i]
                    );
                    assert!(
                        relative_eq!(
                            got[i],
                            product,
                            epsilon = TOLERANCE * scale,
                            max_relative = TOLERANCE
                        ),
                        "{name} {what}[{i}]: {} vs matrix product {product}",
                        got[i]
                    );
                }
            }
            for k in 0..N {
                worst = worst.max(compare("dM0", &dm0[k], &d.dm0[k]));
                worst = worst.max(compare("dCm", &dcm[k], &d.dcm[k]));
            }
            let rp = M::payload_position(&zeta, &trig);
            let mut jp = [[0.0; N]; 2];
            M::payload_jacobian(&zeta, &trig, &mut jp);
            let entries = (0..2).map(|a| ("rp", a, 0, rp[a], d.payload_position[a]));
            let entries = entries.chain((0..2).flat_map(|a| {
                let (jp, d) = (&jp, &d);
                (0..N).map(move |k| ("Jp", a, k, jp[a][k], d.payload_jacobian[a][k]))
            }));
            let scale = rp
                .iter()
                .chain(jp.iter().flatten())
                .fold(1.0f64, |m, x| m.max(x.abs()));
            for (what, a, k, got, e) in entries {
                let want = d.store.eval(e, &values);
                worst = worst.max((got - want).abs() / scale);
                assert!(
                    relative_eq!(
                        got,
                        want,
                        epsilon = TOLERANCE * scale,
                        max_relative = TOLERANCE
                    ),
                    "{name} {what}[{a}][{k}]: generated {got} vs symbolic {want}"
                );
            }
            for (i, k) in M::STIFFNESS.iter().enumerate() {
                assert_eq!(*k, d.stiffness[i], "{name}: K[{i}]");
            }
        }
        eprintln!(
            "{name}: emitted code off the symbolic expressions by {worst:.3e} of the scale \
             (< {TOLERANCE:e}); K equal"
        );
    }
}

#[test]
fn emitted_code_matches_symbolic_expressions() {
    for_every_model(&EmittedMatchesSymbolic);
}
