//! Desired joint paths.

/// The paper's path θd = [cos 0.2πt, 1 + sin 0.2πt] (MODEL.md §4), with its derivatives.
pub fn paper_path(t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let w = 0.2 * std::f64::consts::PI;
    let (s, c) = (w * t).sin_cos();
    ([c, 1.0 + s], [-w * s, w * c], [-w * w * c, -w * w * s])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_are_consistent() {
        let h = 1e-5;
        for t in [0.0, 0.7, 3.1] {
            let (p0, v0, a0) = paper_path(t);
            let (pp, vp, _) = paper_path(t + h);
            let (pm, vm, _) = paper_path(t - h);
            for i in 0..2 {
                assert!(((pp[i] - pm[i]) / (2.0 * h) - v0[i]).abs() < 1e-9);
                assert!(((vp[i] - vm[i]) / (2.0 * h) - a0[i]).abs() < 1e-9);
            }
            assert!(p0[0].abs() <= 1.0);
        }
        assert_eq!(paper_path(0.0).0, [1.0, 1.0]);
    }
}
