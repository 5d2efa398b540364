//! Fixed-size Cholesky factorisation in its square-root-free form M = L D Lᵀ (L unit lower
//! triangular), in place, for the plant's N×N mass matrix: compile-time loop bounds, no
//! allocation, and one division per column instead of a square root and a division, which
//! is what bounds the latency at N = 9.

// Index loops state the triangular algorithm directly.
#![allow(clippy::needless_range_loop)]

/// The matrix is not numerically positive definite.
#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("non-positive pivot at index {index}: the matrix is not positive definite")]
pub struct NonPositivePivot {
    /// Row of the failing pivot.
    pub index: usize,
}

/// Overwrites the strict lower triangle of the symmetric `a` with L and its diagonal with
/// 1/D (the upper triangle is left as is).
pub fn factor<const N: usize>(a: &mut [[f64; N]; N]) -> Result<(), NonPositivePivot> {
    // Column j: w[k] = L[j][k]·D[k] for k < j is kept in the upper triangle a[k][j] meanwhile.
    let mut pivots = [0.0; N];
    for j in 0..N {
        let mut d = a[j][j];
        for k in 0..j {
            let w = a[j][k] * pivots[k];
            a[k][j] = w;
            d -= w * a[j][k];
        }
        // Also rejects NaN.
        if d.is_nan() || d <= 0.0 {
            return Err(NonPositivePivot { index: j });
        }
        let inv = 1.0 / d;
        pivots[j] = d;
        a[j][j] = inv;
        for i in j + 1..N {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[k][j];
            }
            a[i][j] = s;
        }
        for i in j + 1..N {
            a[i][j] *= inv;
        }
    }
    Ok(())
}

/// Solves L D Lᵀ x = b in place, with the factor from [`factor`].
pub fn solve<const N: usize>(l: &[[f64; N]; N], b: &mut [f64; N]) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s;
    }
    for i in 0..N {
        b[i] *= l[i][i];
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in i + 1..N {
            s -= l[k][i] * b[k];
        }
        b[i] = s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_symmetric_positive_definite_system() {
        let a = [[4.0, 2.0, 0.4], [2.0, 5.0, 1.0], [0.4, 1.0, 3.0]];
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for i in 0..3 {
            b[i] = (0..3).map(|j| a[i][j] * x[j]).sum();
        }
        let mut l = a;
        factor(&mut l).expect("positive definite");
        solve(&l, &mut b);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-15);
        }
    }

    #[test]
    fn reports_the_failing_pivot() {
        let mut a = [[1.0, 2.0], [2.0, 1.0]];
        assert_eq!(factor(&mut a), Err(NonPositivePivot { index: 1 }));
        let mut nan = [[f64::NAN]];
        assert_eq!(factor(&mut nan), Err(NonPositivePivot { index: 0 }));
    }
}
