//! The generated crates' core-only `sin_cos` against the platform's libm: within 1 ulp for
//! |x| ≤ 100 and 2 ulp up to the documented range where the value is not tiny, 1e-28
//! absolute near zeros.

use flexarm_registry::flexarm_model_shen2023::{sin_cos, SIN_COS_MAX_ABS};
use rand::Rng;

/// Distance in units of the last place of the reference, with an absolute floor.
fn ulps(got: f64, want: f64) -> f64 {
    let ulp = f64::from_bits(want.abs().to_bits() + 1) - want.abs();
    (got - want).abs() / ulp.max(1e-300)
}

/// Worst errors seen: ulps where |value| ≥ 1e-6, absolute error elsewhere (near zeros of
/// sin or cos a value's ulp is far below the reduction's absolute accuracy).
#[derive(Default, Debug)]
struct Worst {
    ulps: f64,
    near_zero_abs: f64,
}

fn check(x: f64, worst: &mut Worst) {
    let (s, c) = sin_cos(x);
    let max_ulps = if x.abs() <= 100.0 { 1.0 } else { 2.0 };
    for (got, want, what) in [(s, x.sin(), "sin"), (c, x.cos(), "cos")] {
        if want.abs() >= 1e-6 {
            let u = ulps(got, want);
            assert!(u <= max_ulps, "{what}({x}) = {got}, libm {want} ({u} ulp)");
            worst.ulps = worst.ulps.max(u);
        } else {
            let e = (got - want).abs();
            assert!(
                e <= 1e-28,
                "{what}({x}) = {got}, libm {want} (absolute error {e:e})"
            );
            worst.near_zero_abs = worst.near_zero_abs.max(e);
        }
    }
}

#[test]
fn matches_libm_within_one_ulp() {
    let mut rng = flexarm_tests::rng(7);
    let mut worst = Worst::default();
    for _ in 0..200_000 {
        check(rng.gen_range(-4.0..4.0), &mut worst);
        check(rng.gen_range(-100.0..100.0), &mut worst);
        check(rng.gen_range(-SIN_COS_MAX_ABS..SIN_COS_MAX_ABS), &mut worst);
    }
    for k in -64..=64 {
        let x = k as f64 * std::f64::consts::FRAC_PI_4;
        check(x, &mut worst);
        check(x + 1e-9, &mut worst);
    }
    for x in [
        0.0,
        -0.0,
        1e-300,
        1e-8,
        -1e-8,
        0.5,
        1.0,
        SIN_COS_MAX_ABS,
        -SIN_COS_MAX_ABS,
    ] {
        check(x, &mut worst);
    }
    println!("worst: {worst:?}");
}

#[test]
fn exact_at_zero() {
    assert_eq!(sin_cos(0.0), (0.0, 1.0));
}
