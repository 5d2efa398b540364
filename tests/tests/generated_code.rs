//! The emitted Rust (after Horner nesting, CSE and formatting) evaluates to the same values as
//! the canonical symbolic expressions it was generated from.

use flexarm::GeneratedModel;
use flexarm_codegen::Dynamics;
use flexarm_registry::{
    flexarm_model_chain3 as chain3, flexarm_model_chain4 as chain4, flexarm_model_rigid2 as rigid2,
    flexarm_model_shen2023 as shen2023, Chain3, Chain4, Rigid2, Shen2023,
};
use flexarm_tests::{model_file, random_state, rng};

fn check<M: GeneratedModel<N>, const N: usize>() {
    let d = Dynamics::derive(&model_file(M::NAME));
    let mut r = rng(11);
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
        let mut compare =
            |what: &str, got: &[[f64; N]; N], exprs: &[Vec<flexarm_codegen::expr::ExprId>]| {
                let scale = got.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
                for i in 0..N {
                    for j in 0..N {
                        let want = d.store.eval_cached(exprs[i][j], &values, &mut cache);
                        let err = (got[i][j] - want).abs() / scale;
                        assert!(
                            err < 1e-12,
                            "{} {what}[{i}][{j}]: generated {} vs symbolic {want}",
                            M::NAME,
                            got[i][j]
                        );
                    }
                }
            };
        compare("M0", &m0, &d.m0);
        compare("Cm", &cm, &d.cm);
        compare("H0", &h0, &d.h0);
        compare("CH", &ch, &d.ch);
        let (mut h0v, mut chv) = ([0.0; N], [0.0; N]);
        M::coriolis_forces(&zeta, &zeta_dot, &trig, &mut h0v, &mut chv);
        for (what, got, exprs, mat) in [("H0·ζ̇", &h0v, &d.c0, &h0), ("CH·ζ̇", &chv, &d.cc, &ch)]
        {
            let scale = got.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for i in 0..N {
                let want = d.store.eval(exprs[i], &values);
                let product: f64 = (0..N).map(|j| mat[i][j] * zeta_dot[j]).sum();
                assert!(
                    (got[i] - want).abs() < 1e-12 * scale,
                    "{} {what}[{i}]: {} vs symbolic {want}",
                    M::NAME,
                    got[i]
                );
                assert!(
                    (got[i] - product).abs() < 1e-12 * scale,
                    "{} {what}[{i}]: {} vs matrix product {product}",
                    M::NAME,
                    got[i]
                );
            }
        }
        for k in 0..N {
            compare("dM0", &dm0[k], &d.dm0[k]);
            compare("dCm", &dcm[k], &d.dcm[k]);
        }
        for (i, k) in M::STIFFNESS.iter().enumerate() {
            assert_eq!(*k, d.stiffness[i]);
        }
    }
}

#[test]
fn paper() {
    check::<Shen2023, { shen2023::DOF }>();
}

#[test]
fn three_links() {
    check::<Chain3, { chain3::DOF }>();
}

#[test]
fn four_links() {
    check::<Chain4, { chain4::DOF }>();
}

#[test]
fn rigid_links() {
    check::<Rigid2, { rigid2::DOF }>();
}
